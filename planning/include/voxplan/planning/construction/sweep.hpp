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
  /// Default depots to place (with_default_depots); 0 keeps the scenario's own.
  std::size_t depots = 0;
  std::uint64_t seed = 1;
  ClaimRule claims = ClaimRule::ready;
  friend bool operator==(const SweepRun&, const SweepRun&) = default;
};

/// What a sweep varies.
struct SweepAxes {
  std::vector<OrderKind> orders{OrderKind::paper, OrderKind::sorted};
  std::size_t teams_min = 1;
  std::size_t teams_max = 16;
  std::vector<std::size_t> depots{0};  ///< 0: the scenario's own depots
  std::vector<std::uint64_t> seeds{1};
  std::vector<ClaimRule> claims{ClaimRule::ready};
};

/// Every run of a sweep, in a fixed order (scenario, depots, seed, claims, order, then teams,
/// each as given), keeping every n-th one from the i-th on (`shard` = i of n, 0-based): shards
/// 0..n-1 together hold each run exactly once, so their CSVs concatenate into the full sweep.
/// @throws std::invalid_argument unless shard_count >= 1, shard_index < shard_count and
/// 1 <= teams_min <= teams_max. O(runs).
std::vector<SweepRun> sweep_runs(std::size_t scenarios, const SweepAxes& axes,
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
  /// The depots the build had.
  std::size_t depots = 0;
  double planning_seconds = 0;
  std::string error;
  /// The run could not be built because the planner stalled (BuildStalled), not because of the
  /// scenario; the sweep goes on with the other runs.
  bool stalled = false;
};

/// Runs `runs` on `jobs` worker threads. Each run depends only on its scenario, order, team count,
/// depots, seed and `options` (those overridden), so the results — all but planning_seconds — are
/// the same whatever `jobs`. The single-team sorted build of each scenario, depots and seed, needed
/// by the baselines, is run once. `progress(done, total)` is called from one thread at a time after
/// each build.
std::vector<SweepResult> run_sweep(
    const std::vector<Scenario>& scenarios, const std::vector<SweepRun>& runs,
    const ConstructionOptions& options, std::size_t jobs,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace voxplan::planning
