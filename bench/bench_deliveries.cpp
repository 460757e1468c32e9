// Benchmark of the robot planner (issue: >= 10^6 A* expansions per second; 48 robots x 20 tasks
// around the 6x6x6 block planned in under 5 s): `plan_deliveries` on the block with 16 and 48
// robots, for several depot leads, printing makespan, planning time and expansions per second.
//   bench_deliveries [--csv FILE] [SCENARIO]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "voxplan/io/format_error.hpp"
#include "voxplan/io/target.hpp"
#include "voxplan/planning/deliveries/deliveries.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

int main(int argc, char** argv) {
  using namespace voxplan;
  std::string csv, path = VOXPLAN_EXAMPLES_DIR "/block_6x6x6.json";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv" && i + 1 < argc) {
      csv = argv[++i];
    } else if (a.rfind("--", 0) == 0) {
      std::cerr << "usage: bench_deliveries [--csv FILE] [SCENARIO]\n";
      return 2;
    } else {
      path = a;
    }
  }
  planning::Scenario scenario;
  try {
    scenario = io::read_target(path);
  } catch (const io::FormatError& e) {
    std::cerr << "bench_deliveries: " << e.what() << "\n";
    return 2;
  }
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "scenario,robots,tasks,depot_lead,makespan,planning_s,expansions,expansions_per_s,"
           "verified\n";
  }
  std::printf("%7s %6s %6s | %9s %10s %12s %14s | %s\n", "robots", "tasks", "lead", "makespan",
              "planning", "expansions", "expansions/s", "verifier");
  for (const std::size_t robots : {16, 48}) {
    for (const std::int64_t lead : {0, 8, 16}) {
      if (robots == 48 && lead > 8) continue;  // minutes, not seconds: see docs/results.md
      planning::DeliveryOptions options;
      options.robots = robots;
      options.tasks_per_robot = 20;
      options.seed = 1;
      options.depot_lead = lead;
      planning::DeliveryStats stats;
      const planning::Plan plan = planning::plan_deliveries(scenario, options, &stats);
      const bool valid = static_cast<bool>(planning::verify_plan(
          scenario, plan, planning::PlanExpectations{{}, planning::PlanMode::deliveries}));
      const double rate = static_cast<double>(stats.expansions) / stats.planning_seconds;
      std::printf("%7zu %6d %6lld | %9lld %9.3fs %12zu %14.0f | %s\n", robots, 20,
                  static_cast<long long>(lead), static_cast<long long>(plan.makespan),
                  stats.planning_seconds, stats.expansions, rate, valid ? "valid" : "INVALID");
      if (out) {
        out << scenario.name << "," << robots << ",20," << lead << "," << plan.makespan << ","
            << stats.planning_seconds << "," << stats.expansions << "," << rate << "," << valid
            << "\n";
      }
    }
  }
  return 0;
}
