// The dependency DAG G_C (paper §III) and the contraction of pillars (§III.B).
#pragma once

#include <boost/graph/adjacency_list.hpp>
#include <cstdint>
#include <vector>

#include "voxplan/graphs/slice_graph.hpp"

namespace voxplan::graphs {

/// A node of G_C: a chain of slices that is built as one unit.
struct DependencyNode {
  /// The slices of the node in the order they are built; consecutive slices are adjacent layers.
  std::vector<SliceId> slices;
  /// The node's voxels in build order (filled by `order_node_voxels`).
  std::vector<geometry::VoxelId> voxels;
  std::int32_t z_min = 0;
  std::int32_t z_max = 0;
  /// Voxels of this node plus those of every node that has it as an ancestor (§III.C).
  std::uint64_t workload = 0;
  /// Length of the longest path from a root to this node (0 for roots).
  std::uint32_t level = 0;
};

/// G_C: an edge (u, v) means every voxel of u is placed before any voxel of v.
using DependencyGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, DependencyNode>;
using NodeId = std::uint32_t;

/// Contracts every edge (u, v) of the (flipped) slice graph where v is u's only successor and u is
/// v's only predecessor, repeatedly, so each maximal such chain — a pillar without branching —
/// becomes one node (§III.B, Fig. 4). Predecessors of a node are those of its first slice,
/// successors those of its last. Fills `slices`, `z_min` and `z_max` of each node and
/// `node_of_slice`.
///
/// Node ids follow the smallest slice id of each chain's first slice, so they are deterministic.
/// @pre `slices.graph` is acyclic.
/// Complexity: O(V + E) for V slices and E edges.
DependencyGraph contract_pillars(const SliceGraph& slices, std::vector<NodeId>& node_of_slice);

}  // namespace voxplan::graphs
