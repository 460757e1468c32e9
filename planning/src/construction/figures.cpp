#include "voxplan/planning/construction/figures.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "voxplan/planning/site/lattice_distance.hpp"

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;

namespace {

constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

}  // namespace

BuildTimeBounds build_time_bounds(const Scenario& site, std::span<const Stance> cargo_endpoints,
                                  std::size_t teams, const Timings& timings,
                                  std::int64_t relay_moves) {
  BuildTimeBounds bounds;
  const auto cells = site.target.cells();
  if (cells.empty() || teams == 0) return bounds;
  // The cells a loading robot's foot faces into, one per depot.
  std::vector<Cell> depots;
  for (const BaseCell& d : site.depots) depots.push_back({d.x, d.y, 1});
  auto to_nearest_depot = [&](const Cell& v) {
    int best = std::numeric_limits<int>::max();
    for (const Cell& d : depots) best = std::min(best, geometry::manhattan_distance(d, v));
    return best;
  };
  // Moves from a loading stance to a hand-off stance for v: a loading robot has a cell at a depot
  // and its other cell within 2 of it; a hand-off stance has a cell within 2 of v (next to the
  // crane, next to v); a move keeps one cell and puts the other within 2 of it, so the nearest
  // cell to v gets at most 2 closer per move.
  // And by lattice steps: a loading stance has its other cell within one step of the depot cell,
  // a hand-off stance a cell within two of v (face-adjacent to a crane cell, which is within one
  // step of v), and the nearest cell moves at most one step per move: L - 3 moves at least.
  std::vector<LatticeDistances> from_depot;
  for (const Cell& d : depots) from_depot.emplace_back(site, d);
  auto trip = [&](const Cell& v) -> std::int64_t {
    std::int64_t moves = std::max(0, (to_nearest_depot(v) - 4 + 1) / 2);
    int steps = std::numeric_limits<int>::max();
    for (const LatticeDistances& distance : from_depot) {
      const int l = distance.to(v);
      if (l >= 0) steps = std::min(steps, l);
    }
    if (steps != std::numeric_limits<int>::max()) moves = std::max<std::int64_t>(moves, steps - 3);
    return moves;
  };
  // First arrival at a loading stance.
  std::int64_t first = kNever;
  for (const BaseCell& depot : site.depots) {
    const Face depot_top{{depot.x, depot.y, 0}, Direction::plus_z};
    for (const Stance& s : cargo_endpoints) {
      const int d = std::min(face_distance(s.a, depot_top), face_distance(s.b, depot_top));
      first = std::min<std::int64_t>(first, (d + 3) / 4);
    }
  }
  if (first == kNever) first = 0;
  // With relays (the crane takes the voxel at a stance up to R moves from a crane stance of v and
  // walks the rest holding it) the cargo robot's trip is at least m(v) - R - 1 moves each way, and
  // its trip and the crane's walk together at least m(v) - 1 (docs/algorithms.md, "Bounds").
  const bool relays = relay_moves > 0;
  auto cargo_trip = [&](std::int64_t m) {
    if (!relays) return m;
    if (relay_moves >= m) return std::int64_t{0};  // kAnyRelay among them, without overflow
    return std::max<std::int64_t>(0, m - relay_moves - 1);
  };
  std::int64_t nearest = kNever, farthest = 0, total = 0, shared_walks = 0, farthest_walk = 0;
  int closest_to_depot = std::numeric_limits<int>::max();
  for (const Cell& v : cells) {
    const std::int64_t m = trip(v);
    nearest = std::min(nearest, relays ? std::max<std::int64_t>(0, m - 1) : m);
    farthest = std::max(farthest, cargo_trip(m));
    total += timings.load + timings.handoff + 2 * cargo_trip(m);
    shared_walks += timings.load + 3 * timings.handoff + 2 * timings.bolt +
                    2 * std::max<std::int64_t>(0, m - 1);
    farthest_walk = std::max<std::int64_t>(farthest_walk, m - 1);
    closest_to_depot = std::min(closest_to_depot, to_nearest_depot(v));
  }
  // A loading robot holds the depot cell from the move in to the move out: load + 2 steps between
  // consecutive loads, unless a robot could hand off without leaving the depot cell (only when a
  // voxel lies within 2 of it), then load + hand-off. Some depot loads ceil(n / D) voxels.
  const std::int64_t gap =
      timings.load + (closest_to_depot > 2 ? 2 : std::min(2, std::max(1, timings.handoff)));
  const auto n = static_cast<std::int64_t>(cells.size());
  const auto depot_count = static_cast<std::int64_t>(std::max<std::size_t>(1, site.depots.size()));
  const std::int64_t per_depot = (n + depot_count - 1) / depot_count;
  bounds.depot =
      first + (per_depot - 1) * gap + timings.load + nearest + timings.handoff + timings.bolt;
  const auto k = static_cast<std::int64_t>(teams);
  const std::int64_t shared = total - k * farthest;
  bounds.work = first + timings.bolt + std::max<std::int64_t>(0, (shared + k - 1) / k);
  if (relays) {
    // A team's cargo robot works A = load + hand-off + its trips there and back, its crane at
    // least B = hand-off + its walk holding the voxel + bolting, both after the first load:
    // k (T - first) >= max(sum A, sum B) >= (sum A + 2 sum B) / 3, where the cargo robot's trip
    // and the crane's walk come to at least m(v) - 1 each way, less each cargo robot's last
    // return.
    const std::int64_t split = shared_walks - k * farthest_walk;
    bounds.work =
        std::max(bounds.work, first + std::max<std::int64_t>(0, (split + 3 * k - 1) / (3 * k)));
  }
  bounds.work =
      std::max(bounds.work, first + timings.load + nearest + timings.handoff + timings.bolt);
  return bounds;
}

bool may_relay(const Plan& plan) {
  std::map<RobotId, int> team_of;
  for (const RobotTrajectory& r : plan.robots)
    if (r.team) team_of[r.id] = *r.team;
  std::map<std::pair<int, std::uint64_t>, std::int64_t> handed;  // by team and packed cell
  for (const PlanEvent& e : plan.events) {
    if (!e.cell) continue;
    if (e.type == PlanEvent::handoff) {
      if (const auto team = team_of.find(e.robot); team != team_of.end())
        handed[{team->second, geometry::pack(*e.cell)}] = e.t;
    } else if (e.type == PlanEvent::place && e.team) {
      const auto it = handed.find({*e.team, geometry::pack(*e.cell)});
      if (it != handed.end() && e.t - it->second > plan.timings.handoff + plan.timings.bolt)
        return true;
    }
  }
  return false;
}

std::array<std::size_t, 3> role_moves(const Plan& plan) {
  std::array<std::size_t, 3> moves{};
  for (const RobotTrajectory& r : plan.robots) {
    if (r.role == Role::free) continue;
    const std::size_t runs =
        r.kind == RobotKind::soll_e ? r.stances.runs().size() : r.cells.runs().size();
    moves[static_cast<std::size_t>(r.role)] += runs > 0 ? runs - 1 : 0;
  }
  return moves;
}

std::array<RoleUsage, 3> role_usage(const Plan& plan, std::int64_t build_time) {
  std::array<RoleUsage, 3> usage{};
  if (build_time <= 0) return usage;
  const auto steps = static_cast<std::size_t>(build_time);
  // Working steps from the events: loads and hand-offs of the cargo robots; for each placement,
  // the crane from the hand-off to the end of the bolting and the bolter during the bolting.
  std::vector<std::vector<char>> working(plan.robots.size(), std::vector<char>(steps, 0));
  auto mark = [&](std::size_t r, std::int64_t from, std::int64_t to) {
    for (std::int64_t t = std::max<std::int64_t>(0, from); t < to && t < build_time; ++t)
      working[r][static_cast<std::size_t>(t)] = 1;
  };
  std::unordered_map<RobotId, std::size_t> by_id;
  for (std::size_t i = 0; i < plan.robots.size(); ++i) by_id[plan.robots[i].id] = i;
  // The last hand-off of each team's cargo robot, to find the crane's holding interval.
  std::unordered_map<int, std::int64_t> last_handoff;
  for (const PlanEvent& e : plan.events) {
    if (e.type == PlanEvent::load || e.type == PlanEvent::handoff || e.type == PlanEvent::unload) {
      const auto it = by_id.find(e.robot);
      if (it == by_id.end()) continue;
      const int duration = e.type == PlanEvent::handoff ? plan.timings.handoff : plan.timings.load;
      mark(it->second, e.t, e.t + duration);
      if (e.type == PlanEvent::handoff && plan.robots[it->second].team)
        last_handoff[*plan.robots[it->second].team] = e.t;
    } else if (e.is_team_event() && e.team) {
      const std::int64_t start =
          last_handoff.count(*e.team) ? last_handoff[*e.team] : e.t - plan.timings.bolt;
      for (std::size_t i = 0; i < plan.robots.size(); ++i) {
        const RobotTrajectory& r = plan.robots[i];
        if (r.team != e.team) continue;
        if (r.role == Role::crane) mark(i, start, e.t);
        if (r.role == Role::bolter) mark(i, e.t - plan.timings.bolt, e.t);
      }
    }
  }
  std::array<std::size_t, 3> count{};
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    const RobotTrajectory& r = plan.robots[i];
    if (r.role == Role::free) continue;
    const auto role = static_cast<std::size_t>(r.role);
    std::size_t busy = 0, waiting = 0;
    auto count_steps = [&](const auto& poses) {
      auto it = poses.begin();
      for (std::size_t t = 0; t < steps && t + 1 < poses.size(); ++t) {
        const auto next = std::next(it);
        const bool moved = !(*it == *next);
        const bool home = *it == poses.front();
        if (moved || working[i][t]) {
          ++busy;
        } else if (!home) {
          ++waiting;
        }
        it = next;
      }
    };
    if (r.kind == RobotKind::soll_e) {
      count_steps(r.stances);
    } else {
      count_steps(r.cells);
    }
    usage[role].busy += static_cast<double>(busy) / static_cast<double>(steps);
    usage[role].waiting += static_cast<double>(waiting) / static_cast<double>(steps);
    ++count[role];
  }
  for (std::size_t role = 0; role < 3; ++role) {
    if (count[role] == 0) continue;
    usage[role].busy /= static_cast<double>(count[role]);
    usage[role].waiting /= static_cast<double>(count[role]);
  }
  return usage;
}

std::vector<DepotUsage> depot_usage(const Plan& plan) {
  std::vector<DepotUsage> usage(plan.depots.size());
  std::unordered_map<std::uint64_t, std::size_t> depot_of_cell;  // the cell above each depot
  for (std::size_t d = 0; d < plan.depots.size(); ++d) {
    usage[d].depot = plan.depots[d];
    usage[d].first = kNever;
    depot_of_cell.emplace(geometry::pack(Cell{plan.depots[d].x, plan.depots[d].y, 1}), d);
  }
  std::unordered_map<RobotId, const RobotTrajectory*> by_id;
  for (const RobotTrajectory& r : plan.robots) by_id[r.id] = &r;
  for (const PlanEvent& e : plan.events) {
    if (e.type != PlanEvent::load && e.type != PlanEvent::unload) continue;
    const auto it = by_id.find(e.robot);
    if (it == by_id.end() || it->second->kind != RobotKind::soll_e || e.t < 0 ||
        static_cast<std::size_t>(e.t) >= it->second->stances.size())
      continue;
    const Stance& s = it->second->stances[static_cast<std::size_t>(e.t)];
    for (DepotUsage& u : usage) {
      const Face top{{u.depot.x, u.depot.y, 0}, Direction::plus_z};
      if (s.a == top || s.b == top) {
        ++u.loads;
        u.first = std::min(u.first, e.t);
        u.end = std::max(u.end, e.t + plan.timings.load);
        break;
      }
    }
  }
  for (DepotUsage& u : usage)
    if (u.loads == 0) u.first = u.end = 0;
  // Steps at which some SOLL-E stands in a depot's cell, within that depot's span.
  std::vector<std::vector<char>> held(usage.size());
  for (std::size_t d = 0; d < usage.size(); ++d)
    held[d].assign(static_cast<std::size_t>(usage[d].end - usage[d].first), 0);
  for (const RobotTrajectory& r : plan.robots) {
    if (r.kind != RobotKind::soll_e) continue;
    const auto& runs = r.stances.runs();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::int64_t end =
          k + 1 < runs.size() ? runs[k + 1].from : static_cast<std::int64_t>(r.stances.size());
      for (const Face& foot : {runs[k].pose.a, runs[k].pose.b}) {
        const auto it = depot_of_cell.find(geometry::pack(foot.outside()));
        if (it == depot_of_cell.end()) continue;
        const DepotUsage& u = usage[it->second];
        for (std::int64_t step = std::max(runs[k].from, u.first); step < std::min(end, u.end);
             ++step)
          held[it->second][static_cast<std::size_t>(step - u.first)] = 1;
      }
    }
  }
  for (std::size_t d = 0; d < usage.size(); ++d)
    usage[d].occupied = std::count(held[d].begin(), held[d].end(), char{1});
  return usage;
}

}  // namespace voxplan::planning
