// The stand-alone delivery mode: many SOLL-Es carrying voxels from the depot to hand-off stances
// around a prebuilt structure, lifelong, each with a dedicated endpoint (Ma, Li, Kumar, Koenig
// 2017).
#pragma once

#include <cstdint>

#include "voxplan/planning/model/plan.hpp"
#include "voxplan/planning/search/multi_label_astar.hpp"
#include "voxplan/planning/site/site.hpp"

namespace voxplan::planning {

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

/// The most deliveries (robots x tasks per robot) plan_deliveries takes: 3,000 robots with 100,000
/// tasks each (3·10^8, each a search) ran on for half an hour before it was stopped; 10^6 is about
/// a quarter of an hour on this project's machine.
inline constexpr std::size_t kMaxDeliveries = 1'000'000;

/// Figures of a run.
struct DeliveryStats {
  std::size_t expansions = 0;
  double planning_seconds = 0;
};

/// Plans the deliveries on `site_for_robots(scenario, robots)`: the scenario's voxels stand from
/// the start; each robot, from its endpoint, goes to the depot (load), to a hand-off stance next to
/// a random free cell adjacent to the structure (handoff), and back to its endpoint,
/// `tasks_per_robot` times. Robots are served in the order they become free (ties by id); each path
/// is planned by Multi-Label A* around the reservations of all paths planned before and avoids
/// every other robot's endpoint, so a robot at its endpoint can always wait and every request on a
/// well-formed scenario succeeds.
/// @throws IllFormedScenario; std::invalid_argument for more than kMaxDeliveries deliveries;
///         std::runtime_error if a search hits its limits.
Plan plan_deliveries(const Scenario& scenario, const DeliveryOptions& options,
                     DeliveryStats* stats = nullptr);

}  // namespace voxplan::planning
