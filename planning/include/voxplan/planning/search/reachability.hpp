// Whether a request can ever be served with the reservations that last for ever: the check the
// construction planner makes before a search could wait in vain (docs/robot-model.md, "Never
// blocked for good").
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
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

/// A map from (pose, stage) pairs to a step, by open addressing (load <= 1/2), that empties in
/// O(1): a slot counts only if it was written in the current generation. reachable_eventually
/// visits up to every pose of the structure per check; in a std::unordered_set per stage,
/// allocating and rehashing took a fifth of the planning time of a 10^5-voxel build.
template <class Pose, class Hash>
class PoseStageMap {
 public:
  /// Empties the map. O(1), but O(capacity) once every 2^32 calls.
  void clear() {
    size_ = 0;
    if (++generation_ == 0) {
      std::fill(slots_.begin(), slots_.end(), Slot{});
      generation_ = 1;
    }
  }
  /// The step of (p, stage), inserted with `step` if it was not there; second: whether it was
  /// inserted. The pointer holds until the next insertion. O(1) expected.
  std::pair<std::int64_t*, bool> try_emplace(const Pose& p, std::uint32_t stage,
                                             std::int64_t step) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Slot& s = find(p, stage);
    if (s.generation == generation_) return {&s.step, false};
    s = {p, stage, generation_, step};
    ++size_;
    return {&s.step, true};
  }
  /// The step of (p, stage), or nullptr if it is not there.
  const std::int64_t* find_step(const Pose& p, std::uint32_t stage) const {
    if (slots_.empty()) return nullptr;
    const Slot& s = find(p, stage);
    return s.generation == generation_ ? &s.step : nullptr;
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    Pose pose{};
    std::uint32_t stage = 0;
    std::uint32_t generation = 0;  // 0: never written
    std::int64_t step = 0;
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
/// shortest way's length, a goal's not_before, its dwell), so a cell that closes after them counts
/// as open and `true` can still mean "only in time", which the search decides, but `false` proves
/// that no path exists at any time: a trip whose way home is shut by the voxels it helps place is
/// found without exhausting every safe interval.
///
/// An A* search without time over (pose, goals done), which stops once an end pose is met, or,
/// undecided, once it has visited `max_visits` pairs: then it answers true and the search decides
/// (a walled-in region that large costs the search its limit, no more). Its heuristic is
/// MultiLabelAStar's without landmarks (the space's bound to each pose of the current goal plus a
/// bound on the rest of the way from there) and is consistent, so a pair is taken from the open
/// list at its earliest step, the step the pair is checked open at: the answer is that of a
/// breadth-first search in levels of time, which visits every pair within the way's length of the
/// start — on a 10^5-voxel block most of the top for every cargo trip. O(min(max_visits, pairs
/// visited) · (log of them + poses per goal)).
template <PoseSpace Space>
bool reachable_eventually(const Space& space,
                          const MultiLabelRequest<typename Space::Pose>& request,
                          const ReservationTable& table, RobotId robot,
                          std::size_t max_visits = std::numeric_limits<std::size_t>::max()) {
  using Pose = typename Space::Pose;
  std::vector<geometry::Cell> cells;
  std::vector<const std::vector<Pose>*> sets;
  for (const auto& goal : request.goals) sets.push_back(&goal.poses);
  const std::vector<Pose> end{request.endpoint};
  sets.push_back(request.park.empty() ? &end : &request.park);
  const std::size_t last = sets.size() - 1;
  // A goal without poses is never reached (and its h would be infinite).
  for (const auto& goal : request.goals)
    if (goal.poses.empty()) return false;
  auto in = [&](const Pose& p, std::size_t stage) {
    return std::find(sets[stage]->begin(), sets[stage]->end(), p) != sets[stage]->end();
  };
  // h(p, stage): the least, over the poses q of the stage's goal, of the space's bound on the moves
  // from p to q plus via[stage][i], a bound on the rest from q (its dwell, then the next stage's
  // h at q). Consistent: each term changes by at most one per move, and at a goal pose h is at
  // most the dwell plus the next stage's h.
  std::vector<std::vector<std::int64_t>> via(sets.size());
  using Key = typename detail::HeuristicKeyOf<Space>::type;
  std::vector<std::vector<Key>> keys(sets.size());
  if constexpr (KeyedHeuristic<Space>) {
    for (std::size_t stage = 0; stage <= last; ++stage)
      for (const Pose& q : *sets[stage]) keys[stage].push_back(Space::heuristic_key(q));
  }
  // A request that ends where its last goal's dwell is over is served once that stage is reached.
  const bool ends_at_last_goal = request.ends_at_last_goal && !request.goals.empty();
  auto h = [&](const Pose& p, std::size_t stage) {
    if (stage == last && ends_at_last_goal) return std::int64_t{0};
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    [[maybe_unused]] Key key{};
    if constexpr (KeyedHeuristic<Space>) key = Space::heuristic_key(p);
    for (std::size_t i = 0; i < sets[stage]->size(); ++i) {
      std::int64_t moves;
      if constexpr (KeyedHeuristic<Space>) {
        moves = Space::heuristic(key, keys[stage][i]);
      } else {
        moves = space.heuristic(p, (*sets[stage])[i]);
      }
      best = std::min(best, moves + via[stage][i]);
    }
    return best;
  };
  via[last].assign(sets[last]->size(), 0);
  for (std::size_t stage = last; stage-- > 0;) {
    for (const Pose& q : *sets[stage])
      via[stage].push_back(request.goals[stage].dwell + h(q, stage + 1));
  }
  // earliest: the earliest step found for (pose, stage); the open list by (f, -step).
  thread_local detail::PoseStageMap<Pose, typename Space::PoseHash> earliest;
  earliest.clear();
  struct Open {
    std::int64_t f, step;
    Pose pose;
    std::uint32_t stage;
    bool operator>(const Open& o) const { return f != o.f ? f > o.f : step < o.step; }
  };
  std::vector<Open> open;
  // Reaches p with `stage` goals done at `step`; true once undecided.
  auto reach = [&](const Pose& p, std::uint32_t stage, std::int64_t step) {
    const auto [known, inserted] = earliest.try_emplace(p, stage, step);
    if (!inserted) {
      if (*known <= step) return false;
      *known = step;
    } else if (earliest.size() >= max_visits) {
      return true;
    }
    open.push_back({step + h(p, stage), step, p, stage});
    std::push_heap(open.begin(), open.end(), std::greater<>{});
    return false;
  };
  if (reach(request.start, 0, request.start_time)) return true;
  std::vector<Pose> around;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>{});
    const Open at = open.back();
    open.pop_back();
    if (*earliest.find_step(at.pose, at.stage) < at.step) continue;  // reached earlier since
    // The start only has to be free now (multi_label_astar checks it): the robot moves off it.
    const bool start = at.stage == 0 && at.pose == request.start;
    if (!start && !detail::open_at(space, table, robot, at.pose, at.step, cells)) continue;
    if (at.stage == last && (ends_at_last_goal || in(at.pose, last))) return true;
    if (at.stage < last && in(at.pose, at.stage)) {
      const auto& goal = request.goals[at.stage];
      if (reach(at.pose, at.stage + 1, std::max(at.step, goal.not_before) + goal.dwell))
        return true;
    }
    around.clear();
    space.neighbours(at.pose, around);
    for (const Pose& q : around)
      if (reach(q, at.stage, at.step + 1)) return true;
  }
  return false;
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
