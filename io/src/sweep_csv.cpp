#include "voxplan/io/sweep_csv.hpp"

#include <cstdio>
#include <string>

namespace voxplan::io {

std::size_t write_sweep_csv(std::ostream& out, const std::vector<planning::Scenario>& scenarios,
                            const std::vector<planning::SweepResult>& results) {
  out << "scenario,order,teams,makespan,baseline,lower_bound,planning_seconds,depots,seed,claims\n";
  std::size_t written = 0;
  char line[512];
  for (const planning::SweepResult& r : results) {
    if (!r.makespan) continue;
    const std::string baseline = r.baseline ? std::to_string(*r.baseline) : "";
    std::snprintf(line, sizeof line, "%s,%s,%zu,%lld,%s,%lld,%.3f,%zu,%llu,%s\n",
                  scenarios.at(r.run.scenario).name.c_str(),
                  std::string(planning::to_string(r.run.order)).c_str(), r.run.teams,
                  static_cast<long long>(*r.makespan), baseline.c_str(),
                  static_cast<long long>(r.lower_bound), r.planning_seconds, r.depots,
                  static_cast<unsigned long long>(r.run.seed),
                  std::string(planning::to_string(r.run.claims)).c_str());
    out << line;
    ++written;
  }
  return written;
}

}  // namespace voxplan::io
