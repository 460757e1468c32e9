// Whether a request can ever be served with the reservations that last for ever: the check the
// construction planner makes before a search could wait in vain (docs/robot-model.md, "Never
// blocked for good").
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "voxplan/planning/search/multi_label_astar.hpp"

namespace voxplan::planning {

namespace detail {
/// A pose reached at step `step` at the earliest is open if none of its cells is held for ever by
/// another robot from then on: a cell closing later (a voxel about to be placed) may still be
/// passed in time; one closed by the earliest arrival stays closed. `cells` is scratch space.
template <PoseSpace Space>
bool open_at(const Space& space, const ReservationTable& table, RobotId robot,
             const typename Space::Pose& p, std::int64_t step, std::vector<geometry::Cell>& cells) {
  const Tick arrival = instant(step);
  cells.clear();
  space.cells(p, cells);
  return std::all_of(cells.begin(), cells.end(), [&](const geometry::Cell& c) {
    return table.held_for_ever_from(c, robot) > arrival;
  });
}
}  // namespace detail

/// True if `request` may be served, in its order: some pose of the first goal lies in the connected
/// part of the start in the pose graph when every pose with a cell that another robot holds for
/// ever (an endpoint, a parked robot, a cell about to receive a voxel) from the earliest step the
/// robot could get there is removed; some pose of the second goal lies in the part reached from the
/// first goal's poses after their dwell, and so on to a pose to end at. Every other reservation
/// ends, so a robot that waits long enough gets through; the earliest steps are lower bounds (the
/// breadth-first depth, a goal's not_before, its dwell), so a cell that closes after them counts as
/// open and `true` can still mean "only in time", which the search decides, but `false` proves that
/// no path exists at any time: a trip whose way home is shut by the voxels it helps place is found
/// without exhausting every safe interval. A breadth-first search in levels of time over (pose,
/// goals done) that stops once an end pose is met. O(poses visited · (goals + 1)).
template <PoseSpace Space>
bool reachable_eventually(const Space& space,
                          const MultiLabelRequest<typename Space::Pose>& request,
                          const ReservationTable& table, RobotId robot) {
  using Pose = typename Space::Pose;
  std::vector<geometry::Cell> cells;
  auto open = [&](const Pose& p, std::int64_t step) {
    return detail::open_at(space, table, robot, p, step, cells);
  };
  std::vector<const std::vector<Pose>*> sets;
  for (const auto& goal : request.goals) sets.push_back(&goal.poses);
  const std::vector<Pose> end{request.endpoint};
  sets.push_back(request.park.empty() ? &end : &request.park);
  const std::size_t last = sets.size() - 1;
  auto in = [&](const Pose& p, std::size_t stage) {
    return std::find(sets[stage]->begin(), sets[stage]->end(), p) != sets[stage]->end();
  };
  // seen[stage]: poses reached with `stage` goals done. Entering a stage's goal set starts its
  // dwell; the next stage starts there once the dwell is over (`later`, by step).
  std::vector<std::unordered_set<Pose, typename Space::PoseHash>> seen(sets.size());
  std::vector<std::pair<Pose, std::size_t>> current, next;
  std::multimap<std::int64_t, std::pair<Pose, std::size_t>> later;
  // Reaches p with `stage` goals done at `step` (into `next`); true once the request is served.
  auto arrive = [&](const Pose& p, std::size_t stage, std::int64_t step) {
    if (!seen[stage].insert(p).second) return false;
    if (stage == last && in(p, last)) return true;
    next.emplace_back(p, stage);
    if (stage < last && in(p, stage)) {
      const auto& goal = request.goals[stage];
      const std::int64_t done = std::max(step, goal.not_before) + goal.dwell;
      if (open(p, done)) later.emplace(done, std::pair{p, stage + 1});
    }
    return false;
  };
  // Dwells over by `step` start their next stage there.
  auto join = [&](std::int64_t step) {
    while (!later.empty() && later.begin()->first <= step) {
      const auto [p, stage] = later.begin()->second;
      later.erase(later.begin());
      if (arrive(p, stage, step)) return true;
    }
    return false;
  };
  // The start only has to be free now (multi_label_astar checks it): the robot moves off it.
  std::int64_t step = request.start_time;
  if (arrive(request.start, 0, step) || join(step)) return true;
  std::vector<Pose> around;
  for (;;) {
    current.swap(next);
    next.clear();
    if (current.empty()) {  // nothing moves on until the next dwell is over
      if (later.empty()) return false;
      step = std::max(step, later.begin()->first);
      if (join(step)) return true;
      continue;
    }
    ++step;
    if (join(step)) return true;
    for (const auto& [p, stage] : current) {
      around.clear();
      space.neighbours(p, around);
      for (const Pose& q : around) {
        if (seen[stage].count(q) || !open(q, step)) continue;
        if (arrive(q, stage, step)) return true;
      }
    }
    if (join(step)) return true;  // dwells that began and ended at this step
  }
}

/// False if a robot at `from` from step `t` on is walled into a region of fewer than `limit` poses
/// that does not hold `endpoint`: every way out passes a cell another robot holds for ever (a
/// parked crane, a cell about to receive a voxel) from the earliest step the robot could get there,
/// as in reachable_eventually. True once the search meets the endpoint or `limit` poses. A cheap
/// test for a pose a robot must stop at and then leave (a hand-off stance): a dead end is found
/// after a few poses, where a search in space and time would have to exhaust every safe interval
/// of the region before it gave up. O(min(limit, poses of the region) · moves per pose).
template <PoseSpace Space>
bool can_leave(const Space& space, const typename Space::Pose& from, std::int64_t t,
               const typename Space::Pose& endpoint, const ReservationTable& table, RobotId robot,
               std::size_t limit) {
  using Pose = typename Space::Pose;
  std::vector<geometry::Cell> cells;
  auto open = [&](const Pose& p, std::int64_t depth) {
    return detail::open_at(space, table, robot, p, t + depth, cells);
  };
  if (from == endpoint) return true;
  std::vector<Pose> seen{from}, frontier{from}, next, around;
  for (std::int64_t depth = 1; !frontier.empty(); ++depth) {
    next.clear();
    for (const Pose& p : frontier) {
      around.clear();
      space.neighbours(p, around);
      for (const Pose& q : around) {
        if (std::find(seen.begin(), seen.end(), q) != seen.end() || !open(q, depth)) continue;
        if (q == endpoint || seen.size() + 1 >= limit) return true;
        seen.push_back(q);
        next.push_back(q);
      }
    }
    frontier.swap(next);
  }
  return false;
}

}  // namespace voxplan::planning
