// Sweeps: many builds — scenarios x orders x team counts — on worker threads (paper §IV, Figs.
// 6-8).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "voxplan/planning/construction/construction.hpp"

namespace voxplan::planning {

/// One build of a sweep.
struct SweepRun {
  std::size_t scenario = 0;  ///< index into the sweep's scenarios
  OrderKind order = OrderKind::paper;
  std::size_t teams = 1;
};

/// Every run of a sweep, in a fixed order (scenario, then order as given, then teams ascending),
/// keeping every n-th one from the i-th on (`shard` = i of n, 0-based): shards 0..n-1 together hold
/// each run exactly once, so their CSVs concatenate into the full sweep.
/// @pre shard_count >= 1, shard_index < shard_count, teams_min >= 1.
std::vector<SweepRun> sweep_runs(std::size_t scenarios, const std::vector<OrderKind>& orders,
                                 std::size_t teams_min, std::size_t teams_max,
                                 std::size_t shard_index = 0, std::size_t shard_count = 1);

/// The outcome of one run.
struct SweepResult {
  SweepRun run;
  /// Unset when the run could not be built (`error` says why, e.g. the sorted order on an
  /// overhang).
  std::optional<std::int64_t> makespan;
  /// The paper's baseline: the sorted order's single-team build time divided by the teams (unset
  /// when the sorted order cannot build the scenario).
  std::optional<double> baseline;
  std::int64_t lower_bound = 0;
  double planning_seconds = 0;
  std::string error;
  /// The run could not be built because the planner stalled (BuildStalled), not because of the
  /// scenario; the sweep goes on with the other runs.
  bool stalled = false;
};

/// Runs `runs` on `jobs` worker threads. Each run depends only on its scenario, order, team count
/// and `options` (teams and order overridden), so the results — all but planning_seconds — are the
/// same whatever `jobs`. The single-team sorted build of each scenario, needed by the baselines, is
/// run once. `progress(done, total)` is called from one thread at a time after each build.
std::vector<SweepResult> run_sweep(
    const std::vector<Scenario>& scenarios, const std::vector<SweepRun>& runs,
    const ConstructionOptions& options, std::size_t jobs,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace voxplan::planning
