// Multi-Label A* in space and time (Grenouilleau, van Hoeve, Hooker, ICAPS 2019; paper §II): one
// robot's path through an ordered list of goals and on to its dedicated endpoint (Ma, Li, Kumar,
// Koenig 2017), around the reservations of the robots planned before it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "voxplan/planning/reservation_table.hpp"

namespace voxplan::planning {

/// The outcome of a planning request, OMPL-style: an enum with operator bool and to_string.
struct PlannerStatus {
  enum Code : std::uint8_t { solved, no_path, expansion_limit };
  Code code = no_path;
  explicit operator bool() const { return code == solved; }
  std::string to_string() const {
    return code == solved ? "solved" : code == no_path ? "no path" : "expansion limit reached";
  }
};

/// One robot's request. `Pose` comes from the space (a SOLL-E stance, an MMIC-I cell).
template <class Pose>
struct MultiLabelRequest {
  struct Goal {
    std::vector<Pose> poses;  ///< reach any of them...
    int dwell = 0;            ///< ...then stay there this many steps (loading, handing off)
    /// The dwell starts no earlier than this step (a partner must be in place first).
    std::int64_t not_before = std::numeric_limits<std::int64_t>::min();
  };
  Pose start;
  std::int64_t start_time = 0;
  std::vector<Goal> goals;  ///< in this order
  Pose endpoint;            ///< where the path ends; the robot may wait there for ever
  /// If not empty, the path ends instead at any of these poses, parked: free of other robots'
  /// reservations for ever from the arrival on (a crane waiting at a site until it is released).
  std::vector<Pose> park{};
};

/// A path: the pose at start_time, start_time + 1, ..., arrival at the endpoint.
template <class Pose>
struct MultiLabelPath {
  PlannerStatus status;
  std::vector<Pose> poses;
  /// For each goal, the step at which its dwell starts (the robot is at the goal pose from then on
  /// for `dwell` steps).
  std::vector<std::int64_t> goal_times;
  std::size_t expansions = 0;
};

/// Limits of one search.
struct SearchLimits {
  std::size_t max_expansions = 2'000'000;
};

/// Cells of a pose at an instant, and of a move or wait between two instants, must be free of other
/// robots' reservations; the endpoint must be free for ever from the arrival on.
///
/// The space provides `Pose`, `PoseHash`, `neighbours(pose, out)`, `cells(pose, out)` and
/// `heuristic(a, b)`: a lower bound on the moves from a to b, consistent (it changes by at most one
/// per move). The label of a state counts the goals done; h(pose, label) adds the heuristic to the
/// current goal, the dwells, and the heuristic distances between the remaining goals and the
/// endpoint, so it stays admissible and consistent and A* returns a path of minimum arrival time.
/// A goal's `not_before` adds the time still to wait to h (max(h, not_before - t + what follows)),
/// which keeps it consistent. Each move and each wait take one step. A goal with no poses gives
/// no_path at once.
///
/// Time is searched by safe intervals (SIPP: Phillips, Likhachev, ICRA 2011) rather than step by
/// step: a state is (pose, safe interval of the pose, label) reached at its earliest time, so a
/// robot waiting for a corridor to clear costs one expansion per interval, not one per step and
/// pose. The paths are the same minimum-arrival paths a step-by-step search finds (ties aside).
/// Complexity: O(E log E + E · d · I) for E expanded states, d moves per pose and I safe intervals
/// looked at per move; an expansion is what `limits` counts.
template <class Space>
MultiLabelPath<typename Space::Pose> multi_label_astar(
    const Space& space, const MultiLabelRequest<typename Space::Pose>& request,
    const ReservationTable& table, RobotId robot, const SearchLimits& limits = {}) {
  using Pose = typename Space::Pose;
  MultiLabelPath<Pose> result;
  const std::size_t goal_count = request.goals.size();
  for (const auto& goal : request.goals) {
    if (goal.poses.empty()) return result;  // no_path: a goal nobody can reach
  }
  const bool parking = !request.park.empty();
  std::vector<Pose> single_end;
  if (!parking) single_end.push_back(request.endpoint);
  const std::vector<Pose>& ends = parking ? request.park : single_end;

  // Heuristic to the end from each label's goal set onwards.
  auto to_set = [&](const Pose& p, const std::vector<Pose>& set) {
    int best = std::numeric_limits<int>::max();
    for (const Pose& q : set) best = std::min(best, space.heuristic(p, q));
    return best;
  };
  std::vector<std::int64_t> rest(goal_count + 1, 0);  // from reaching goal l's pose to the end
  for (std::size_t l = goal_count; l-- > 0;) {
    const std::vector<Pose>& here = request.goals[l].poses;
    std::int64_t next = std::numeric_limits<int>::max();
    if (l + 1 < goal_count) {
      for (const Pose& p : here)
        next = std::min<std::int64_t>(next, to_set(p, request.goals[l + 1].poses));
    } else {
      for (const Pose& p : here) next = std::min<std::int64_t>(next, to_set(p, ends));
    }
    rest[l] = request.goals[l].dwell + next + (l + 1 < goal_count ? rest[l + 1] : 0);
  }
  // ready[l]: the earliest arrival at the end implied by the not_before of goals l, l + 1, ...
  std::vector<std::int64_t> ready(goal_count + 1, std::numeric_limits<std::int64_t>::min());
  for (std::size_t l = goal_count; l-- > 0;) {
    const auto& goal = request.goals[l];
    ready[l] = ready[l + 1];
    if (goal.not_before != std::numeric_limits<std::int64_t>::min())
      ready[l] = std::max(ready[l], goal.not_before + rest[l]);
  }
  // The static part depends on (pose, label) only: a wait inherits its parent's value (see push).
  auto h = [&](const Pose& p, std::size_t label) -> std::int64_t {
    return label == goal_count ? to_set(p, ends)
                               : to_set(p, request.goals[label].poses) + rest[label];
  };
  auto h_at = [&](std::int64_t static_h, std::size_t label, std::int64_t t) {
    return ready[label] == std::numeric_limits<std::int64_t>::min()
               ? static_h
               : std::max(static_h, ready[label] - t);
  };
  auto is_end_pose = [&](const Pose& p) {
    return std::find(ends.begin(), ends.end(), p) != ends.end();
  };
  auto is_goal_pose = [&](const Pose& p, std::size_t label) {
    const auto& poses = request.goals[label].poses;
    return std::find(poses.begin(), poses.end(), p) != poses.end();
  };

  // Safe intervals (Phillips, Likhachev, ICRA 2011): maximal runs of ticks at which every cell of
  // a pose is free for `robot`. A state is a pose, one of its safe intervals (named by its last
  // tick, kForever if it never ends) and a label; its g is the earliest arrival in that interval,
  // and waiting inside an interval costs no expansions.
  std::vector<Cell> cells;
  // The first safe interval of `p` from tick `from` on: [first, last], kForever for "none" (first)
  // and "never ends" (last).
  struct Interval {
    Tick first, last;
  };
  auto safe_interval = [&](const Pose& p, Tick from) -> Interval {
    cells.clear();
    space.cells(p, cells);
    for (Tick t = from;;) {
      Tick first = t, end = kForever;
      for (const Cell& c : cells) {
        const auto run = table.free_run(c, t, robot);
        if (run.first == kForever) return {kForever, kForever};
        first = std::max(first, run.first);
        end = std::min(end, run.end);
      }
      if (first == t) return {t, end == kForever ? kForever : end - 1};
      t = first;  // some cell is held at t: look again from where they all might be free
    }
  };

  struct Node {
    Pose pose;
    std::int64_t t;  // arrival instant
    Tick end;        // last tick of the safe interval, kForever if it never ends
    std::uint32_t label;
    std::int64_t parent;  // index into nodes, -1 for the start
    std::int64_t h;
  };
  struct StateHash {
    std::size_t operator()(const Pose& pose, Tick end, std::uint32_t label) const noexcept {
      std::uint64_t h = static_cast<std::uint64_t>(typename Space::PoseHash{}(pose));
      h ^= static_cast<std::uint64_t>(end) * 0x9E3779B97F4A7C15ULL + label * 0x85EBCA6BULL;
      h ^= h >> 32;
      h *= 0xD6E8FEB86659FD93ULL;
      h ^= h >> 32;
      return static_cast<std::size_t>(h);
    }
  };
  // Search memory is kept per thread between calls: on fresh pages, first touches would cost more
  // than the search itself (about 10 us per page on our VMs).
  thread_local std::vector<Node> nodes;
  nodes.clear();
  // States: open addressing over node indices (the keys live in `nodes`), load <= 1/2; a slot holds
  // the state's node with the earliest arrival found so far.
  thread_local std::vector<std::int64_t> slots;
  slots.assign(std::size_t{1} << 12, -1);
  std::size_t mask = slots.size() - 1;
  auto slot_of = [&](const Pose& p, Tick end, std::uint32_t label) -> std::int64_t& {
    for (std::size_t i = StateHash{}(p, end, label) & mask;; i = (i + 1) & mask) {
      std::int64_t& s = slots[i];
      if (s < 0) return s;
      const Node& n = nodes[static_cast<std::size_t>(s)];
      if (n.end == end && n.label == label && n.pose == p) return s;
    }
  };
  std::size_t states = 0;
  auto grow = [&] {
    std::vector<std::int64_t> old(slots.size() * 2, -1);
    old.swap(slots);
    mask = slots.size() - 1;
    for (const std::int64_t s : old) {
      if (s >= 0) {
        const Node& n = nodes[static_cast<std::size_t>(s)];
        slot_of(n.pose, n.end, n.label) = s;
      }
    }
  };
  using Entry = std::tuple<std::int64_t, std::int64_t, std::int64_t>;  // f, -g, node
  thread_local std::vector<Entry> open;                                // a min-heap on (f, -g)
  open.clear();
  auto push = [&](const Pose& p, std::int64_t t, Tick end, std::uint32_t label,
                  std::int64_t parent) {
    std::int64_t* slot = &slot_of(p, end, label);
    if (*slot >= 0 && nodes[static_cast<std::size_t>(*slot)].t <= t) return;
    if (*slot < 0 && 2 * (states + 1) > slots.size()) {
      grow();
      slot = &slot_of(p, end, label);
    }
    if (*slot < 0) ++states;
    const Node* from = parent >= 0 ? &nodes[static_cast<std::size_t>(parent)] : nullptr;
    const std::int64_t value =
        from && from->label == label && from->pose == p ? from->h : h(p, label);
    *slot = static_cast<std::int64_t>(nodes.size());
    nodes.push_back({p, t, end, label, parent, value});
    open.emplace_back(t - request.start_time + h_at(value, label, t), -(t - request.start_time),
                      static_cast<std::int64_t>(nodes.size()) - 1);
    std::push_heap(open.begin(), open.end(), std::greater<>{});
  };

  const Tick start_tick = instant(request.start_time);
  const Interval at_start = safe_interval(request.start, start_tick);
  if (at_start.first != start_tick) return result;  // no_path: the start is taken
  push(request.start, request.start_time, at_start.last, 0, -1);
  std::vector<Pose> next;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>{});
    const auto index = std::get<2>(open.back());
    open.pop_back();
    const Node node = nodes[static_cast<std::size_t>(index)];
    if (slot_of(node.pose, node.end, node.label) != index) continue;  // an earlier arrival won
    if (result.expansions >= limits.max_expansions) {
      result.status.code = PlannerStatus::expansion_limit;
      return result;
    }
    ++result.expansions;
    if (node.label == goal_count && node.end == kForever && is_end_pose(node.pose)) {
      // Rebuild the path: waits and dwells appear as repeated poses.
      std::vector<const Node*> chain;
      for (std::int64_t k = index; k >= 0; k = nodes[static_cast<std::size_t>(k)].parent)
        chain.push_back(&nodes[static_cast<std::size_t>(k)]);
      std::reverse(chain.begin(), chain.end());
      result.goal_times.assign(goal_count, 0);
      result.poses.push_back(chain[0]->pose);
      for (std::size_t k = 1; k < chain.size(); ++k) {
        const Node& from = *chain[k - 1];
        for (std::int64_t t = from.t + 1; t < chain[k]->t; ++t) result.poses.push_back(from.pose);
        if (chain[k]->label != from.label)
          result.goal_times[from.label] = chain[k]->t - request.goals[from.label].dwell;
        if (chain[k]->t > from.t) result.poses.push_back(chain[k]->pose);
      }
      result.status.code = PlannerStatus::solved;
      return result;
    }
    // Dwell at the current goal — from its not_before on, inside this interval — then the label
    // advances.
    if (node.label < goal_count && is_goal_pose(node.pose, node.label)) {
      const auto& goal = request.goals[node.label];
      const std::int64_t done = std::max(node.t, goal.not_before) + goal.dwell;
      if (instant(done) <= node.end) push(node.pose, done, node.end, node.label + 1, index);
    }
    // Moves: leave at the move tick m (odd, within this interval) into an interval of the
    // neighbour that holds m and the arrival m + 1; the earliest m for each such interval.
    next.clear();
    space.neighbours(node.pose, next);
    for (const Pose& q : next) {
      for (Tick from = move_after(node.t); from <= node.end;) {
        const Interval there = safe_interval(q, from);
        if (there.first == kForever) break;
        const Tick m = there.first | 1;
        if (m > node.end) break;
        if (m + 1 <= there.last) push(q, (m + 1) / 2, there.last, node.label, index);
        if (there.last == kForever) break;
        from = there.last + 2;  // last + 1 is held
      }
    }
  }
  return result;  // no_path
}

/// True if `request` may be served: some pose of every goal and some pose to end at lie in the
/// connected part of the start in the pose graph when every other pose with a cell that another
/// robot holds for ever (an endpoint, a parked robot, a cell about to receive a voxel) from the
/// earliest step the robot could get there is removed. Every other reservation ends, so a robot
/// that waits long enough gets through; a cell that closes after that earliest step counts as open,
/// so `true` can still mean "only in time", which the search decides.
/// A breadth-first search from the start that stops once every set is met. O(poses visited).
template <class Space>
bool reachable_eventually(const Space& space, const MultiLabelRequest<typename Space::Pose>& request,
                          const ReservationTable& table, RobotId robot) {
  using Pose = typename Space::Pose;
  std::vector<Cell> cells;
  // A pose first reached after `depth` moves is open if none of its cells is held for ever from
  // that step on: a cell closing later (a voxel about to be placed) may still be passed in time;
  // one closed by the earliest arrival stays closed.
  auto open = [&](const Pose& p, std::int64_t depth) {
    const Tick arrival = instant(request.start_time + depth);
    cells.clear();
    space.cells(p, cells);
    return std::all_of(cells.begin(), cells.end(),
                       [&](const Cell& c) { return table.held_for_ever_from(c, robot) > arrival; });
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

}  // namespace voxplan::planning
