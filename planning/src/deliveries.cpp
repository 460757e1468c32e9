#include "voxplan/planning/deliveries.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <queue>
#include <random>

#include "stage_common.hpp"
#include "voxplan/planning/robot_spaces.hpp"

namespace voxplan::planning {

namespace {

constexpr Direction kUp = Direction::plus_z;
using detail::kStepsToLeaveDepot;

// The base cells of the outermost ring, in order around the rectangle.
std::vector<Cell> ring(const BaseRectangle& b) {
  std::vector<Cell> cells;
  for (std::int32_t x = b.min.x; x <= b.max.x; ++x) cells.push_back({x, b.min.y, 0});
  for (std::int32_t y = b.min.y + 1; y <= b.max.y; ++y) cells.push_back({b.max.x, y, 0});
  for (std::int32_t x = b.max.x - 1; x >= b.min.x && b.max.y > b.min.y; --x)
    cells.push_back({x, b.max.y, 0});
  for (std::int32_t y = b.max.y - 1; y > b.min.y && b.max.x > b.min.x; --y)
    cells.push_back({b.min.x, y, 0});
  return cells;
}

}  // namespace

std::vector<Stance> rim_endpoints(const Scenario& scenario, const Structure& structure,
                                  std::size_t count) {
  const std::vector<Cell> cells = ring(scenario.base);
  std::vector<Stance> endpoints;
  auto usable = [&](const Cell& c) {
    const int to_depot = std::abs(c.x - scenario.depot.x) + std::abs(c.y - scenario.depot.y);
    return to_depot > 2 && structure.is_foothold({c, kUp});
  };
  // Two ring cells per endpoint, then one left free.
  for (std::size_t i = 0; i + 1 < cells.size() && endpoints.size() < count;) {
    if (usable(cells[i]) && usable(cells[i + 1])) {
      endpoints.push_back(Stance::of({cells[i], kUp}, {cells[i + 1], kUp}));
      i += 3;
    } else {
      ++i;
    }
  }
  if (endpoints.size() < count) {
    throw IllFormedScenario("the base's rim holds " + std::to_string(endpoints.size()) +
                            " robot endpoints, " + std::to_string(count) +
                            " robots need a larger base");
  }
  return endpoints;
}

std::vector<Stance> given_endpoints(const Scenario& scenario, const Structure& structure,
                                    std::size_t count) {
  const std::vector<BaseCell>& given = scenario.endpoints;
  if (given.size() < count) {
    throw IllFormedScenario("the scenario lists " + std::to_string(given.size()) +
                            " robot endpoints, " + std::to_string(count) + " robots need one each");
  }
  // Cells no second foot may take: the depot, every listed endpoint, partners already chosen.
  std::vector<BaseCell> taken(given.begin(), given.end());
  taken.push_back(scenario.depot);
  const auto footprint = scenario.target.bounding_box();
  // Twice the distance of a base cell's centre from the footprint's centre (L1, in half cells).
  auto outwards = [&](const BaseCell& c) {
    if (scenario.target.empty()) return 0;
    return std::abs(2 * c.x - footprint.min.x - footprint.max.x) +
           std::abs(2 * c.y - footprint.min.y - footprint.max.y);
  };
  std::vector<Stance> endpoints;
  for (std::size_t i = 0; i < count; ++i) {
    const BaseCell e = given[i];
    std::array<BaseCell, 4> around{
        {{e.x + 1, e.y}, {e.x - 1, e.y}, {e.x, e.y + 1}, {e.x, e.y - 1}}};
    std::stable_sort(around.begin(), around.end(), [&](const BaseCell& a, const BaseCell& b) {
      return outwards(a) > outwards(b);
    });
    // A base cell's top a robot may stand on for the whole build: not under a voxel to come.
    auto standing = [&](const BaseCell& c) {
      return structure.is_foothold({{c.x, c.y, 0}, kUp}) &&
             !scenario.target.contains({c.x, c.y, 1});
    };
    const auto partner = std::find_if(around.begin(), around.end(), [&](const BaseCell& c) {
      return standing(c) && std::find(taken.begin(), taken.end(), c) == taken.end();
    });
    if (!standing(e) || partner == around.end()) {
      throw IllFormedScenario("endpoint [" + std::to_string(e.x) + ", " + std::to_string(e.y) +
                              "] has no free base cell beside it for a SOLL-E's second foot");
    }
    taken.push_back(*partner);
    endpoints.push_back(Stance::of({{e.x, e.y, 0}, kUp}, {{partner->x, partner->y, 0}, kUp}));
  }
  return endpoints;
}

std::vector<Stance> robot_endpoints(const Scenario& scenario, const Structure& structure,
                                    std::size_t count) {
  return scenario.endpoints.empty() ? rim_endpoints(scenario, structure, count)
                                    : given_endpoints(scenario, structure, count);
}

Scenario site_for_robots(const Scenario& scenario, std::size_t robots) {
  if (!scenario.endpoints.empty()) {  // the user placed the robots: the site stays as given
    Structure structure(scenario);
    for (const Cell& c : scenario.target.cells()) structure.place(c);
    given_endpoints(scenario, structure, robots);
    return scenario;
  }
  for (std::int32_t margin = kDefaultBaseMargin;; ++margin) {
    Scenario site = scenario;
    if (!scenario.base_given) {
      site.base = default_base(scenario.target, margin);
      if (!scenario.depot_given) site.depot = default_depot(site.base);
    }
    Structure structure(site);
    for (const Cell& c : site.target.cells()) structure.place(c);
    try {
      rim_endpoints(site, structure, robots);
      return site;
    } catch (const IllFormedScenario&) {
      if (scenario.base_given || margin > 4096) throw;
    }
  }
}

std::vector<Stance> depot_stances(const Structure& structure, const BaseCell& depot,
                                  const SolleModel& model) {
  const Face top{{depot.x, depot.y, 0}, kUp};
  std::vector<Stance> result;
  if (!structure.is_foothold(top)) return result;
  for (const auto& [g, kind] : adjacent_footholds(structure, top, model))
    result.push_back(Stance::of(top, g));
  return result;
}

std::vector<Stance> handoff_stances(const Structure& structure, const Cell& cell,
                                    const SolleModel& model) {
  std::vector<Stance> result;
  for (const Direction side : geometry::kDirections) {
    const Cell beside = geometry::neighbour(cell, side);
    for (const Direction d : geometry::kDirections) {
      const Face f{geometry::neighbour(beside, geometry::opposite(d)),
                   d};  // a foot whose outside is `beside`
      if (!structure.is_foothold(f)) continue;
      for (const auto& [g, kind] : adjacent_footholds(structure, f, model)) {
        const Stance s = Stance::of(f, g);
        const auto occupied = stance_cells(s);
        if (std::find(occupied.begin(), occupied.end(), cell) != occupied.end()) continue;
        if (std::find(result.begin(), result.end(), s) == result.end()) result.push_back(s);
      }
    }
  }
  return result;
}

Plan plan_deliveries(const Scenario& given, const DeliveryOptions& options, DeliveryStats* stats) {
  const auto started = std::chrono::steady_clock::now();
  const Scenario scenario = site_for_robots(given, options.robots);
  Structure structure(scenario);
  for (const Cell& c : scenario.target.cells()) structure.place(c);
  const SolleModel& model = options.model.soll_e;
  const Timings& timings = options.model.timings;
  const SolleSpace space{structure, model};

  const std::vector<Stance> endpoints = robot_endpoints(scenario, structure, options.robots);
  const std::vector<Stance> loading = depot_stances(structure, scenario.depot, model);
  if (loading.empty()) throw IllFormedScenario("no SOLL-E can stand on the depot");
  // Task cells: free cells face-adjacent to the structure with somewhere to hand off, each with
  // its hand-off stances (computed once).
  std::vector<Cell> candidates;
  for (const Cell& v : scenario.target.cells()) {
    for (const Direction d : geometry::kDirections) {
      const Cell c = geometry::neighbour(v, d);
      if (c.z >= 1 && !structure.is_occupied(c)) candidates.push_back(c);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<Cell> task_cells;
  std::vector<std::vector<Stance>> task_handoffs;
  for (const Cell& c : candidates) {
    std::vector<Stance> handoffs = handoff_stances(structure, c, model);
    if (handoffs.empty()) continue;
    task_cells.push_back(c);
    task_handoffs.push_back(std::move(handoffs));
  }
  if (task_cells.empty())
    throw IllFormedScenario("no free cell beside the structure can be reached for a hand-off");

  Plan plan;
  plan.scenario = scenario.name;
  plan.base = scenario.base;
  plan.depot = scenario.depot;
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
  std::int64_t depot_free_from = 0;  // after the last planned load, its robot has left the depot
  std::vector<std::int64_t> depot_distance(options.robots);
  for (RobotId r = 0; r < options.robots; ++r)
    depot_distance[r] = detail::fewest_moves({&endpoints[r], 1}, loading);
  while (!free_at.empty()) {
    const auto [free_time, r] = free_at.top();
    free_at.pop();
    if (done[r] == options.tasks_per_robot) continue;
    // The depot serves one robot at a time: start no earlier than the depot could be reached just
    // as it frees up (the robot waits at its endpoint instead, so the search needs no long waits).
    const std::int64_t earliest = depot_free_from - depot_distance[r] - options.depot_lead;
    if (earliest > free_time) {
      free_at.emplace(earliest, r);
      continue;
    }
    const std::int64_t t = free_time;
    const std::size_t task = rng() % task_cells.size();
    const Cell target = task_cells[task];
    MultiLabelRequest<Stance> request{
        endpoints[r],
        t,
        {{loading, timings.load}, {task_handoffs[task], timings.handoff}},
        endpoints[r]};
    const auto path = multi_label_astar(space, request, table, r, options.limits);
    expansions += path.expansions;
    if (!path.status) {
      throw std::runtime_error("robot " + std::to_string(r) + ", task " +
                               std::to_string(done[r] + 1) + ": " + path.status.to_string());
    }
    detail::reserve_path<SolleSpace>(table, path.poses, t, r);
    auto& timeline = plan.robots[r].stances;
    while (static_cast<std::int64_t>(timeline.size()) < t + 1) timeline.push_back(endpoints[r]);
    timeline.insert(timeline.end(), path.poses.begin() + 1, path.poses.end());
    plan.events.push_back({path.goal_times[0], PlanEvent::load, r, std::nullopt, std::nullopt});
    depot_free_from =
        std::max(depot_free_from, path.goal_times[0] + timings.load + kStepsToLeaveDepot);
    plan.events.push_back({path.goal_times[1], PlanEvent::handoff, r, std::nullopt, target});
    ++done[r];
    free_at.emplace(t + static_cast<std::int64_t>(path.poses.size()) - 1, r);
  }
  for (const RobotTrajectory& robot : plan.robots) {
    plan.makespan =
        std::max<std::int64_t>(plan.makespan, static_cast<std::int64_t>(robot.stances.size()) - 1);
  }
  for (RobotTrajectory& robot : plan.robots)
    robot.stances.resize(static_cast<std::size_t>(plan.makespan) + 1, endpoints[robot.id]);
  std::sort(plan.events.begin(), plan.events.end(), [](const PlanEvent& a, const PlanEvent& b) {
    return std::tie(a.t, a.robot, a.type) < std::tie(b.t, b.robot, b.type);
  });
  if (stats) {
    stats->expansions = expansions;
    stats->planning_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  return plan;
}

}  // namespace voxplan::planning
