#include "voxplan/graphs/workload.hpp"

#include <algorithm>

#include "voxplan/graphs/topological_order.hpp"

namespace voxplan::graphs {

void compute_workloads(DependencyGraph& graph) {
  const std::size_t count = boost::num_vertices(graph);
  const std::vector<NodeId> order = topological_node_order(graph);
  for (NodeId v = 0; v < count; ++v) graph[v].workload = graph[v].voxels.size();

  // Targets are processed in blocks of kWords * 64 nodes: reaches[v] holds, for the block, which
  // targets are descendants of v (or v itself).
  constexpr std::size_t kWords = 16;
  constexpr std::size_t kBlock = kWords * 64;
  std::vector<std::uint64_t> reaches(count * kWords);
  for (std::size_t first = 0; first < count; first += kBlock) {
    const std::size_t last = std::min(count, first + kBlock);
    std::fill(reaches.begin(), reaches.end(), 0);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const NodeId v = *it;
      std::uint64_t* row = &reaches[v * kWords];
      if (v >= first && v < last) row[(v - first) / 64] |= std::uint64_t{1} << ((v - first) % 64);
      for (auto [e, end] = boost::out_edges(v, graph); e != end; ++e) {
        const std::uint64_t* child = &reaches[boost::target(*e, graph) * kWords];
        for (std::size_t k = 0; k < kWords; ++k) row[k] |= child[k];
      }
    }
    for (NodeId v = 0; v < count; ++v) {
      const std::uint64_t* row = &reaches[v * kWords];
      for (std::size_t k = 0; k < kWords; ++k) {
        for (std::uint64_t bits = row[k]; bits != 0; bits &= bits - 1) {
          const std::size_t target =
              first + k * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
          if (target != v) graph[v].workload += graph[target].voxels.size();
        }
      }
    }
  }
}

void compute_levels(DependencyGraph& graph) {
  for (const NodeId v : topological_node_order(graph)) {
    std::uint32_t level = 0;
    for (auto [e, end] = boost::in_edges(v, graph); e != end; ++e) {
      level = std::max(level, graph[boost::source(*e, graph)].level + 1);
    }
    graph[v].level = level;
  }
}

}  // namespace voxplan::graphs
