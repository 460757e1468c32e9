#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "voxplan/io/graphviz.hpp"

namespace voxplan::io {
namespace {

geometry::Configuration fig3() {
  std::vector<geometry::Cell> cells;
  for (int z = 1; z <= 4; ++z) cells.push_back({0, 0, z});
  for (int x = 1; x <= 5; ++x) cells.push_back({x, 0, 4});
  for (int x = 3; x <= 5; ++x) cells.push_back({x, 0, 3});
  cells.push_back({5, 0, 2});
  cells.push_back({3, 0, 1});  // a second post under the hanging layer makes G_C branch
  cells.push_back({3, 0, 2});
  return geometry::Configuration(cells);
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(Graphviz, DependencyGraphHasOneLabelledNodePerNode) {
  const auto c = fig3();
  const graphs::BuildOrder build = graphs::compute_build_order(c);
  std::ostringstream out;
  write_dependency_dot(out, build.graph);
  const std::string dot = out.str();
  EXPECT_EQ(count(dot, "voxels\\nz "), boost::num_vertices(build.graph));
  EXPECT_EQ(count(dot, "->"), boost::num_edges(build.graph));
  for (graphs::NodeId v = 0; v < boost::num_vertices(build.graph); ++v) {
    EXPECT_NE(dot.find("workload " + std::to_string(build.graph[v].workload) + "\""),
              std::string::npos);
  }
  EXPECT_NE(dot.find("fillcolor="), std::string::npos);
}

TEST(Graphviz, SliceGraphShowsOriginalDirectionsAndMarksFlips) {
  const graphs::BuildOrder build = graphs::compute_build_order(fig3());
  std::ostringstream out;
  write_slice_dot(out, build);
  EXPECT_EQ(count(out.str(), "->"), boost::num_edges(build.slices.graph));
  EXPECT_EQ(count(out.str(), "flipped\"]"), build.flipped.size());
  ASSERT_FALSE(build.flipped.empty());
  // A flipped edge is drawn as it was: from the hanging slice (lower z) up to the one above it.
  const auto& f = build.flipped.front();
  EXPECT_NE(out.str().find(std::to_string(f.to) + "->" + std::to_string(f.from) + " [style=dashed"),
            std::string::npos);
}

TEST(Graphviz, DotRendersTheOutput) {
  if (std::system("command -v dot > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "graphviz is not installed";
  const graphs::BuildOrder build = graphs::compute_build_order(fig3());
  const std::string base = ::testing::TempDir() + "voxplan_graphviz_test";
  {
    std::ofstream a(base + "_gc.dot"), b(base + "_slices.dot");
    write_dependency_dot(a, build.graph);
    write_slice_dot(b, build);
  }
  for (const char* which : {"_gc", "_slices"}) {
    const std::string cmd = "dot -Tsvg " + base + which + ".dot -o " + base + which + ".svg";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream svg(base + which + ".svg");
    std::stringstream content;
    content << svg.rdbuf();
    EXPECT_NE(content.str().find("<svg"), std::string::npos);
  }
}

}  // namespace
}  // namespace voxplan::io
