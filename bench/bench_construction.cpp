// Benchmark of whole builds (issue: the evaluation sweep — the paper's three configurations, 1-16
// teams, both orders — in under a minute on 2 cores; a 20x20x10 block, 4,000 voxels, with 32 teams
// in under a minute). Prints wall-clock planning time, build times and verifier verdicts.
//   bench_construction [--csv FILE] [--jobs J] [--skip-large]
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "voxplan/io/target.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/construction/sweep.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

int main(int argc, char** argv) {
  using namespace voxplan;
  using Clock = std::chrono::steady_clock;
  std::string csv;
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  bool large = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv" && i + 1 < argc) {
      csv = argv[++i];
    } else if (a == "--jobs" && i + 1 < argc) {
      jobs = std::stoul(argv[++i]);
    } else if (a == "--skip-large") {
      large = false;
    } else {
      std::cerr << "usage: bench_construction [--csv FILE] [--jobs J] [--skip-large]\n";
      return 2;
    }
  }
  std::ofstream out;
  if (!csv.empty()) out.open(csv), out << "case,jobs,builds,wall_s,cpu_builds_s,result\n";

  // 1. The evaluation sweep.
  std::vector<planning::Scenario> scenarios;
  for (const char* name : {"block_6x6x6", "four_pillars_3x3x6", "nine_pillars_2x2x6"})
    scenarios.push_back(io::read_target(std::string(VOXPLAN_EXAMPLES_DIR) + "/" + name + ".json"));
  const auto runs = planning::sweep_runs(scenarios.size(), {.teams_min = 1, .teams_max = 16});
  const auto started = Clock::now();
  const auto results = planning::run_sweep(scenarios, runs, {}, jobs);
  const double wall = std::chrono::duration<double>(Clock::now() - started).count();
  double cpu = 0;
  std::size_t built = 0;
  for (const auto& r : results) {
    cpu += r.planning_seconds;
    built += r.makespan.has_value();
  }
  std::printf("evaluation sweep: %zu builds (%zu built) on %zu threads: %.2f s wall, %.2f s of builds\n",
              runs.size(), built, jobs, wall, cpu);
  if (out) out << "sweep_3x16x2," << jobs << "," << runs.size() << "," << wall << "," << cpu << "," << built << "\n";

  // 2. A 20x20x10 block with 32 teams, verified.
  if (large) {
    std::vector<geometry::Cell> cells;
    for (int z = 1; z <= 10; ++z)
      for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) cells.push_back({x, y, z});
    const auto scenario = planning::make_scenario("block_20x20x10", geometry::Configuration(cells));
    for (const auto order : {planning::OrderKind::paper, planning::OrderKind::sorted}) {
      planning::ConstructionOptions options;
      options.teams = 32;
      options.order = order;
      const auto t0 = Clock::now();
      const auto r = planning::plan_construction(scenario, options);
      const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      const auto verdict = planning::verify_plan(r.site, r.plan);
      std::printf(
          "block_20x20x10, 32 teams, %s order: build time %lld steps (bound %lld), %.2f s, %zu "
          "searches, %zu expansions, verifier: %s\n",
          std::string(planning::to_string(order)).c_str(), static_cast<long long>(r.build_time),
          static_cast<long long>(r.bounds.lower()), seconds, r.searches, r.expansions,
          verdict ? "valid" : verdict.message.c_str());
      if (out)
        out << "block_20x20x10_32_teams_" << planning::to_string(order) << ",1,1," << seconds << ","
            << seconds << "," << r.build_time << "\n";
    }
  }
  return 0;
}
