#include "voxplan/planning/construction/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "voxplan/geometry/detail/parallel_for.hpp"
#include "voxplan/graphs/unbuildable.hpp"

namespace voxplan::planning {

std::vector<SweepRun> sweep_runs(std::size_t scenarios, const SweepAxes& axes,
                                 std::size_t shard_index, std::size_t shard_count) {
  if (shard_count == 0 || shard_index >= shard_count)
    throw std::invalid_argument("a shard i/n needs 0 <= i < n");
  if (axes.teams_min == 0 || axes.teams_min > axes.teams_max)
    throw std::invalid_argument("a team range needs 1 <= min <= max");
  std::vector<SweepRun> runs;
  std::size_t k = 0;
  for (std::size_t s = 0; s < scenarios; ++s)
    for (const std::size_t depots : axes.depots)
      for (const std::uint64_t seed : axes.seeds)
        for (const ClaimRule claims : axes.claims)
          for (const OrderKind order : axes.orders)
            for (std::size_t teams = axes.teams_min; teams <= axes.teams_max; ++teams, ++k)
              if (k % shard_count == shard_index)
                runs.push_back({s, order, teams, depots, seed, claims});
  return runs;
}

namespace {

// The single-team sorted build a run's baseline comes from.
SweepRun baseline_run(const SweepRun& run) {
  SweepRun single = run;
  single.order = OrderKind::sorted;
  single.teams = 1;
  return single;
}

}  // namespace

std::vector<SweepResult> run_sweep(const std::vector<Scenario>& scenarios,
                                   const std::vector<SweepRun>& runs,
                                   const ConstructionOptions& options, std::size_t jobs,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  // Builds: every run, plus the single-team sorted build of each scenario, depots and seed for
  // the baselines (shared with the run itself when the sweep has it).
  std::vector<SweepRun> builds = runs;
  // Builds by what makes them distinct, to find each baseline's build in O(log runs).
  auto key = [](const SweepRun& r) {
    return std::tuple(r.scenario, r.depots, r.seed, r.claims, r.order, r.teams);
  };
  std::map<decltype(key(runs.front())), std::size_t> index;
  for (std::size_t i = 0; i < builds.size(); ++i) index.emplace(key(builds[i]), i);
  std::vector<std::size_t> single_sorted(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun single = baseline_run(runs[i]);
    const auto [at, fresh] = index.emplace(key(single), builds.size());
    if (fresh) builds.push_back(single);
    single_sorted[i] = at->second;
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
    o.seed = r.run.seed;
    o.claims = r.run.claims;
    const auto started = std::chrono::steady_clock::now();
    try {
      const Scenario& given = scenarios.at(r.run.scenario);
      const Scenario scenario =
          r.run.depots == 0 ? given : with_default_depots(given, r.run.depots);
      const ConstructionResult built = plan_construction(scenario, o);
      r.makespan = built.build_time;
      r.lower_bound = built.bounds.lower();
      r.depots = built.site.depots.size();
    } catch (const SortedOrderCannotBuild& e) {
      r.error = e.what();
    } catch (const graphs::UnbuildableConfiguration& e) {
      r.error = e.what();
    } catch (const IllFormedScenario& e) {
      r.error = e.what();
    } catch (const InvalidScenario& e) {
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
    const SweepResult& single = results[single_sorted[i]];
    if (single.makespan)
      results[i].baseline = paper_baseline_steps(*single.makespan, runs[i].teams);
  }
  results.resize(runs.size());
  return results;
}

}  // namespace voxplan::planning
