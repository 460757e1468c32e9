// Landmark distances for the A* heuristic (ALT: A*, landmarks and the triangle inequality;
// Goldberg and Harrelson, SODA 2005): the moves from a landmark set — the depots' loading stances —
// to every pose of the pose graph, found once by a breadth-first search and looked up in O(1).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "voxplan/planning/search/pose_space.hpp"

namespace voxplan::planning {

namespace detail {
/// The space's pose numbering (NumberedPoses), or an empty type.
template <class Space>
struct PoseKeysOf {
  struct type {};
};
template <NumberedPoses Space>
struct PoseKeysOf<Space> {
  using type = decltype(std::declval<const Space&>().pose_keys());
};
}  // namespace detail

/// d(L, p): the fewest moves from the nearest pose of a landmark set L to pose p in a pose graph
/// without other robots. Moves are reversible, so for every two poses p, q,
/// d(p, q) >= |d(L, p) - d(L, q)| (the triangle inequality): a lower bound on the moves between
/// any two poses the graph connects, exact for q on a shortest path from L through p — a SOLL-E
/// going from the depot to a hand-off, say. MultiLabelAStar takes the larger of it and the space's
/// heuristic (MultiLabelRequest::landmark).
///
/// The distances hold for the pose graph they were computed on. The construction planner's graph
/// grows poses and loses others as voxels are placed: `lower` after each placement brings the new
/// poses in, so the table stays a valid bound on the current graph (see there), and the planner
/// recomputes it from scratch every few placements to tighten what lost poses made loose.
template <PoseSpace Space>
class LandmarkDistances {
 public:
  using Pose = typename Space::Pose;

  LandmarkDistances() = default;
  /// Breadth-first search of `space` from `landmarks`. O(poses reached · moves per pose).
  LandmarkDistances(const Space& space, std::span<const Pose> landmarks) {
    if constexpr (NumberedPoses<Space>) keys_ = space.pose_keys();
    slots_.assign(std::size_t{1} << 12, Slot{});
    std::vector<Pose> frontier, next, around;
    for (const Pose& p : landmarks)
      if (insert(p, 0)) frontier.push_back(p);
    for (int d = 1; !frontier.empty(); ++d) {
      next.clear();
      for (const Pose& p : frontier) {
        around.clear();
        space.neighbours(p, around);
        for (const Pose& q : around)
          if (insert(q, d)) next.push_back(q);
      }
      frontier.swap(next);
    }
  }

  /// Brings poses new to the graph into the table: each of `new_poses` gets one more than its
  /// nearest neighbour's distance, and what that lowers is lowered in turn (a Dijkstra search from
  /// the lowered poses, decreases only).
  ///
  /// Why it holds: the table is 1-Lipschitz on the graph's moves (|d(p) - d(q)| <= 1 for every move
  /// p-q) and 0 on L, and every pose connected to L has a distance. Then d(p) <= d(L, p), and
  /// |d(p) - d(q)| <= d(p, q) for any two poses: the landmark bound stays a lower bound, and a
  /// consistent one. A breadth-first search gives such a table; a graph that loses poses keeps it
  /// (it loses moves), and moves it gains all touch a new pose (`new_poses` must be all of them:
  /// every pose with a move it did not have before), which this relaxes until every move is
  /// 1-Lipschitz again. Poses lost keep their stale entries, never looked up (no move reaches them).
  /// Distances only fall: on a graph that lost poses they can be below d(L, p), never above.
  /// O((new poses + poses lowered) · moves per pose · log).
  void lower(const Space& space, std::span<const Pose> new_poses) {
    if (slots_.empty()) return;
    std::vector<Pose> around;
    std::vector<std::pair<int, Pose>> heap;  // (distance, pose), a min-heap
    const auto later = [](const auto& x, const auto& y) { return x.first > y.first; };
    for (const Pose& p : new_poses) {
      around.clear();
      space.neighbours(p, around);
      int best = -1;
      for (const Pose& q : around) {
        const int d = to(q);
        if (d >= 0 && (best < 0 || d < best)) best = d;
      }
      if (best >= 0 && set_if_lower(p, best + 1)) {
        heap.emplace_back(best + 1, p);
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), later);
      const auto [d, p] = heap.back();
      heap.pop_back();
      if (to(p) != d) continue;  // lowered again since
      around.clear();
      space.neighbours(p, around);
      for (const Pose& q : around)
        if (set_if_lower(q, d + 1)) {
          heap.emplace_back(d + 1, q);
          std::push_heap(heap.begin(), heap.end(), later);
        }
    }
  }

  /// d(L, p), or -1 if p was not reached (not a pose of that graph, or in another part of it).
  /// O(1).
  int to(const Pose& p) const {
    if (slots_.empty()) return -1;
    const std::size_t i = find(key_of(p));
    return i == kAbsent ? -1 : slots_[i].distance;
  }
  /// Poses reached.
  std::size_t size() const { return size_; }

 private:
  // Open addressing, load <= 1/2: the look-up is on every search state's heuristic, where
  // std::unordered_map cost 18 % of the planning time of a 10,000-voxel build. In spaces that
  // number their poses a slot holds the key (16 bytes, not a SOLL-E stance's 36): the look-up
  // mostly misses the cache, and a smaller table misses it less.
  using Keys = typename detail::PoseKeysOf<Space>::type;
  using Key = std::conditional_t<NumberedPoses<Space>, std::uint64_t, Pose>;
  Key key_of(const Pose& p) const {
    if constexpr (NumberedPoses<Space>) {
      return keys_(p);
    } else {
      return p;
    }
  }
  struct Slot {
    Key key{};
    int distance = -1;  // -1: empty
  };
  std::size_t slot_index(const Key& key) const {
    std::uint64_t h;
    if constexpr (NumberedPoses<Space>) {
      h = key;
    } else {
      h = static_cast<std::uint64_t>(typename Space::PoseHash{}(key));
    }
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDULL;
    h ^= h >> 33;
    return static_cast<std::size_t>(h) & (slots_.size() - 1);
  }
  bool insert(const Pose& p, int distance) { return insert_key(key_of(p), distance); }
  // The index of the slot holding `key`, or kAbsent. @pre slots_ is not empty.
  static constexpr std::size_t kAbsent = ~std::size_t{0};
  std::size_t find(const Key& key) const {
    for (std::size_t i = slot_index(key);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i].distance < 0) return kAbsent;
      if (slots_[i].key == key) return i;
    }
  }
  // Sets p's distance if it has none or a larger one; true if it did.
  bool set_if_lower(const Pose& p, int distance) {
    const Key key = key_of(p);
    const std::size_t i = find(key);
    if (i == kAbsent) return insert_key(key, distance);  // refuses kNoPoseKey
    if (slots_[i].distance <= distance) return false;
    slots_[i].distance = distance;
    return true;
  }
  bool insert_key(const Key& key, int distance) {
    if constexpr (NumberedPoses<Space>) {
      if (key == kNoPoseKey) return false;  // not a pose of the graph (never one the search meets)
    }
    if (2 * (size_ + 1) > slots_.size()) grow();
    for (std::size_t i = slot_index(key);; i = (i + 1) & (slots_.size() - 1)) {
      Slot& s = slots_[i];
      if (s.distance < 0) {
        s = {key, distance};
        ++size_;
        return true;
      }
      if (s.key == key) return false;
    }
  }
  void grow() {
    std::vector<Slot> old(slots_.size() * 2);
    old.swap(slots_);
    size_ = 0;
    for (const Slot& s : old)
      if (s.distance >= 0) insert_key(s.key, s.distance);
  }

  [[no_unique_address]] Keys keys_{};
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

}  // namespace voxplan::planning
