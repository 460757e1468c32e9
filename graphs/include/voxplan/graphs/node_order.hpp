// The build order inside each node of G_C (paper §III.B, "further ordering").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "voxplan/graphs/dependency_graph.hpp"

namespace voxplan::graphs {

/// Where the BFS inside a slice starts. The paper (§III.B) allows "any voxel in v that neighbors a
/// voxel in a predecessor of v"; which one decides how long the BFS fronts are, and so how many
/// teams can work on a slice side by side (docs/algorithms.md, "Where a slice's BFS starts").
enum class SliceSeed : std::uint8_t {
  /// The lowest possible seed in (y, x): a corner of a rectangular slice. The paper's examples, the
  /// evaluation and the terrain comparison are measured with it.
  first,
  /// The possible seed nearest the slice's centre, measured along the slice: the one whose largest
  /// BFS distance to four extreme voxels (found by farthest-point sweeps) is least, ties by the
  /// least sum of the four, then by (y, x). The BFS from it takes about the fewest rounds, so its
  /// fronts are about the longest: up to four times those from a corner.
  central,
  /// `central` for slices of kCentralSeedVoxels voxels or more, `first` for smaller ones.
  automatic,
};

/// Every SliceSeed, for option lists.
inline constexpr std::array kSliceSeeds{SliceSeed::first, SliceSeed::central, SliceSeed::automatic};
/// "first", "central" or "auto".
std::string_view to_string(SliceSeed seed);
/// The SliceSeed `to_string` names `name`, or nullopt.
std::optional<SliceSeed> slice_seed_named(std::string_view name);

/// The slice size from which SliceSeed::automatic starts the BFS at the centre. Measured
/// (docs/results.md, "Seeds at the slices' centres", blocks ten layers high): on 10 x 10 and
/// 14 x 14 slices the centre builds from 6 % faster to 12 % slower than the corner, and with 32
/// teams and four depots on 10 x 10 it expands three times as much; from 20 x 20 on, with four
/// depots, it builds within -8 % to +3 % with 8 and 32 teams and 10-20 % shorter with 100, where
/// many teams crowd a corner's front.
inline constexpr std::size_t kCentralSeedVoxels = 400;

/// Fills `DependencyNode::voxels` of every node with an order that never places a voxel into a
/// unit-wide gap and always attaches it to a placed voxel, the base, or a voxel of a predecessor
/// node.
///
/// A node is built slice by slice along its chain. In each slice:
///  1. the voxels touching an already built cell vertically — the previous slice, a predecessor
///     node, or the base — are the possible seeds; those whose holding cell is the base or has a
///     face-neighbour in its own layer are preferred (not the top of a one-voxel pedestal, where
///     the robots would have nothing to stand on to place it: every other voxel of the slice waits
///     for the seed); among them `seed` picks the lowest in (y, x) or the most central (SliceSeed);
///  2. a BFS from the seed over the slice (4-connectivity) orients every in-layer adjacency from
///     the nearer voxel to the farther one (the grid is bipartite, so no ties): the graph G_v;
///  3. repair (§III.B): a voxel with incoming edges from both sides along x or y is a violator.
///     Violators are taken in increasing (z, y, x) order; each gets all its edges to
///     higher-coordinate neighbours turned outwards, and a neighbour that now violates is repaired
///     next (a stack). Edges only ever turn towards higher coordinates, so the repair ends after at
///     most two flips per voxel;
///  4. the order is a FIFO topological order of the repaired G_v (Kahn).
/// Neighbours outside the node are accounted for: the only ones that can be occupied while the
/// slice is built are its vertical neighbours in the preceding slice or a predecessor node, and in
/// the base. A voxel with such neighbours on both vertical sides cannot be placed at all.
///
/// @pre `graph` comes from `contract_pillars` on `slices` (acyclic; every slice reachable).
/// @throws UnbuildableConfiguration naming the voxels if a slice has a voxel sandwiched vertically
/// by
///         built cells, or the repaired G_v has a cycle (no valid order found for the slice).
/// Complexity: O(n) for n voxels (six BFS over a slice with a central seed, one otherwise).
void order_node_voxels(const geometry::Configuration& configuration, const SliceGraph& slices,
                       DependencyGraph& graph, SliceSeed seed = SliceSeed::automatic);

}  // namespace voxplan::graphs
