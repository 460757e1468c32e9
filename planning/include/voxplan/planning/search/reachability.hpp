// Whether a request can ever be served with the reservations that last for ever: the check the
// construction planner makes before a search could wait in vain (docs/robot-model.md, "Never
// blocked for good").
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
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

/// A set of (pose, stage) pairs by open addressing (load <= 1/2) that empties in O(1): a slot
/// counts only if it was written in the current generation. reachable_eventually visits up to
/// every pose of the structure per check; in a std::unordered_set per stage, allocating and
/// rehashing took a fifth of the planning time of a 10^5-voxel build.
template <class Pose, class Hash>
class PoseStageSet {
 public:
  /// Empties the set. O(1), but O(capacity) once every 2^32 calls.
  void clear() {
    size_ = 0;
    if (++generation_ == 0) {
      std::fill(slots_.begin(), slots_.end(), Slot{});
      generation_ = 1;
    }
  }
  /// Inserts (p, stage); false if it was there already. O(1) expected.
  bool insert(const Pose& p, std::uint32_t stage) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Slot& s = find(p, stage);
    if (s.generation == generation_) return false;
    s = {p, stage, generation_};
    ++size_;
    return true;
  }
  bool contains(const Pose& p, std::uint32_t stage) const {
    return !slots_.empty() && find(p, stage).generation == generation_;
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    Pose pose{};
    std::uint32_t stage = 0;
    std::uint32_t generation = 0;  // 0: never written
  };
  std::size_t index(const Pose& p, std::uint32_t stage) const {
    auto h = static_cast<std::uint64_t>(Hash{}(p)) + stage * 0x9E3779B97F4A7C15ULL;
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDULL;
    h ^= h >> 33;
    return static_cast<std::size_t>(h) & (slots_.size() - 1);
  }
  // The slot of (p, stage), or the empty slot where it would go.
  Slot& find(const Pose& p, std::uint32_t stage) const {
    for (std::size_t i = index(p, stage);; i = (i + 1) & (slots_.size() - 1)) {
      Slot& s = slots_[i];
      if (s.generation != generation_ || (s.stage == stage && s.pose == p)) return s;
    }
  }
  void grow() {
    std::vector<Slot> old(std::max<std::size_t>(slots_.size() * 2, 1024));
    old.swap(slots_);
    const std::uint32_t live = generation_;
    for (const Slot& s : old) {
      if (s.generation != live) continue;
      find(s.pose, s.stage) = s;
    }
  }

  mutable std::vector<Slot> slots_;
  std::size_t size_ = 0;
  std::uint32_t generation_ = 1;
};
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
/// goals done) that stops once an end pose is met, or, undecided, once it has visited
/// `max_visits` pairs: then it answers true and the search decides (a walled-in region that large
/// costs the search its limit, no more). O(min(max_visits, poses visited · (goals + 1))).
template <PoseSpace Space>
bool reachable_eventually(const Space& space,
                          const MultiLabelRequest<typename Space::Pose>& request,
                          const ReservationTable& table, RobotId robot,
                          std::size_t max_visits = std::numeric_limits<std::size_t>::max()) {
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
  // seen: (pose, stage) reached, `stage` goals done. Entering a stage's goal set starts its
  // dwell; the next stage starts there once the dwell is over (`later`, by step).
  thread_local detail::PoseStageSet<Pose, typename Space::PoseHash> seen;
  seen.clear();
  std::vector<std::pair<Pose, std::size_t>> current, next;
  std::multimap<std::int64_t, std::pair<Pose, std::size_t>> later;
  // Reaches p with `stage` goals done at `step` (into `next`); true once the request is served.
  auto arrive = [&](const Pose& p, std::size_t stage, std::int64_t step) {
    if (!seen.insert(p, static_cast<std::uint32_t>(stage))) return false;
    if (stage == last && in(p, last)) return true;
    if (seen.size() >= max_visits) return true;  // undecided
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
        if (seen.contains(q, static_cast<std::uint32_t>(stage)) || !open(q, step)) continue;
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
