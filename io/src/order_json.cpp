#include "voxplan/io/order_json.hpp"

#include <charconv>
#include <unordered_map>

#include "json_cells.hpp"

namespace voxplan::io {

using detail::Json;
using geometry::Cell;

namespace {

// A small buffered writer: the order of 10^6 voxels is ~20 MB of text, written without a DOM.
class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) { buffer_.reserve(kFlushAt + 256); }
  ~JsonWriter() { flush(); }
  JsonWriter& text(std::string_view s) {
    buffer_.append(s);
    if (buffer_.size() >= kFlushAt) flush();
    return *this;
  }
  JsonWriter& number(std::int64_t v) {
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, v).ptr;
    return text(std::string_view(digits, static_cast<std::size_t>(end - digits)));
  }
  JsonWriter& cell(const Cell& c) {
    return text("[").number(c.x).text(",").number(c.y).text(",").number(c.z).text("]");
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kFlushAt = 1 << 16;
  std::ostream& out_;
  std::string buffer_;
};

void write_cells(JsonWriter& w, const geometry::Configuration& configuration,
                 const std::vector<geometry::VoxelId>& voxels) {
  w.text("[");
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    if (i != 0) w.text(",");
    w.cell(configuration.cell(voxels[i]));
  }
  w.text("]");
}

}  // namespace

void write_order_json(std::ostream& out, const geometry::Configuration& configuration,
                      const graphs::BuildOrder& build) {
  const graphs::DependencyGraph& g = build.graph;
  JsonWriter w(out);
  w.text("{\n  \"voxels\": ").number(static_cast<std::int64_t>(configuration.size()));
  w.text(",\n  \"slice_graph\": {\"nodes\": ")
      .number(static_cast<std::int64_t>(boost::num_vertices(build.slices.graph)))
      .text(", \"edges\": ")
      .number(static_cast<std::int64_t>(boost::num_edges(build.slices.graph)))
      .text("}");
  w.text(",\n  \"flips\": ").number(static_cast<std::int64_t>(build.flipped.size()));
  w.text(",\n  \"nodes\": [");
  for (graphs::NodeId v = 0; v < boost::num_vertices(g); ++v) {
    const graphs::DependencyNode& node = g[v];
    w.text(v == 0 ? "\n    " : ",\n    ").text("{\"id\": ").number(v).text(", \"predecessors\": [");
    bool first = true;
    for (auto [e, end] = boost::in_edges(v, g); e != end; ++e, first = false) {
      w.text(first ? "" : ",").number(static_cast<std::int64_t>(boost::source(*e, g)));
    }
    w.text("], \"workload\": ").number(static_cast<std::int64_t>(node.workload));
    w.text(", \"z_range\": [").number(node.z_min).text(",").number(node.z_max).text("]");
    w.text(", \"level\": ").number(node.level);
    w.text(", \"voxels\": ");
    write_cells(w, configuration, node.voxels);
    w.text("}");
  }
  w.text("\n  ],\n  \"order\": ");
  write_cells(w, configuration, build.order);
  w.text("\n}\n");
}

OrderFile parse_order(const std::string& text, const std::string& source) {
  const detail::CellDocument document =
      detail::parse_cell_document(text, source, {"order", "nodes/#/voxels"});
  const Json& doc = document.dom;
  OrderFile result;
  result.order = detail::cell_list(document, detail::member(doc, "order", "the order file", source),
                                   "\"order\"", source);
  const auto nodes_it = doc.find("nodes");
  if (nodes_it == doc.end()) return result;
  const Json& nodes = detail::array(*nodes_it, "\"nodes\"", source);
  result.has_nodes = true;
  std::unordered_map<std::int64_t, std::size_t> position_of_id;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string path = "nodes[" + std::to_string(i) + "]";
    const Json& id = detail::member(nodes[i], "id", path, source);
    if (!id.is_number_integer()) throw FormatError(source, path + ".id is not an integer");
    if (!position_of_id.emplace(id.get<std::int64_t>(), i).second) {
      throw FormatError(source, path + ".id " + detail::describe(id) + " is used twice");
    }
  }
  result.nodes.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string path = "nodes[" + std::to_string(i) + "]";
    result.nodes[i].voxels = detail::cell_list(
        document, detail::member(nodes[i], "voxels", path, source), path + ".voxels", source);
    const Json& predecessors = detail::array(detail::member(nodes[i], "predecessors", path, source),
                                             path + ".predecessors", source);
    for (const Json& p : predecessors) {
      if (!p.is_number_integer())
        throw FormatError(source, path + ".predecessors has a non-integer id");
      const auto it = position_of_id.find(p.get<std::int64_t>());
      if (it == position_of_id.end()) {
        throw FormatError(source, path + ".predecessors names unknown node " + p.dump());
      }
      result.nodes[i].predecessors.push_back(it->second);
    }
  }
  return result;
}

OrderFile read_order(const std::string& path) { return parse_order(read_text_file(path), path); }

}  // namespace voxplan::io
