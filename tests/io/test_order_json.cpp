#include <gtest/gtest.h>

#include <sstream>

#include "voxplan/io/order_json.hpp"

namespace voxplan::io {
namespace {

TEST(OrderJson, RoundTripsNodesAndOrder) {
  // A bridge: two posts, a beam, and a cell hanging under the beam's middle.
  const geometry::Configuration c({{0, 0, 1},
                                   {0, 0, 2},
                                   {4, 0, 1},
                                   {4, 0, 2},
                                   {0, 0, 3},
                                   {1, 0, 3},
                                   {2, 0, 3},
                                   {3, 0, 3},
                                   {4, 0, 3},
                                   {2, 0, 2}});
  const graphs::BuildOrder build = graphs::compute_build_order(c);
  std::ostringstream out;
  write_order_json(out, c, build);
  const OrderFile file = parse_order(out.str(), "o.json");
  ASSERT_EQ(file.order.size(), build.order.size());
  for (std::size_t i = 0; i < file.order.size(); ++i)
    EXPECT_EQ(file.order[i], c.cell(build.order[i]));
  ASSERT_TRUE(file.has_nodes);
  const auto expected = graphs::node_schedules(c, build.graph);
  ASSERT_EQ(file.nodes.size(), expected.size());
  for (std::size_t v = 0; v < expected.size(); ++v) {
    EXPECT_EQ(file.nodes[v].voxels, expected[v].voxels);
    EXPECT_EQ(file.nodes[v].predecessors, expected[v].predecessors);
  }
  EXPECT_TRUE(graphs::verify_all_interleavings(c, file.nodes));
  // The documented fields are present.
  for (const char* field :
       {"\"voxels\": 10", "\"slice_graph\"", "\"flips\": 1", "\"workload\"", "\"predecessors\""}) {
    EXPECT_NE(out.str().find(field), std::string::npos) << field;
  }
}

TEST(OrderJson, RejectsBadFiles) {
  EXPECT_THROW(parse_order("{", "o.json"), FormatError);
  EXPECT_THROW(parse_order(R"({"nodes": []})", "o.json"), FormatError);
  EXPECT_THROW(parse_order(R"({"order": [[0,0]]})", "o.json"), FormatError);
  EXPECT_THROW(
      parse_order(R"({"order": [], "nodes": [{"id": 0, "voxels": [], "predecessors": [4]}]})",
                  "o.json"),
      FormatError);
  EXPECT_THROW(parse_order(R"({"order": [], "nodes": [{"id": 0, "voxels": [], "predecessors": []},
                                                      {"id": 0, "voxels": [], "predecessors": []}]})",
                           "o.json"),
               FormatError);
}

}  // namespace
}  // namespace voxplan::io

namespace voxplan::io {
namespace {

TEST(OrderJson, ErrorsNameTheJsonPath) {
  try {
    parse_order(
        R"({"order": [], "nodes": [{"id": 0, "voxels": [[0,0,1],[1,0,"x"]], "predecessors": []}]})",
        "o.json");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("nodes[0].voxels[1][2] is not an integer (\"x\")"),
              std::string::npos)
        << e.what();
  }
  try {
    parse_order(R"({"order": 5})", "o.json");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("\"order\" is not an array"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace voxplan::io
