#include "voxplan/io/graphviz.hpp"

#include <boost/graph/graphviz.hpp>

namespace voxplan::io {

namespace {

// Writes the attributes of one node of G_C.
struct DependencyNodeWriter {
  const graphs::DependencyGraph& graph;
  template <class Vertex>
  void operator()(std::ostream& out, const Vertex& v) const {
    const graphs::DependencyNode& node = graph[v];
    out << "[label=\"" << v << "\\n" << node.voxels.size() << " voxels\\nz " << node.z_min;
    if (node.z_max != node.z_min) out << "-" << node.z_max;
    out << "\\nworkload " << node.workload << "\", fillcolor=" << (node.level % 12) + 1 << "]";
  }
};

struct SliceEdge {
  bool flipped = false;
};
using OriginalSliceGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS,
                                                 boost::no_property, SliceEdge>;

struct SliceNodeWriter {
  const graphs::SliceDigraph& graph;
  template <class Vertex>
  void operator()(std::ostream& out, const Vertex& v) const {
    out << "[label=\"s" << v << "\\nz " << graph[v].z << "\\n"
        << graph[v].voxels.size() << " voxels\"]";
  }
};

struct SliceEdgeWriter {
  const OriginalSliceGraph& graph;
  template <class Edge>
  void operator()(std::ostream& out, const Edge& e) const {
    if (graph[e].flipped) out << "[style=dashed, color=red, fontcolor=red, label=\"flipped\"]";
  }
};

struct GraphAttributes {
  const char* name;
  const char* node_style;
  void operator()(std::ostream& out) const {
    out << "label=\"" << name << "\";\nrankdir=BT;\nnode [" << node_style << "];\n";
  }
};

}  // namespace

void write_dependency_dot(std::ostream& out, const graphs::DependencyGraph& graph) {
  boost::write_graphviz(
      out, graph, DependencyNodeWriter{graph}, boost::default_writer{},
      GraphAttributes{"G_C (dependency graph)", "shape=box, style=filled, colorscheme=set312"});
}

void write_slice_dot(std::ostream& out, const graphs::BuildOrder& build) {
  const graphs::SliceDigraph& current = build.slices.graph;
  OriginalSliceGraph original(boost::num_vertices(current));
  std::vector<std::vector<graphs::SliceId>> flipped_into(boost::num_vertices(current));
  for (const graphs::FlippedEdge& f : build.flipped) flipped_into[f.from].push_back(f.to);
  for (auto [e, end] = boost::edges(current); e != end; ++e) {
    const auto u = static_cast<graphs::SliceId>(boost::source(*e, current));
    const auto v = static_cast<graphs::SliceId>(boost::target(*e, current));
    const auto& reversed = flipped_into[u];
    if (std::find(reversed.begin(), reversed.end(), v) != reversed.end()) {
      boost::add_edge(v, u, SliceEdge{true}, original);
    } else {
      boost::add_edge(u, v, SliceEdge{false}, original);
    }
  }
  boost::write_graphviz(
      out, original, SliceNodeWriter{current}, SliceEdgeWriter{original},
      GraphAttributes{"slice graph (before flips and contraction)", "shape=ellipse"});
}

}  // namespace voxplan::io
