// Multi-Label A* in space and time (Grenouilleau, van Hoeve, Hooker, ICAPS 2019; paper §II): one
// robot's path through an ordered list of goals and on to its dedicated endpoint (Ma, Li, Kumar,
// Koenig 2017), around the reservations of the robots planned before it.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "voxplan/planning/search/landmark.hpp"
#include "voxplan/planning/search/pose_space.hpp"
#include "voxplan/planning/search/reservation_table.hpp"

namespace voxplan::planning {

/// The outcome of a search, OMPL-style: an enum with operator bool and to_string. Every code but
/// `solved` and `expansion_limit` means there is no path at any time with these reservations.
struct PlannerStatus {
  enum Code : std::uint8_t {
    solved,
    no_goal_pose,     ///< some goal lists no pose: nobody can reach it
    start_taken,      ///< another robot holds the start at the start time
    exhausted,        ///< the search covered all of space and time: no path
    expansion_limit,  ///< the search gave up (SearchLimits); a path may exist
  };
  Code code = exhausted;
  explicit operator bool() const { return code == solved; }
  /// True when no path exists at any time (rather than none found within the limits).
  bool is_no_path() const { return code != solved && code != expansion_limit; }
  std::string to_string() const {
    switch (code) {
      case solved:
        return "solved";
      case no_goal_pose:
        return "no path (a goal has no pose)";
      case start_taken:
        return "no path (the start is taken)";
      case exhausted:
        return "no path";
      case expansion_limit:
        return "expansion limit reached";
    }
    return "no path";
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
  /// If true (and there are goals), the path ends instead where the last goal's dwell is over,
  /// whatever may follow: the caller plans on from there (a cargo robot's way home, searched
  /// apart from its trip). `endpoint` and `park` are then not used.
  bool ends_at_last_goal = false;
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
  /// Weighted A* (Pohl 1970): states are ordered by g + w · h, so with w > 1 the search looks at
  /// fewer states and its arrival is at most w times the earliest one (w = 1: the earliest).
  double heuristic_weight = 1.0;
};

namespace detail {

/// A search state: a pose, one of its safe intervals (named by its last tick, kForever if it never
/// ends) and a label (goals done), reached at its earliest arrival `t`.
template <class Pose>
struct SearchNode {
  Pose pose;
  std::int64_t t;  // arrival instant
  Tick end;        // last tick of the safe interval, kForever if it never ends
  std::uint32_t label;
  bool superseded;      // an earlier arrival at the same state was found after it
  std::int64_t parent;  // index into the nodes, -1 for the start
  std::int64_t h;       // the static part of the heuristic
};

/// The space's heuristic key type, or an empty one for spaces without keys.
template <class Space>
struct HeuristicKeyOf {
  struct type {};
};
template <KeyedHeuristic Space>
struct HeuristicKeyOf<Space> {
  using type = typename Space::HeuristicKey;
};

}  // namespace detail

/// The memory of a search, kept between searches: on fresh pages, first touches would cost more
/// than the search itself (about 10 us per page on our VMs).
template <class Pose>
struct SearchMemory {
  std::vector<detail::SearchNode<Pose>> nodes;
  /// Open addressing over node indices (the keys live in `nodes`), load <= 1/2; a slot holds the
  /// state's node with the earliest arrival found so far: its index + 1 in the low 40 bits (0:
  /// empty) and 24 bits of the state's hash above, so a probe rarely has to look at a node that
  /// is not the state's.
  std::vector<std::uint64_t> slots;
  /// An entry of the open list: f and g packed into one key, ordered as (f, -g), then the node.
  struct Open {
    std::uint64_t key;
    std::int64_t index;
    /// f, g >= 0, clamped to the bits each has (32 for f, 31 for g: both count steps from the
    /// search's start, far below 2^31 in any build that fits in memory).
    static Open of(std::int64_t f, std::int64_t g, std::int64_t index) {
      constexpr std::int64_t kMax = (std::int64_t{1} << 31) - 1;
      const auto high = static_cast<std::uint64_t>(std::clamp<std::int64_t>(f, 0, 2 * kMax + 1));
      const auto low = static_cast<std::uint64_t>(kMax - std::clamp<std::int64_t>(g, 0, kMax));
      return {high << 32 | low, index};
    }
    bool operator>(const Open& o) const { return key != o.key ? key > o.key : index > o.index; }
  };
  /// A min-heap of Open.
  std::vector<Open> open;
};

/// Multi-Label A* by safe intervals: one search of one robot's request around a reservation table.
///
/// Cells of a pose at an instant, and of a move or wait between two instants, must be free of other
/// robots' reservations; the endpoint must be free for ever from the arrival on. The label of a
/// state counts the goals done; h(pose, label) is the least, over the current goal's poses q, of a
/// bound on the moves to q plus a bound on the rest of the way from q (its dwell, then the goals
/// after it and the end, pose by pose), so it stays admissible and consistent and A* returns a
/// path of minimum arrival time. Taken pose by pose, not goal by goal, it does not assume the
/// depot nearest the robot is the one nearest the hand-off: on a 100 x 100 base, where those are
/// far apart, most trips ran out of expansions with the goal-by-goal sum. A goal's `not_before`
/// adds the time still to wait to h (max(h, not_before - t + what follows)), which keeps it
/// consistent. Each move and each wait take one step.
///
/// Time is searched by safe intervals (SIPP: Phillips, Likhachev, ICRA 2011) rather than step by
/// step: a state is (pose, safe interval of the pose, label) reached at its earliest time, so a
/// robot waiting for a corridor to clear costs one expansion per interval, not one per step and
/// pose. The paths are the same minimum-arrival paths a step-by-step search finds (ties aside).
/// Complexity: O(E log E + E · d · I) for E expanded states, d moves per pose and I safe intervals
/// looked at per move; an expansion is what `limits` counts.
template <PoseSpace Space>
class MultiLabelAStar {
 public:
  using Pose = typename Space::Pose;
  using Request = MultiLabelRequest<Pose>;
  using Path = MultiLabelPath<Pose>;

  /// A search for `robot` in `space` around `table`, using (and reusing) `memory`; with
  /// `landmark`, the heuristic also takes its bound (LandmarkDistances), which must outlive the
  /// search.
  MultiLabelAStar(const Space& space, const ReservationTable& table, RobotId robot,
                  SearchMemory<Pose>& memory, const LandmarkDistances<Space>* landmark = nullptr)
      : space_(space), table_(table), robot_(robot), memory_(memory), landmark_(landmark) {}

  /// Plans `request`: a path of minimum arrival time through its goals to its end, or the reason
  /// there is none (`status`). `request` must outlive the search if it is to be resumed.
  Path solve(const Request& request, const SearchLimits& limits = {}) {
    Path result;
    for (const auto& goal : request.goals) {
      if (goal.poses.empty()) {
        result.status.code = PlannerStatus::no_goal_pose;
        return result;
      }
    }
    request_ = &request;
    weight_ = std::max(1.0, limits.heuristic_weight);
    expansions_ = 0;
    prepare_heuristic();
    memory_.nodes.clear();
    memory_.slots.assign(std::size_t{1} << 12, 0);
    memory_.open.clear();
    mask_ = memory_.slots.size() - 1;
    states_ = 0;

    const Tick start_tick = instant(request.start_time);
    const Interval at_start = safe_interval(request.start, start_tick);
    if (at_start.first != start_tick) {
      result.status.code = PlannerStatus::start_taken;
      return result;
    }
    push(request.start, request.start_time, at_start.last, 0, -1);
    return run(limits.max_expansions);
  }

  /// Goes on with a search that stopped at its expansion limit, up to `max_expansions` in all
  /// (counting those already made), as if it had been given that limit from the start: the same
  /// states in the same order, none expanded twice. Precondition: the last solve or resume of
  /// this object returned `expansion_limit`, and neither the reservation table, the memory nor
  /// the request changed since.
  Path resume(std::size_t max_expansions) { return run(max_expansions); }

 private:
  using Node = detail::SearchNode<Pose>;
  static constexpr std::int64_t kNoTime = std::numeric_limits<std::int64_t>::min();

  /// Expands states until a path is found, the open list runs out, or `max_expansions` in all.
  Path run(std::size_t max_expansions) {
    Path result;
    while (!memory_.open.empty()) {
      const auto index = memory_.open.front().index;
      const bool current = !memory_.nodes[static_cast<std::size_t>(index)].superseded;
      if (current && expansions_ >= max_expansions) {  // kept on the open list for a resume
        result.status.code = PlannerStatus::expansion_limit;
        result.expansions = expansions_;
        return result;
      }
      std::pop_heap(memory_.open.begin(), memory_.open.end(), std::greater<>{});
      memory_.open.pop_back();
      if (!current) continue;  // an earlier arrival won
      const Node node = memory_.nodes[static_cast<std::size_t>(index)];
      ++expansions_;
      if (node.label == goal_count() &&
          (ends_at_last_goal() ||
           (node.end == kForever && node.h == 0 && is_end_pose(node.pose)))) {
        rebuild_path(index, result);
        result.status.code = PlannerStatus::solved;
        result.expansions = expansions_;
        return result;
      }
      dwell(node, index);
      move(node, index);
    }
    result.status.code = PlannerStatus::exhausted;
    result.expansions = expansions_;
    return result;
  }

  /// A safe interval [first, last] of a pose: maximal ticks at which all its cells are free for the
  /// robot; kForever for "none" (first) and "never ends" (last).
  struct Interval {
    Tick first, last;
  };

  std::size_t goal_count() const { return request_->goals.size(); }
  bool ends_at_last_goal() const { return request_->ends_at_last_goal && goal_count() > 0; }
  const std::vector<Pose>& ends() const {
    return request_->park.empty() ? single_end_ : request_->park;
  }

  /// The heuristic tables of the request, goal pose by goal pose (the end's poses are label
  /// goal_count()): `goal_keys_[l]` (keyed spaces) or `goal_poses_[l]` (others), and
  /// `goal_landmarks_[l]` (d(L, q), -1 without a landmark) of each pose q of goal l that h needs
  /// (drop_dominated); `via_[l][i]`, a lower bound on the steps from the dwell start at pose i of
  /// goal l to the end, through the goals after l (0 for the end's poses); `rest_[l]` and
  /// `farthest_via_[l]`, the least and the largest of via_[l] before any pose is dropped;
  /// `ready_[l]`, the earliest arrival at the end the not_before of goals l, l + 1, ... imply.
  /// O(sum over l of |goal l| · (|goal l| + |goal l + 1|)) heuristic calls.
  void prepare_heuristic() {
    const Request& request = *request_;
    const std::size_t goals = goal_count();
    single_end_.clear();
    if (request.park.empty()) single_end_.push_back(request.endpoint);
    goal_poses_.resize(goals + 1);
    goal_keys_.resize(goals + 1);
    goal_landmarks_.resize(goals + 1);
    via_.resize(goals + 1);
    rest_.assign(goals + 1, 0);
    farthest_via_.assign(goals + 1, 0);
    for (std::size_t l = goals + 1; l-- > 0;) {
      const std::vector<Pose>& set = poses_of(l);
      if constexpr (!KeyedHeuristic<Space>) goal_poses_[l] = set;  // h reads keys otherwise
      goal_keys_[l].clear();
      goal_landmarks_[l].clear();
      via_[l].clear();
      for (const Pose& q : set) {
        if constexpr (KeyedHeuristic<Space>) goal_keys_[l].push_back(Space::heuristic_key(q));
        goal_landmarks_[l].push_back(landmark_ ? landmark_->to(q) : -1);
        via_[l].push_back(l == goals ? 0 : request.goals[l].dwell + h(q, l + 1));
      }
      rest_[l] = *std::min_element(via_[l].begin(), via_[l].end());
      farthest_via_[l] = *std::max_element(via_[l].begin(), via_[l].end());
      drop_dominated(l);
    }
    ready_.assign(goals + 1, kNoTime);
    for (std::size_t l = goals; l-- > 0;) {
      const auto& goal = request.goals[l];
      ready_[l] = ready_[l + 1];
      if (goal.not_before != kNoTime) ready_[l] = std::max(ready_[l], goal.not_before + rest_[l]);
    }
  }
  /// The bound h takes on the moves between poses i and j of label l's tables: the space's
  /// heuristic, or the landmark bound if both have a landmark distance and it is larger.
  int moves_between(std::size_t l, std::size_t i, std::size_t j) const {
    int moves;
    if constexpr (KeyedHeuristic<Space>) {
      moves = Space::heuristic(goal_keys_[l][i], goal_keys_[l][j]);
    } else {
      moves = space_.heuristic(goal_poses_[l][i], goal_poses_[l][j]);
    }
    const int a = goal_landmarks_[l][i], b = goal_landmarks_[l][j];
    if (a >= 0 && b >= 0) moves = std::max(moves, std::abs(a - b));
    return moves;
  }
  /// Drops from label l's tables each pose i that another pose j not dropped dominates: via_j plus
  /// the bound on the moves between them is at most via_i, and j has a landmark distance only if i
  /// has one. The bounds obey the triangle inequality (Manhattan distances, the face-centre
  /// matching of fewest_moves, landmark differences, their maxima, rounded up), so for every pose
  /// p the term of j in h is at most that of i: h is the same, in fewer terms. On a cargo trip most
  /// of the depots' loading stances are dominated by a depot nearer the hand-off.
  /// O(|goal l|^2) heuristic calls.
  void drop_dominated(std::size_t l) {
    const std::size_t n = via_[l].size();
    std::vector<char>& dropped = dropped_;
    dropped.assign(n, 0);
    // Domination is transitive (the triangle inequality again), so a pose dropped for another
    // that is dropped later is still dominated by one that stays; of two with the same term, the
    // first is dropped and the second stays.
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n && !dropped[i]; ++j) {
        if (j == i || dropped[j]) continue;
        if (goal_landmarks_[l][j] >= 0 && goal_landmarks_[l][i] < 0) continue;
        if (via_[l][j] + moves_between(l, i, j) <= via_[l][i]) dropped[i] = 1;
      }
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (dropped[i]) continue;
      if constexpr (KeyedHeuristic<Space>) {
        goal_keys_[l][kept] = goal_keys_[l][i];
      } else {
        goal_poses_[l][kept] = goal_poses_[l][i];
      }
      goal_landmarks_[l][kept] = goal_landmarks_[l][i];
      via_[l][kept] = via_[l][i];
      ++kept;
    }
    if constexpr (KeyedHeuristic<Space>) {
      goal_keys_[l].resize(kept);
    } else {
      goal_poses_[l].resize(kept);
    }
    goal_landmarks_[l].resize(kept);
    via_[l].resize(kept);
  }
  const std::vector<Pose>& poses_of(std::size_t label) const {
    return label == goal_count() ? ends() : request_->goals[label].poses;
  }

  /// The static part of h, a lower bound on the steps from reaching `p` with `label` goals done to
  /// the end: the least, over the poses q of the current goal, of a bound on the moves from p to q
  /// (the space's heuristic, or the landmark bound |d(L, p) - d(L, q)| if larger) plus via q. Each
  /// term is consistent, so their minimum is; and at a goal pose, h is at most the dwell plus h
  /// with the label advanced. It depends on (pose, label) only. O(|goal|).
  std::int64_t h(const Pose& p, std::size_t label) const {
    if (label == goal_count() && ends_at_last_goal()) return 0;
    const int from = landmark_ ? landmark_->to(p) : -1;
    const std::vector<std::int64_t>& via = via_[label];
    const std::vector<int>& marks = goal_landmarks_[label];
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    typename detail::HeuristicKeyOf<Space>::type key{};
    if constexpr (KeyedHeuristic<Space>) key = Space::heuristic_key(p);
    for (std::size_t i = 0; i < via.size(); ++i) {
      int moves;
      if constexpr (KeyedHeuristic<Space>) {
        moves = Space::heuristic(key, goal_keys_[label][i]);
      } else {
        moves = space_.heuristic(p, goal_poses_[label][i]);
      }
      if (from >= 0 && marks[i] >= 0) moves = std::max(moves, std::abs(from - marks[i]));
      best = std::min(best, moves + via[i]);
    }
    return best;
  }
  /// h at time t: no less than the wait the not_before of the goals still to come imposes.
  std::int64_t h_at(std::int64_t static_h, std::size_t label, std::int64_t t) const {
    return ready_[label] == kNoTime ? static_h : std::max(static_h, ready_[label] - t);
  }
  bool is_end_pose(const Pose& p) const {
    return std::find(ends().begin(), ends().end(), p) != ends().end();
  }
  bool is_goal_pose(const Pose& p, std::size_t label) const {
    const auto& poses = request_->goals[label].poses;
    return std::find(poses.begin(), poses.end(), p) != poses.end();
  }

  /// The first safe interval of `p` from tick `from` on.
  Interval safe_interval(const Pose& p, Tick from) {
    cells_.clear();
    space_.cells(p, cells_);
    for (Tick t = from;;) {
      Tick first = t, end = kForever;
      for (const geometry::Cell& c : cells_) {
        const auto run = table_.free_run(c, t, robot_);
        if (run.first == kForever) return {kForever, kForever};
        first = std::max(first, run.first);
        end = std::min(end, run.end);
      }
      if (first == t) return {t, end == kForever ? kForever : end - 1};
      t = first;  // some cell is held at t: look again from where they all might be free
    }
  }

  static std::size_t state_hash(const Pose& pose, Tick end, std::uint32_t label) {
    std::uint64_t h = static_cast<std::uint64_t>(typename Space::PoseHash{}(pose));
    h ^= static_cast<std::uint64_t>(end) * 0x9E3779B97F4A7C15ULL + label * 0x85EBCA6BULL;
    h ^= h >> 32;
    h *= 0xD6E8FEB86659FD93ULL;
    h ^= h >> 32;
    return static_cast<std::size_t>(h);
  }
  static constexpr int kIndexBits = 40;
  static constexpr std::uint64_t kIndexMask = (std::uint64_t{1} << kIndexBits) - 1;
  static std::uint64_t fingerprint(std::size_t hash) {
    return static_cast<std::uint64_t>(hash) >> kIndexBits << kIndexBits;
  }
  /// The slot of the state (p, end, label) whose state_hash is `hash`, or the empty slot where it
  /// would go.
  std::uint64_t& slot_of(const Pose& p, Tick end, std::uint32_t label, std::size_t hash) {
    const std::uint64_t print = fingerprint(hash);
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
      std::uint64_t& s = memory_.slots[i];
      if (s == 0) return s;
      if ((s & ~kIndexMask) != print) continue;
      const Node& n = memory_.nodes[static_cast<std::size_t>((s & kIndexMask) - 1)];
      if (n.end == end && n.label == label && n.pose == p) return s;
    }
  }
  void grow() {
    std::vector<std::uint64_t> old(memory_.slots.size() * 2, 0);
    old.swap(memory_.slots);
    mask_ = memory_.slots.size() - 1;
    for (const std::uint64_t s : old) {
      if (s == 0) continue;
      const Node& n = memory_.nodes[static_cast<std::size_t>((s & kIndexMask) - 1)];
      slot_of(n.pose, n.end, n.label, state_hash(n.pose, n.end, n.label)) = s;
    }
  }
  /// Records an arrival at (p, interval ending at `end`, label) at t, unless it is no earlier than
  /// the one known, and opens it.
  void push(const Pose& p, std::int64_t t, Tick end, std::uint32_t label, std::int64_t parent) {
    const std::size_t hash = state_hash(p, end, label);
    std::uint64_t* slot = &slot_of(p, end, label, hash);
    Node* known =
        *slot != 0 ? &memory_.nodes[static_cast<std::size_t>((*slot & kIndexMask) - 1)] : nullptr;
    if (known && known->t <= t) return;
    if (!known && 2 * (states_ + 1) > memory_.slots.size()) {
      grow();
      slot = &slot_of(p, end, label, hash);
    }
    // The static h of a state already known (reached again, earlier) is its node's: it depends
    // on (pose, label) only, and a quarter of the arrivals of a crowded build are such.
    std::int64_t value;
    if (known) {
      value = known->h;
      known->superseded = true;
    } else {
      value = h(p, label);
      ++states_;
    }
    const auto index = static_cast<std::int64_t>(memory_.nodes.size());
    *slot = fingerprint(hash) | (static_cast<std::uint64_t>(index) + 1);
    memory_.nodes.push_back({p, t, end, label, false, parent, value});
    const std::int64_t g = t - request_->start_time;
    const std::int64_t estimate = h_at(value, label, t);
    const std::int64_t weighted =
        weight_ == 1.0
            ? estimate
            : static_cast<std::int64_t>(std::ceil(weight_ * static_cast<double>(estimate)));
    memory_.open.push_back(SearchMemory<Pose>::Open::of(g + weighted, g, index));
    std::push_heap(memory_.open.begin(), memory_.open.end(), std::greater<>{});
  }

  /// At the current goal: dwell — from its not_before on, inside this interval — then the label
  /// advances.
  void dwell(const Node& node, std::int64_t index) {
    // At a pose of the goal h is at most that pose's via: most states are too far to look.
    if (node.label >= goal_count() || node.h > farthest_via_[node.label] ||
        !is_goal_pose(node.pose, node.label))
      return;
    const auto& goal = request_->goals[node.label];
    const std::int64_t done = std::max(node.t, goal.not_before) + goal.dwell;
    if (instant(done) <= node.end) push(node.pose, done, node.end, node.label + 1, index);
  }

  /// Moves: leave at the move tick m (odd, within this interval) into an interval of the neighbour
  /// that holds m and the arrival m + 1; the earliest m for each such interval.
  void move(const Node& node, std::int64_t index) {
    next_.clear();
    space_.neighbours(node.pose, next_);
    for (const Pose& q : next_) {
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

  /// The path to node `index`: waits and dwells appear as repeated poses.
  void rebuild_path(std::int64_t index, Path& result) const {
    std::vector<const Node*> chain;
    for (std::int64_t k = index; k >= 0; k = memory_.nodes[static_cast<std::size_t>(k)].parent)
      chain.push_back(&memory_.nodes[static_cast<std::size_t>(k)]);
    std::reverse(chain.begin(), chain.end());
    result.goal_times.assign(goal_count(), 0);
    result.poses.push_back(chain[0]->pose);
    for (std::size_t k = 1; k < chain.size(); ++k) {
      const Node& from = *chain[k - 1];
      for (std::int64_t t = from.t + 1; t < chain[k]->t; ++t) result.poses.push_back(from.pose);
      if (chain[k]->label != from.label)
        result.goal_times[from.label] = chain[k]->t - request_->goals[from.label].dwell;
      if (chain[k]->t > from.t) result.poses.push_back(chain[k]->pose);
    }
  }

  const Space& space_;
  const ReservationTable& table_;
  RobotId robot_;
  SearchMemory<Pose>& memory_;
  const LandmarkDistances<Space>* landmark_;
  // By label, pose by pose (prepare_heuristic): the poses h looks at, their heuristic keys
  // (KeyedHeuristic spaces), landmark distances, and the bound on the rest of the way.
  std::vector<std::vector<Pose>> goal_poses_;
  std::vector<std::vector<typename detail::HeuristicKeyOf<Space>::type>> goal_keys_;
  std::vector<std::vector<int>> goal_landmarks_;
  std::vector<std::vector<std::int64_t>> via_;
  const Request* request_ = nullptr;
  std::vector<Pose> single_end_;
  std::vector<std::int64_t> rest_, ready_;
  std::vector<std::int64_t> farthest_via_;  // by label: the largest via, before any pose is dropped
  std::vector<geometry::Cell> cells_;
  std::vector<Pose> next_;
  std::vector<char> dropped_;
  std::size_t mask_ = 0;
  std::size_t states_ = 0;
  std::size_t expansions_ = 0;
  double weight_ = 1.0;
};

/// This thread's search memory for poses of type `Pose`, shared by the searches on this thread
/// (which must therefore not nest).
template <class Pose>
SearchMemory<Pose>& thread_search_memory() {
  thread_local SearchMemory<Pose> memory;
  return memory;
}

/// Plans `request` for `robot` with MultiLabelAStar, with this thread's search memory for the
/// pose type (so calls on one thread must not nest). See MultiLabelAStar for the contract and
/// the complexity.
template <PoseSpace Space>
MultiLabelPath<typename Space::Pose> multi_label_astar(
    const Space& space, const MultiLabelRequest<typename Space::Pose>& request,
    const ReservationTable& table, RobotId robot, const SearchLimits& limits = {},
    const LandmarkDistances<Space>* landmark = nullptr) {
  return MultiLabelAStar<Space>(space, table, robot, thread_search_memory<typename Space::Pose>(),
                                landmark)
      .solve(request, limits);
}

}  // namespace voxplan::planning
