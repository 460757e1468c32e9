// Landmark distances for the A* heuristic (ALT: A*, landmarks and the triangle inequality;
// Goldberg and Harrelson, SODA 2005): the moves from a landmark set — the depots' loading stances —
// to every pose of the pose graph, found once by a breadth-first search and looked up in O(1).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <unordered_map>
#include <vector>

#include "voxplan/planning/search/pose_space.hpp"

namespace voxplan::planning {

/// d(L, p): the fewest moves from the nearest pose of a landmark set L to pose p in a pose graph
/// without other robots. Moves are reversible, so for every two poses p, q,
/// d(p, q) >= |d(L, p) - d(L, q)| (the triangle inequality): a lower bound on the moves between
/// any two poses the graph connects, exact for q on a shortest path from L through p — a SOLL-E
/// going from the depot to a hand-off, say. MultiLabelAStar takes the larger of it and the space's
/// heuristic (MultiLabelRequest::landmark).
///
/// The distances hold for the pose graph they were computed on. The construction planner's graph
/// changes as voxels are placed, so it recomputes them every few placements; between, a bound may
/// be a little off (a new foothold can shorten a way), which can cost a search a few steps of path
/// length but never makes a path invalid: every move and wait is still checked on the current
/// graph and the reservations.
template <PoseSpace Space>
class LandmarkDistances {
 public:
  using Pose = typename Space::Pose;

  LandmarkDistances() = default;
  /// Breadth-first search of `space` from `landmarks`. O(poses reached · moves per pose).
  LandmarkDistances(const Space& space, std::span<const Pose> landmarks) {
    std::vector<Pose> frontier, next, around;
    for (const Pose& p : landmarks)
      if (distance_.emplace(p, 0).second) frontier.push_back(p);
    for (int d = 1; !frontier.empty(); ++d) {
      next.clear();
      for (const Pose& p : frontier) {
        around.clear();
        space.neighbours(p, around);
        for (const Pose& q : around)
          if (distance_.emplace(q, d).second) next.push_back(q);
      }
      frontier.swap(next);
    }
  }

  /// d(L, p), or -1 if p was not reached (not a pose of that graph, or in another part of it). O(1).
  int to(const Pose& p) const {
    const auto it = distance_.find(p);
    return it == distance_.end() ? -1 : it->second;
  }
  /// Poses reached.
  std::size_t size() const { return distance_.size(); }

  /// The landmark bound on the moves from p to the nearest of `goals`: min over goals g of
  /// |d(L, p) - d(L, g)|, from their distances `goal_distances` (sorted; see goal_distances);
  /// 0 if p, or some goal, was not reached. O(log |goals|).
  static int bound(int from, const std::vector<int>& goal_distances) {
    if (from < 0 || goal_distances.empty() || goal_distances.front() < 0) return 0;
    const auto it = std::lower_bound(goal_distances.begin(), goal_distances.end(), from);
    int best = it == goal_distances.end() ? from - goal_distances.back() : *it - from;
    if (it != goal_distances.begin()) best = std::min(best, from - *(it - 1));
    return best;
  }
  /// The sorted distances of `goals`, as `bound` takes them: a single -1 if one was not reached.
  std::vector<int> goal_distances(std::span<const Pose> goals) const {
    std::vector<int> d;
    for (const Pose& g : goals) {
      const int x = to(g);
      if (x < 0) return {-1};
      d.push_back(x);
    }
    std::sort(d.begin(), d.end());
    return d;
  }

 private:
  std::unordered_map<Pose, int, typename Space::PoseHash> distance_;
};

}  // namespace voxplan::planning
