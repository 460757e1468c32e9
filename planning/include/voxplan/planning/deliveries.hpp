// The stand-alone delivery mode: many SOLL-Es carrying voxels from the depot to hand-off stances
// around a prebuilt structure, lifelong, each with a dedicated endpoint (Ma, Li, Kumar, Koenig
// 2017).
#pragma once

#include <cstdint>
#include <stdexcept>

#include "voxplan/planning/multi_label_astar.hpp"
#include "voxplan/planning/plan.hpp"

namespace voxplan::planning {

/// Thrown when a scenario is not well-formed for the robots asked for (docs/robot-model.md).
class IllFormedScenario : public Error {
 public:
  using Error::Error;
};

/// Options of `plan_deliveries`.
struct DeliveryOptions {
  std::size_t robots = 4;
  std::size_t tasks_per_robot = 5;
  std::uint64_t seed = 1;
  RobotModel model;
  SearchLimits limits;
  /// How many steps before the depot frees up (less the robot's lower-bound travel time) a robot
  /// may set out: a small queue at the depot keeps it busy, a long one makes every search wait.
  std::int64_t depot_lead = 8;
};

/// Figures of a run.
struct DeliveryStats {
  std::size_t expansions = 0;
  double planning_seconds = 0;
};

/// The dedicated endpoints of `count` SOLL-Es: flat stances on the outermost ring of the base,
/// two base cells each, kept two cells away from the depot and from each other's cells, so every
/// robot leaves its endpoint inwards and no endpoint lies on another robot's way.
/// @throws IllFormedScenario if the ring is too short for `count` robots.
std::vector<Stance> rim_endpoints(const Scenario& scenario, const Structure& structure,
                                  std::size_t count);

/// The endpoints the scenario lists, as SOLL-E stances, for the first `count` of them in the
/// order listed: a flat stance with one foot on the listed base cell and the other on the
/// face-adjacent base cell farthest from the structure's footprint (ties: +x, -x, +y, -y) that is
/// not the depot, not listed, not taken by an earlier endpoint and not covered by a voxel. The
/// user's placement is trusted: unlike rim endpoints, these may stand in other robots' way.
/// @throws IllFormedScenario if fewer than `count` are listed or one has no free cell beside it.
/// O(count · listed).
std::vector<Stance> given_endpoints(const Scenario& scenario, const Structure& structure,
                                    std::size_t count);

/// The robots' endpoints: the scenario's own (given_endpoints) if it lists any, else rim_endpoints.
std::vector<Stance> robot_endpoints(const Scenario& scenario, const Structure& structure,
                                    std::size_t count);

/// The scenario with room for `robots` endpoints: a defaulted base (and depot) is grown, margin by
/// margin, until its rim holds them; a given base, or a scenario that lists its endpoints, is kept
/// as it is. @throws IllFormedScenario if it cannot hold them.
Scenario site_for_robots(const Scenario& scenario, std::size_t robots);

/// The loading stances: those with a foot on the depot's top face.
std::vector<Stance> depot_stances(const Structure& structure, const BaseCell& depot,
                                  const SolleModel& model);

/// The hand-off stances next to `cell`: stances with an outside cell face-adjacent to it (and not
/// covering it).
std::vector<Stance> handoff_stances(const Structure& structure, const Cell& cell,
                                    const SolleModel& model);

/// Plans the deliveries on `site_for_robots(scenario, robots)`: the scenario's voxels stand from
/// the start; each robot, from its endpoint, goes to the depot (load), to a hand-off stance next to
/// a random free cell adjacent to the structure (handoff), and back to its endpoint,
/// `tasks_per_robot` times. Robots are served in the order they become free (ties by id); each path
/// is planned by Multi-Label A* around the reservations of all paths planned before and avoids
/// every other robot's endpoint, so a robot at its endpoint can always wait and every request on a
/// well-formed scenario succeeds.
/// @throws IllFormedScenario; std::runtime_error if a search hits its limits.
Plan plan_deliveries(const Scenario& scenario, const DeliveryOptions& options,
                     DeliveryStats* stats = nullptr);

}  // namespace voxplan::planning
