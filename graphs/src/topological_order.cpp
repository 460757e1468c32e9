#include "voxplan/graphs/topological_order.hpp"

#include <functional>
#include <queue>
#include <stdexcept>

namespace voxplan::graphs {

using geometry::VoxelId;

std::vector<NodeId> topological_node_order(const DependencyGraph& graph) {
  const std::size_t count = boost::num_vertices(graph);
  std::vector<std::size_t> pending(count);
  std::priority_queue<NodeId, std::vector<NodeId>, std::greater<>> ready;
  for (NodeId v = 0; v < count; ++v) {
    pending[v] = boost::in_degree(v, graph);
    if (pending[v] == 0) ready.push(v);
  }
  std::vector<NodeId> order;
  order.reserve(count);
  while (!ready.empty()) {
    const NodeId v = ready.top();
    ready.pop();
    order.push_back(v);
    for (auto [e, end] = boost::out_edges(v, graph); e != end; ++e) {
      const auto w = static_cast<NodeId>(boost::target(*e, graph));
      if (--pending[w] == 0) ready.push(w);
    }
  }
  if (order.size() != count) throw std::logic_error("topological_node_order: G_C has a cycle");
  return order;
}

std::vector<VoxelId> total_voxel_order(const DependencyGraph& graph) {
  std::vector<VoxelId> order;
  for (const NodeId v : topological_node_order(graph)) {
    order.insert(order.end(), graph[v].voxels.begin(), graph[v].voxels.end());
  }
  return order;
}

}  // namespace voxplan::graphs
