#include "voxplan/graphs/build_order.hpp"

#include "voxplan/geometry/connectivity.hpp"
#include "voxplan/graphs/node_order.hpp"
#include "voxplan/graphs/topological_order.hpp"
#include "voxplan/graphs/workload.hpp"

namespace voxplan::graphs {

using geometry::Cell;
using geometry::Configuration;
using geometry::VoxelId;

BuildOrder compute_build_order(const Configuration& configuration,
                               const BuildOrderOptions& options) {
  BuildOrder result;
  if (configuration.empty()) return result;

  const geometry::GroundedConnectivity grounding =
      geometry::analyse_grounded_connectivity(configuration);
  if (!grounding.is_grounded()) {
    std::vector<Cell> cells;
    for (const VoxelId v : grounding.floating) cells.push_back(configuration.cell(v));
    // The message first: the order in which arguments are evaluated is unspecified, and the
    // cells are moved.
    const std::string problem = std::to_string(cells.size()) + " voxels in " +
                                std::to_string(grounding.floating_components) +
                                " parts are not connected to the base";
    throw UnbuildableConfiguration(problem, std::move(cells));
  }

  result.slices = build_slice_graph(configuration);
  if (!make_reachable_from_ground(result.slices, result.flipped)) {
    throw std::logic_error(
        "compute_build_order: a slice of a grounded configuration stayed unreachable");
  }
  result.graph = contract_pillars(result.slices, result.node_of_slice);
  order_node_voxels(configuration, result.slices, result.graph, options.seed);
  compute_workloads(result.graph);
  compute_levels(result.graph);
  result.order = total_voxel_order(result.graph);

  if (options.verify) {
    std::vector<Cell> sequence;
    sequence.reserve(result.order.size());
    for (const VoxelId v : result.order) sequence.push_back(configuration.cell(v));
    if (const OrderVerdict verdict = verify_order(configuration, sequence); !verdict) {
      throw UnbuildableConfiguration("no valid order found (" + verdict.message + ")",
                                     {verdict.cell});
    }
  }
  return result;
}

std::vector<NodeSchedule> node_schedules(const Configuration& configuration,
                                         const DependencyGraph& graph) {
  std::vector<NodeSchedule> nodes(boost::num_vertices(graph));
  for (NodeId v = 0; v < nodes.size(); ++v) {
    for (const VoxelId voxel : graph[v].voxels)
      nodes[v].voxels.push_back(configuration.cell(voxel));
    for (auto [e, end] = boost::in_edges(v, graph); e != end; ++e) {
      nodes[v].predecessors.push_back(boost::source(*e, graph));
    }
  }
  return nodes;
}

}  // namespace voxplan::graphs
