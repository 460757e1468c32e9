#include "voxplan/planning/construction/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "voxplan/geometry/detail/parallel_for.hpp"
#include "voxplan/graphs/unbuildable.hpp"

namespace voxplan::planning {

std::vector<SweepRun> sweep_runs(std::size_t scenarios, const std::vector<OrderKind>& orders,
                                 std::size_t teams_min, std::size_t teams_max,
                                 std::size_t shard_index, std::size_t shard_count) {
  if (shard_count == 0 || shard_index >= shard_count)
    throw std::invalid_argument("a shard i/n needs 0 <= i < n");
  if (teams_min == 0 || teams_min > teams_max)
    throw std::invalid_argument("a team range needs 1 <= min <= max");
  std::vector<SweepRun> runs;
  std::size_t k = 0;
  for (std::size_t s = 0; s < scenarios; ++s) {
    for (const OrderKind order : orders) {
      for (std::size_t teams = teams_min; teams <= teams_max; ++teams, ++k) {
        if (k % shard_count == shard_index) runs.push_back({s, order, teams});
      }
    }
  }
  return runs;
}

std::vector<SweepResult> run_sweep(const std::vector<Scenario>& scenarios,
                                   const std::vector<SweepRun>& runs,
                                   const ConstructionOptions& options, std::size_t jobs,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  // Builds: every run, plus each scenario's single-team sorted build for its baselines (shared
  // with the run itself when the sweep has it).
  std::vector<SweepRun> builds = runs;
  std::vector<std::optional<std::size_t>> single_sorted(scenarios.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].order == OrderKind::sorted && runs[i].teams == 1)
      single_sorted[runs[i].scenario] = i;
  }
  for (const SweepRun& run : runs) {
    if (!single_sorted[run.scenario]) {
      single_sorted[run.scenario] = builds.size();
      builds.push_back({run.scenario, OrderKind::sorted, 1});
    }
  }
  std::vector<SweepResult> results(builds.size());
  std::mutex progress_lock;
  std::size_t done = 0;
  // Builds with more teams take longer: start those first, so no long one is left for the end.
  std::vector<std::size_t> schedule(builds.size());
  for (std::size_t i = 0; i < schedule.size(); ++i) schedule[i] = i;
  std::stable_sort(schedule.begin(), schedule.end(),
                   [&](std::size_t a, std::size_t b) { return builds[a].teams > builds[b].teams; });
  voxplan::detail::parallel_for(builds.size(), jobs, [&](std::size_t k, std::size_t) {
    const std::size_t i = schedule[k];
    SweepResult& r = results[i];
    r.run = builds[i];
    ConstructionOptions o = options;
    o.teams = r.run.teams;
    o.order = r.run.order;
    const auto started = std::chrono::steady_clock::now();
    try {
      const ConstructionResult built = plan_construction(scenarios.at(r.run.scenario), o);
      r.makespan = built.build_time;
      r.lower_bound = built.bounds.lower();
    } catch (const SortedOrderCannotBuild& e) {
      r.error = e.what();
    } catch (const graphs::UnbuildableConfiguration& e) {
      r.error = e.what();
    } catch (const IllFormedScenario& e) {
      r.error = e.what();
    } catch (const BuildStalled& e) {
      r.error = e.what();
      r.stalled = true;
    }
    r.planning_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (progress) {
      std::lock_guard lock(progress_lock);
      progress(++done, builds.size());
    }
  });
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepResult& single = results[*single_sorted[runs[i].scenario]];
    if (single.makespan)
      results[i].baseline = paper_baseline_steps(*single.makespan, runs[i].teams);
  }
  results.resize(runs.size());
  return results;
}

}  // namespace voxplan::planning
