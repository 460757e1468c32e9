// Building a structure with teams of robots (paper §III.C and §IV): each team — a cargo SOLL-E, a
// crane SOLL-E and a bolter MMIC-I — places voxels one at a time, following G_C (the paper's
// order) or the lexicographic (z, y, x) order, with every path planned by Multi-Label A*.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "voxplan/error.hpp"
#include "voxplan/planning/model/plan.hpp"
#include "voxplan/planning/search/multi_label_astar.hpp"
#include "voxplan/planning/site/site.hpp"

namespace voxplan::planning {

/// Which order the teams follow.
enum class OrderKind : std::uint8_t {
  paper,  ///< G_C: a team takes a node and builds it in its order (§III.C)
  sorted  ///< the lexicographic baseline: voxels sorted by z, then y, then x (§IV)
};
std::string_view to_string(OrderKind kind);

/// Thrown when the sorted order cannot build a configuration: some voxel above the first layer
/// has no face-neighbour before it in (z, y, x) order, so it could never be attached (an overhang).
class SortedOrderCannotBuild : public Error {
 public:
  SortedOrderCannotBuild(const std::string& message, Cell cell)
      : Error(message), cell_(cell) {}
  /// The first such voxel in (z, y, x) order.
  const Cell& cell() const { return cell_; }

 private:
  Cell cell_;
};

/// Thrown when a build cannot be finished: no team can claim any voxel still to be built and
/// nothing will change (no placement is pending, no team's robots can be sent home), or, with every
/// voxel placed, some team's robots cannot get back to their endpoints. A limitation of the
/// planner, not of the input; the stress runs of docs/results.md found three stalls, each fixed
/// with a regression test.
class BuildStalled : public Error {
 public:
  BuildStalled(const std::string& message, std::size_t unclaimed)
      : Error(message), unclaimed_(unclaimed) {}
  /// Voxels not yet claimed when the build stalled (0 if robots could not get home).
  std::size_t unclaimed() const { return unclaimed_; }

 private:
  std::size_t unclaimed_;
};

/// The voxels of `target` in (z, y, x) order.
/// @throws SortedOrderCannotBuild naming the first voxel that order could not attach. O(n log n).
std::vector<Cell> sorted_build_order(const geometry::Configuration& target);

/// Options of `plan_construction`.
struct ConstructionOptions {
  std::size_t teams = 1;
  OrderKind order = OrderKind::paper;
  /// Draws which rim endpoints each team gets; the plan is a function of the scenario, the options
  /// and this seed only.
  std::uint64_t seed = 1;
  RobotModel model;
  /// A search that fails within these limits is given up and its claim tried again later, so
  /// they are lower than a single request's default: `limits` for robots going to park or home,
  /// `trip_limits` for a cargo robot's trip (depot, hand-off, home), which seldom needs more than a
  /// few thousand expansions when it can be served at all (measured: docs/results.md).
  SearchLimits limits{100'000};
  SearchLimits trip_limits{20'000};
  /// As in DeliveryOptions: how far ahead of the depot freeing up a cargo robot may set out.
  std::int64_t depot_lead = 8;
};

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

/// The outcome of a build.
struct ConstructionResult {
  Plan plan;
  /// The scenario as built on: the base (and default depot) grown until the rim holds every robot.
  Scenario site;
  /// The step at which the last voxel becomes part of the structure (the paper's build time). The
  /// plan goes on until every robot is back at its endpoint (plan.makespan >= build_time).
  std::int64_t build_time = 0;
  BuildTimeBounds bounds;
  std::size_t searches = 0;
  std::size_t expansions = 0;
  /// Searches that gave up (not in time, or the expansion limit), and claims undone because a
  /// robot could not be served for now (docs/robot-model.md).
  std::size_t failed_searches = 0;
  std::size_t undone_claims = 0;
  double planning_seconds = 0;
};

/// Builds `scenario`'s target with `options.teams` teams (§III.C, §IV).
///
/// Team k has robots 3k (cargo), 3k + 1 (crane) and 3k + 2 (bolter); the two SOLL-Es get the
/// scenario's listed endpoints 2k and 2k + 1 (given_endpoints) or, if it lists none, flat endpoints
/// on the base rim (rim_endpoints, drawn with the seed), and the bolter the base cell under its
/// crane's endpoint. A free team takes a voxel — paper: from its node (a new one by
/// choose_node_for_team when its node has none left), sorted: from the (z, y, x) order; in both the
/// first unclaimed voxel whose face-neighbours earlier in that order are placed, which keeps every
/// placement sequence valid — and plans, in this order, with MLA* around every reservation made so
/// far: the bolter to a structure cell face-adjacent to the voxel and the crane to a crane stance
/// of it (crane_stances), both parking there, then the cargo robot to the depot (load), to a stance
/// with a cell face-adjacent to the crane's (hand-off, once crane and bolter are in place) and on
/// towards its endpoint. The voxel's cell is closed to SOLL-E bodies from the claim on and is part
/// of the structure from the end of the bolting; crane and bolter stay parked until their team's
/// next placement. A claim whose robots cannot be served for now is undone and tried again after
/// the next change (docs/robot-model.md, "Construction by teams").
///
/// @throws IllFormedScenario if the site cannot hold the robots; SortedOrderCannotBuild for the
///         sorted order on an overhang; graphs::UnbuildableConfiguration for the paper order on a
///         configuration with no valid order; std::invalid_argument for no teams or moves longer
///         than one step; BuildStalled if the build cannot be finished.
ConstructionResult plan_construction(const Scenario& scenario, const ConstructionOptions& options);

}  // namespace voxplan::planning
