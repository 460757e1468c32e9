// The figures of a build that do not depend on how it was planned: lower bounds on the build time
// and how each role spent it (docs/algorithms.md, "Construction and bounds").
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>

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

/// The bounds for `teams` teams whose cargo robots start at `cargo_endpoints` on `site`.
/// O(n + endpoints).
BuildTimeBounds build_time_bounds(const Scenario& site, std::span<const Stance> cargo_endpoints,
                                  std::size_t teams, const Timings& timings);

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

}  // namespace voxplan::planning
