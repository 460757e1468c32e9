// Topological orders of G_C and the total voxel order (paper §III).
#pragma once

#include <vector>

#include "voxplan/graphs/dependency_graph.hpp"

namespace voxplan::graphs {

/// A topological order of the nodes of G_C; among ready nodes the smallest id comes first, so the
/// order is deterministic.
/// @throws std::logic_error if `graph` has a cycle.
/// Complexity: O((V + E) log V).
std::vector<NodeId> topological_node_order(const DependencyGraph& graph);

/// One full valid placement sequence: the nodes in `topological_node_order`, each node's voxels in
/// its own order. @pre `voxels` of each node is filled. Complexity: O(n + (V + E) log V).
std::vector<geometry::VoxelId> total_voxel_order(const DependencyGraph& graph);

}  // namespace voxplan::graphs
