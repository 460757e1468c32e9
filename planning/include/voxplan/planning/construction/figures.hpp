// The figures of a build that do not depend on how it was planned: lower bounds on the build time
// and how each role spent it (docs/algorithms.md, "Construction and bounds").
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "voxplan/planning/model/plan.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::planning {

/// Lower bounds on the build time (the step the last voxel is placed) that hold for every plan
/// under the robot model on the site, whatever the order (docs/algorithms.md, "Bounds"):
///  - depot: the single depot loads one voxel at a time, and each load holds the depot's cell for
///    load + 2 steps (moving in and out); then the last voxel is still to be handed off and bolted;
///  - work: each team's cargo robot carries its voxels one by one, each trip at least the load,
///    the hand-off and the moves between the depot and the voxel there and back, shared evenly.
struct BuildTimeBounds {
  std::int64_t depot = 0;
  std::int64_t work = 0;
  std::int64_t lower() const { return std::max(depot, work); }
};

/// Relays of unknown reach (a plan read from a file): build_time_bounds' relay_moves.
inline constexpr std::int64_t kAnyRelay = std::numeric_limits<std::int64_t>::max();

/// The bounds for `teams` teams whose cargo robots start at `cargo_endpoints` on `site`. With
/// `relay_moves` > 0 they hold for builds in which cranes relay (take a voxel at a stance up to
/// that many moves from a crane stance of its cell and carry it the rest; kAnyRelay: any number),
/// where the cargo robots' trips are shorter. O(n + endpoints).
BuildTimeBounds build_time_bounds(const Scenario& site, std::span<const Stance> cargo_endpoints,
                                  std::size_t teams, const Timings& timings,
                                  std::int64_t relay_moves = 0);

/// True if some crane of `plan` held a voxel for longer than the hand-off and the bolting, as a
/// crane that relays does (it may also have waited for its bolter): build_time_bounds for such a
/// plan, not knowing the relays' reach, takes kAnyRelay. O((events + robots) log).
bool may_relay(const Plan& plan);

/// How one role's robots spent the build time, as fractions of it, averaged over the role's robots:
/// busy (moving or working: loading, handing off, holding, bolting), and waiting (standing still
/// away from the endpoint, not working). The rest of the time they are parked at their endpoints.
struct RoleUsage {
  double busy = 0;
  double waiting = 0;
};

/// Usage of each role (index: Role::cargo, crane, bolter) over steps [0, build_time), from the
/// plan's trajectories and events alone. O(robots · build_time).
std::array<RoleUsage, 3> role_usage(const Plan& plan, std::int64_t build_time);

/// The moves each role's robots make (index: Role::cargo, crane, bolter), a move being a change of
/// pose from one step to the next: what any plan of the build must write out, so a planner's time
/// is at least proportional to their sum (docs/results.md, "Scaling"). O(runs).
std::array<std::size_t, 3> role_moves(const Plan& plan);

/// How one depot was used: the loads (and unloads) done at it, and the steps from the start of the
/// first to the end of the last at which a robot stood in the depot's cell (loading, or moving in
/// and out) and at which none did. Between two loads a robot takes at least a step to leave the
/// cell and the next one a step to come in (the depot bound's load + 2); idle steps beyond those
/// are cargo robots arriving late (issue 10, "pacing").
struct DepotUsage {
  BaseCell depot;
  std::size_t loads = 0;
  std::int64_t first = 0;  ///< [first, end): the first load's start to the last's end (0, 0: none)
  std::int64_t end = 0;
  std::int64_t occupied = 0;  ///< steps of [first, end) with a robot in the depot's cell
  std::int64_t idle() const { return end - first - occupied; }
  /// occupied / (end - first), 0 for a depot that loaded nothing.
  double utilisation() const {
    return end > first ? static_cast<double>(occupied) / static_cast<double>(end - first) : 0.0;
  }
};

/// Usage of each of the plan's depots (in `plan.depots`' order), from its load and unload events
/// (an event is at the depot on whose top face its robot has a foot then) and the SOLL-Es'
/// trajectories. O(events · depots + SOLL-Es · steps).
std::vector<DepotUsage> depot_usage(const Plan& plan);

}  // namespace voxplan::planning
