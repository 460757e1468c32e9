// What a robot's pose space must provide to be searched (multi_label_astar, reachable_eventually,
// reserve_path): the C++20 concept the compiler checks.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "voxplan/geometry/lattice.hpp"

namespace voxplan::planning {

/// A pose space (OMPL's "state space"): the poses of one robot kind on the current structure.
///  - `Pose`: a value type with ==, and `PoseHash`, a hash of it;
///  - `neighbours(pose, out)`: appends the poses one move away (the pose graph's edges, paper §II);
///  - `cells(pose, out)` (static): appends the cells the pose occupies, which reservations are
///    about;
///  - `heuristic(a, b)`: a lower bound on the moves from a to b, consistent (it changes by at most
///    one per move).
template <class S>
concept PoseSpace = std::equality_comparable<typename S::Pose> && std::copyable<typename S::Pose> &&
    requires(const S& space, const typename S::Pose& pose, std::vector<typename S::Pose>& poses,
             std::vector<geometry::Cell>& cells) {
  { typename S::PoseHash{}(pose) } -> std::convertible_to<std::size_t>;
  space.neighbours(pose, poses);
  S::cells(pose, cells);
  { space.heuristic(pose, pose) } -> std::convertible_to<int>;
};

/// A pose space whose heuristic can be computed from a key of each pose (`HeuristicKey`,
/// `heuristic_key(pose)`, `heuristic(key, key)`, equal to `heuristic(pose, pose)`): a search
/// computes the keys of its goals once and the key of each pose it reaches once, not once per pair.
template <class S>
concept KeyedHeuristic = PoseSpace<S> && requires(const typename S::Pose& pose) {
  typename S::HeuristicKey;
  { S::heuristic_key(pose) } -> std::convertible_to<typename S::HeuristicKey>;
  { S::heuristic(S::heuristic_key(pose), S::heuristic_key(pose)) } -> std::convertible_to<int>;
};

/// A pose space that can number its poses on the current structure: `pose_keys()` returns a
/// function object that maps each pose of the pose graph to a distinct 64-bit key, and any other
/// pose to kNoPoseKey or to a key no pose of the graph has. Tables of poses (LandmarkDistances)
/// then hold 8-byte keys rather than poses.
inline constexpr std::uint64_t kNoPoseKey = ~std::uint64_t{0};
template <class S>
concept NumberedPoses = PoseSpace<S> && requires(const S& space, const typename S::Pose& pose) {
  { space.pose_keys()(pose) } -> std::convertible_to<std::uint64_t>;
};

}  // namespace voxplan::planning
