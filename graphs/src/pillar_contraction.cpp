#include <algorithm>

#include "voxplan/graphs/dependency_graph.hpp"

namespace voxplan::graphs {

namespace {

// True if the edge from `u` to its single successor is contractible: u has exactly one successor
// and that successor has exactly one predecessor.
bool continues_chain(const SliceDigraph& g, SliceId u) {
  if (boost::out_degree(u, g) != 1) return false;
  const auto next = boost::target(*boost::out_edges(u, g).first, g);
  return boost::in_degree(next, g) == 1;
}

}  // namespace

DependencyGraph contract_pillars(const SliceGraph& slices, std::vector<NodeId>& node_of_slice) {
  const SliceDigraph& g = slices.graph;
  const std::size_t count = boost::num_vertices(g);
  constexpr NodeId kUnassigned = 0xFFFFFFFFu;
  node_of_slice.assign(count, kUnassigned);

  // A slice starts a chain unless it is the single successor of a slice that continues a chain.
  DependencyGraph result;
  for (SliceId s = 0; s < count; ++s) {
    if (boost::in_degree(s, g) == 1) {
      const auto p = static_cast<SliceId>(boost::source(*boost::in_edges(s, g).first, g));
      if (continues_chain(g, p)) continue;
    }
    const auto id = static_cast<NodeId>(boost::add_vertex(result));
    DependencyNode& node = result[id];
    node.z_min = node.z_max = g[s].z;
    for (SliceId t = s;;) {
      node.slices.push_back(t);
      node_of_slice[t] = id;
      node.z_min = std::min(node.z_min, g[t].z);
      node.z_max = std::max(node.z_max, g[t].z);
      if (!continues_chain(g, t)) break;
      t = static_cast<SliceId>(boost::target(*boost::out_edges(t, g).first, g));
    }
  }
  // Every slice lies on exactly one chain unless the graph had a cycle of chain edges.
  for (SliceId s = 0; s < count; ++s) {
    if (node_of_slice[s] == kUnassigned) {
      throw std::logic_error("contract_pillars: the slice graph has a cycle through slice " +
                             std::to_string(s));
    }
  }
  for (NodeId v = 0; v < boost::num_vertices(result); ++v) {
    const SliceId last = result[v].slices.back();
    for (auto [e, end] = boost::out_edges(last, g); e != end; ++e) {
      boost::add_edge(v, node_of_slice[boost::target(*e, g)], result);
    }
  }
  return result;
}

}  // namespace voxplan::graphs
