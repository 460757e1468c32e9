#include "voxplan/planning/construction/figures.hpp"

#include <limits>
#include <unordered_map>
#include <vector>

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;

namespace {

constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

// Lattice distances from one cell to every cell of a box above the base, for the trip bound
// (docs/algorithms.md, "Bounds"): the cells a SOLL-E occupies are the outside cells of its feet,
// and a move puts the swung foot's cell one lattice step from the kept foot's — a face step (flat
// move), a diagonal step around the edge of an occupied cell (convex), or no step (concave). So
// the distance of a robot's nearest cell to a place falls by at most one per move. Every cell with
// z >= 1 counts as passable (it is empty at some time) and every cell of the finished structure
// as occupied (occupancy only grows), so the distances are lower bounds at every step of a build.
class LatticeDistances {
 public:
  LatticeDistances(const Scenario& site) {
    const geometry::BoundingBox box = site.target.empty()
                                          ? geometry::BoundingBox{{0, 0, 1}, {0, 0, 1}}
                                          : site.target.bounding_box();
    lo_ = {std::min(box.min.x, site.base.min.x) - 1, std::min(box.min.y, site.base.min.y) - 1, 1};
    hi_ = {std::max(box.max.x, site.base.max.x) + 1, std::max(box.max.y, site.base.max.y) + 1,
           box.max.z + 1};
    nx_ = hi_.x - lo_.x + 1;
    ny_ = hi_.y - lo_.y + 1;
    nz_ = hi_.z - lo_.z + 1;
    site_ = &site;
  }

  // Distances from `from` (a cell in the box) to every cell; -1 where none.
  std::vector<int> from(const Cell& source) const {
    std::vector<int> distance(static_cast<std::size_t>(nx_ * ny_ * nz_), -1);
    std::vector<Cell> frontier{source}, next;
    distance[index(source)] = 0;
    for (int d = 1; !frontier.empty(); ++d) {
      next.clear();
      for (const Cell& a : frontier) {
        auto visit = [&](const Cell& b) {
          if (!inside(b) || distance[index(b)] >= 0) return;
          distance[index(b)] = d;
          next.push_back(b);
        };
        for (const Direction d1 : geometry::kDirections) {
          visit(geometry::neighbour(a, d1));
          for (const Direction d2 : geometry::kDirections) {
            if (geometry::axis_of(d2) <= geometry::axis_of(d1)) continue;  // each pair once
            const Cell c1 = geometry::neighbour(a, d1), c2 = geometry::neighbour(a, d2);
            if (occupied(c1) || occupied(c2)) visit(geometry::neighbour(c1, d2));
          }
        }
      }
      frontier.swap(next);
    }
    return distance;
  }
  int at(const std::vector<int>& distance, const Cell& c) const {
    return inside(c) ? distance[index(c)] : -1;
  }

 private:
  bool inside(const Cell& c) const {
    return c.x >= lo_.x && c.y >= lo_.y && c.z >= lo_.z && c.x <= hi_.x && c.y <= hi_.y &&
           c.z <= hi_.z;
  }
  std::size_t index(const Cell& c) const {
    return static_cast<std::size_t>(((c.z - lo_.z) * ny_ + (c.y - lo_.y)) * nx_ + (c.x - lo_.x));
  }
  bool occupied(const Cell& c) const {
    return c.z == 0 ? site_->base.contains(c.x, c.y) : site_->target.contains(c);
  }
  Cell lo_, hi_;
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0;
  const Scenario* site_ = nullptr;
};

}  // namespace

BuildTimeBounds build_time_bounds(const Scenario& site, std::span<const Stance> cargo_endpoints,
                                  std::size_t teams, const Timings& timings) {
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
  const LatticeDistances lattice(site);
  std::vector<std::vector<int>> from_depot;
  for (const Cell& d : depots) from_depot.push_back(lattice.from(d));
  auto trip = [&](const Cell& v) -> std::int64_t {
    std::int64_t moves = std::max(0, (to_nearest_depot(v) - 4 + 1) / 2);
    int steps = std::numeric_limits<int>::max();
    for (const auto& distance : from_depot) {
      const int l = lattice.at(distance, v);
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
  std::int64_t nearest = kNever, farthest = 0, total = 0;
  int closest_to_depot = std::numeric_limits<int>::max();
  for (const Cell& v : cells) {
    const std::int64_t m = trip(v);
    nearest = std::min(nearest, m);
    farthest = std::max(farthest, m);
    total += timings.load + timings.handoff + 2 * m;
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
  bounds.work =
      std::max(bounds.work, first + timings.load + nearest + timings.handoff + timings.bolt);
  return bounds;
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
    if (e.type == PlanEvent::load || e.type == PlanEvent::handoff) {
      const auto it = by_id.find(e.robot);
      if (it == by_id.end()) continue;
      const int duration = e.type == PlanEvent::load ? plan.timings.load : plan.timings.handoff;
      mark(it->second, e.t, e.t + duration);
      if (e.type == PlanEvent::handoff && plan.robots[it->second].team)
        last_handoff[*plan.robots[it->second].team] = e.t;
    } else if (e.team) {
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
    for (std::size_t t = 0; t < steps && t + 1 < r.steps(); ++t) {
      const bool moved = r.kind == RobotKind::soll_e ? !(r.stances[t] == r.stances[t + 1])
                                                     : !(r.cells[t] == r.cells[t + 1]);
      const bool home = r.kind == RobotKind::soll_e ? r.stances[t] == r.stances.front()
                                                    : r.cells[t] == r.cells.front();
      if (moved || working[i][t]) {
        ++busy;
      } else if (!home) {
        ++waiting;
      }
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

}  // namespace voxplan::planning
