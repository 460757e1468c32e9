// The whole build-order pipeline of the paper (§III.A–B): slice graph, flips, contraction, node
// orders, workloads and one total order.
#pragma once

#include <vector>

#include "voxplan/graphs/dependency_graph.hpp"
#include "voxplan/graphs/ground_reachability.hpp"
#include "voxplan/graphs/node_order.hpp"
#include "voxplan/graphs/order_verifier.hpp"
#include "voxplan/graphs/unbuildable.hpp"

namespace voxplan::graphs {

/// Options of `compute_build_order`.
struct BuildOrderOptions {
  /// Run `verify_order` (the independent verifier) on the total order before returning it, and
  /// throw UnbuildableConfiguration instead of returning an order that fails. Costs about as much
  /// as the rest of the pipeline; switch off only where the caller verifies itself.
  bool verify = true;
  /// Where each slice's BFS starts (SliceSeed; the default: automatic).
  SliceSeed seed = SliceSeed::automatic;
};

/// Everything the pipeline computes, for callers that want more than the order.
struct BuildOrder {
  /// The slice graph after the flips (`flipped` lists the reversed edges, so the original graph is
  /// this one with those edges turned back).
  SliceGraph slices;
  std::vector<FlippedEdge> flipped;
  /// G_C after contraction, with each node's voxels in build order, workloads and levels.
  DependencyGraph graph;
  /// node_of_slice[s] is the node of G_C that contains slice s.
  std::vector<NodeId> node_of_slice;
  /// One full valid placement sequence.
  std::vector<geometry::VoxelId> order;
};

/// Computes the dependency DAG G_C and a build order of `configuration` (§III.A–B):
/// `build_slice_graph`, `make_reachable_from_ground`, `contract_pillars`, `order_node_voxels`,
/// `compute_workloads`, `compute_levels`, `total_voxel_order`.
/// An empty configuration gives an empty result.
/// @throws UnbuildableConfiguration naming the voxels if some voxels are not connected to the base,
///         or no valid order is found.
/// Complexity: O(n log n) for n voxels (one sort into (z, y, x) order; everything else linear),
/// plus the O(V·(V + E)/64) of `compute_workloads` on the V nodes of G_C.
BuildOrder compute_build_order(const geometry::Configuration& configuration,
                               const BuildOrderOptions& options = {});

/// The nodes of G_C as the verifier sees them (cells instead of ids), indexed by NodeId.
std::vector<NodeSchedule> node_schedules(const geometry::Configuration& configuration,
                                         const DependencyGraph& graph);

}  // namespace voxplan::graphs
