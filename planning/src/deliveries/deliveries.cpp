#include "voxplan/planning/deliveries/deliveries.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>

#include "voxplan/planning/search/multi_label_astar.hpp"
#include "voxplan/planning/search/reserve_path.hpp"
#include "voxplan/planning/search/robot_spaces.hpp"
#include "voxplan/planning/site/depot.hpp"
#include "voxplan/planning/site/site.hpp"

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;

namespace {

/// The cells voxels are delivered to: free cells face-adjacent to the structure with somewhere to
/// hand off, each with its hand-off stances (computed once).
struct DeliveryTasks {
  std::vector<Cell> cells;
  std::vector<std::vector<Stance>> handoffs;
};

// The free cells beside the structure with a hand-off stance a robot can reach from a depot (the
// structure does not change in deliveries: one breadth-first search from the loading stances says
// which stances are reachable; a cavity the target seals has none).
DeliveryTasks delivery_tasks(const Scenario& scenario, const Structure& structure,
                             const SolleModel& model, const LandmarkDistances<SolleSpace>& reach) {
  std::vector<Cell> candidates;
  for (const Cell& v : scenario.target.cells()) {
    for (const Direction d : geometry::kDirections) {
      const Cell c = geometry::neighbour(v, d);
      if (c.z >= 1 && !structure.is_occupied(c)) candidates.push_back(c);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  DeliveryTasks tasks;
  for (const Cell& c : candidates) {
    std::vector<Stance> handoffs = handoff_stances(structure, c, model);
    std::erase_if(handoffs, [&](const Stance& s) { return reach.to(s) < 0; });
    if (handoffs.empty()) continue;
    tasks.cells.push_back(c);
    tasks.handoffs.push_back(std::move(handoffs));
  }
  if (tasks.cells.empty())
    throw IllFormedScenario("no free cell beside the structure can be reached for a hand-off");
  return tasks;
}

}  // namespace

Plan plan_deliveries(const Scenario& given, const DeliveryOptions& options, DeliveryStats* stats) {
  const auto started = std::chrono::steady_clock::now();
  if (options.tasks_per_robot > 0 && options.robots > kMaxDeliveries / options.tasks_per_robot) {
    throw std::invalid_argument(
        std::to_string(options.robots) + " robots x " + std::to_string(options.tasks_per_robot) +
        " tasks are more deliveries than the limit of " + std::to_string(kMaxDeliveries));
  }
  const Scenario scenario = site_for_robots(given, options.robots);
  Structure structure(scenario);
  for (const Cell& c : scenario.target.cells()) structure.place(c);
  const SolleModel& model = options.model.soll_e;
  const Timings& timings = options.model.timings;
  const SolleSpace space{structure, model};

  const std::vector<Stance> endpoints = robot_endpoints(scenario, structure, options.robots);
  DepotPacers depot(site_loading_stances(scenario, structure, model), options.depot_lead);
  const LandmarkDistances<SolleSpace> from_depots(space, depot.loading_stances());
  const DeliveryTasks tasks = delivery_tasks(scenario, structure, model, from_depots);
  Plan plan;
  plan.scenario = scenario.name;
  plan.base = scenario.base;
  plan.depots = scenario.depots;
  plan.timings = timings;
  plan.prebuilt = true;
  ReservationTable table(structure.bounds().first, structure.bounds().second);
  for (RobotId r = 0; r < options.robots; ++r) {
    RobotTrajectory robot;
    robot.id = r;
    robot.kind = RobotKind::soll_e;
    robot.role = Role::cargo;
    robot.stances.push_back(endpoints[r]);
    plan.robots.push_back(std::move(robot));
    for (const Cell& c : stance_cells(endpoints[r])) table.reserve_endpoint(c, r);
  }

  std::mt19937_64 rng(options.seed);
  std::vector<std::size_t> done(options.robots, 0);
  using Free = std::pair<std::int64_t, RobotId>;
  std::priority_queue<Free, std::vector<Free>, std::greater<>> free_at;
  for (RobotId r = 0; r < options.robots; ++r) free_at.emplace(0, r);
  std::size_t expansions = 0;
  while (!free_at.empty()) {
    const auto [free_time, r] = free_at.top();
    free_at.pop();
    if (done[r] == options.tasks_per_robot) continue;
    // The depot serves one robot at a time: start no earlier than the depot could be reached just
    // as it frees up (the robot waits at its endpoint instead, so the search needs no long waits).
    const std::int64_t earliest = depot.earliest_departure(endpoints[r]);
    if (earliest > free_time) {
      free_at.emplace(earliest, r);
      continue;
    }
    const std::int64_t t = free_time;
    const std::size_t task = rng() % tasks.cells.size();
    const Cell target = tasks.cells[task];
    MultiLabelRequest<Stance> request{
        endpoints[r],
        t,
        {{depot.loading_stances(), timings.load}, {tasks.handoffs[task], timings.handoff}},
        endpoints[r]};
    const auto path = multi_label_astar(space, request, table, r, options.limits);
    expansions += path.expansions;
    if (!path.status) {
      throw std::runtime_error("robot " + std::to_string(r) + ", task " +
                               std::to_string(done[r] + 1) + ": " + path.status.to_string());
    }
    reserve_path<SolleSpace>(table, path.poses, t, r);
    auto& timeline = plan.robots[r].stances;
    timeline.resize(static_cast<std::size_t>(t) + 1, endpoints[r]);
    timeline.append(path.poses.begin() + 1, path.poses.end());
    plan.events.push_back({path.goal_times[0], PlanEvent::load, r, std::nullopt, std::nullopt});
    depot.record_load(path.poses[static_cast<std::size_t>(path.goal_times[0] - t)],
                      path.goal_times[0], timings.load);
    plan.events.push_back({path.goal_times[1], PlanEvent::handoff, r, std::nullopt, target});
    ++done[r];
    free_at.emplace(t + static_cast<std::int64_t>(path.poses.size()) - 1, r);
  }
  finish_plan(plan);
  if (stats) {
    stats->expansions = expansions;
    stats->planning_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  return plan;
}

}  // namespace voxplan::planning
