// Order JSON (docs/formats.md): G_C and a full build order, as `voxplan order --json` writes it.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "voxplan/graphs/build_order.hpp"
#include "voxplan/io/format_error.hpp"

namespace voxplan::io {

/// Writes `{"voxels", "slice_graph": {"nodes", "edges"}, "flips", "nodes": [{"id", "voxels",
/// "predecessors", "workload", "z_range", "level"}], "order"}`. Node voxels are in build order
/// within the node; `order` is one full valid sequence. Streams; O(n).
void write_order_json(std::ostream& out, const geometry::Configuration& configuration,
                      const graphs::BuildOrder& build);

/// An order file as read back: the full sequence and, when the file has "nodes", the node DAG.
struct OrderFile {
  std::vector<geometry::Cell> order;
  std::vector<graphs::NodeSchedule> nodes;
  bool has_nodes = false;
};

/// Parses an order file (only "order" is required; "nodes" is read when present, with node ids
/// mapped to positions). @throws FormatError naming `source` and the problem. O(n).
OrderFile parse_order(const std::string& text, const std::string& source);

/// Reads and parses an order file. @throws FormatError.
OrderFile read_order(const std::string& path);

}  // namespace voxplan::io
