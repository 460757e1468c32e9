// Assigning teams of robots to nodes of G_C (paper §III.C).
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "voxplan/graphs/dependency_graph.hpp"

namespace voxplan::planning {

/// Progress of one node of G_C during a build.
struct NodeProgress {
  /// Voxels of the node not yet claimed by a team.
  std::size_t unclaimed = 0;
  /// True once every voxel of the node is placed.
  bool complete = false;
  /// Teams currently working on the node.
  std::uint32_t teams = 0;
};

/// The node a team that has just become free should work on (§III.C):
///  1. a free node — no team on it, voxels unclaimed, every predecessor complete — preferring the
///     highest workload, then the smallest id;
///  2. otherwise, among the nodes that teams are already working on and that still have unclaimed
///     voxels, the one of highest workload / (teams already on it), compared exactly; ties to the
///     smallest id;
///  3. nothing (std::nullopt) when no node has unclaimed voxels available.
/// @pre progress.size() == num_vertices(graph); workloads are computed.
/// Complexity: O(V + E).
std::optional<graphs::NodeId> choose_node_for_team(const graphs::DependencyGraph& graph,
                                                   std::span<const NodeProgress> progress);

}  // namespace voxplan::planning
