// The build order inside each node of G_C (paper §III.B, "further ordering").
#pragma once

#include <vector>

#include "voxplan/graphs/dependency_graph.hpp"

namespace voxplan::graphs {

/// Fills `DependencyNode::voxels` of every node with an order that never places a voxel into a
/// unit-wide gap and always attaches it to a placed voxel, the base, or a voxel of a predecessor
/// node.
///
/// A node is built slice by slice along its chain. In each slice:
///  1. the voxels touching an already built cell vertically — the previous slice, a predecessor
///     node, or the base — are the possible seeds; the seed is the lowest in (y, x) whose
///     holding cell is the base or has a face-neighbour in its own layer (not the top of a
///     one-voxel pedestal, where the robots would have nothing to stand on to place it: every
///     other voxel of the slice waits for the seed), else the lowest;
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
/// Complexity: O(n) for n voxels.
void order_node_voxels(const geometry::Configuration& configuration, const SliceGraph& slices,
                       DependencyGraph& graph);

}  // namespace voxplan::graphs
