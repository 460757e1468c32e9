// Per-node voxel counts, workloads and topological levels of G_C (paper §III.C).
#pragma once

#include "voxplan/graphs/dependency_graph.hpp"

namespace voxplan::graphs {

/// Sets `workload` of every node: its own voxel count plus the voxel counts of every node that has
/// it as an ancestor (its descendants), as §III.C defines it for assigning teams.
/// Method: descendant sets as bitsets, propagated in reverse topological order, 64·k target nodes
/// at a time so memory stays O(V·k/8) bytes.
/// @pre `graph` is acyclic and `voxels` of each node is filled.
/// Complexity: O(V·(V + E)/64) for V nodes and E edges — the only step that is not linear in the
/// voxels; V is the number of nodes of G_C, which pillar contraction keeps small (1 for a solid
/// block).
void compute_workloads(DependencyGraph& graph);

/// Sets `level` of every node to the length of the longest path from a root. O(V + E).
/// @pre `graph` is acyclic.
void compute_levels(DependencyGraph& graph);

}  // namespace voxplan::graphs
