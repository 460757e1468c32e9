// Whether a request can ever be served with the reservations that last for ever: the check the
// construction planner makes before a search could wait in vain (docs/robot-model.md, "Never
// blocked for good").
#pragma once

#include <algorithm>
#include <unordered_set>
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

/// True if `request` may be served: some pose of every goal and some pose to end at lie in the
/// connected part of the start in the pose graph when every other pose with a cell that another
/// robot holds for ever (an endpoint, a parked robot, a cell about to receive a voxel) from the
/// earliest step the robot could get there is removed. Every other reservation ends, so a robot
/// that waits long enough gets through; a cell that closes after that earliest step counts as open,
/// so `true` can still mean "only in time", which the search decides.
/// A breadth-first search from the start that stops once every set is met. O(poses visited).
template <PoseSpace Space>
bool reachable_eventually(const Space& space,
                          const MultiLabelRequest<typename Space::Pose>& request,
                          const ReservationTable& table, RobotId robot) {
  using Pose = typename Space::Pose;
  std::vector<geometry::Cell> cells;
  auto open = [&](const Pose& p, std::int64_t depth) {
    return detail::open_at(space, table, robot, p, request.start_time + depth, cells);
  };
  std::vector<const std::vector<Pose>*> sets;
  for (const auto& goal : request.goals) sets.push_back(&goal.poses);
  const std::vector<Pose> end{request.endpoint};
  sets.push_back(request.park.empty() ? &end : &request.park);
  std::vector<char> met(sets.size(), 0);
  std::size_t left = sets.size();
  auto visit = [&](const Pose& p) {
    for (std::size_t i = 0; i < sets.size(); ++i) {
      if (!met[i] && std::find(sets[i]->begin(), sets[i]->end(), p) != sets[i]->end()) {
        met[i] = 1;
        --left;
      }
    }
  };
  // The start only has to be free now (multi_label_astar checks it): the robot moves off it.
  std::unordered_set<Pose, typename Space::PoseHash> seen;
  std::vector<Pose> frontier{request.start}, next, around;
  seen.insert(request.start);
  visit(request.start);
  for (std::int64_t depth = 1; left > 0 && !frontier.empty(); ++depth) {
    next.clear();
    for (const Pose& p : frontier) {
      around.clear();
      space.neighbours(p, around);
      for (const Pose& q : around) {
        if (!seen.insert(q).second || !open(q, depth)) continue;
        visit(q);
        next.push_back(q);
      }
    }
    frontier.swap(next);
  }
  return left == 0;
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
