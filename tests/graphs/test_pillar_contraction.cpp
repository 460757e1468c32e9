#include <gtest/gtest.h>

#include "common.hpp"

namespace voxplan::graphs {

using geometry::Cell;
using geometry::Configuration;
namespace {

DependencyGraph contracted(const Configuration& c) {
  SliceGraph s = build_slice_graph(c);
  std::vector<FlippedEdge> flipped;
  EXPECT_TRUE(make_reachable_from_ground(s, flipped));
  std::vector<NodeId> node_of_slice;
  DependencyGraph g = contract_pillars(s, node_of_slice);
  // Invariant: every slice in exactly one node, consecutive slices of a node joined by an edge.
  std::vector<int> seen(boost::num_vertices(s.graph), 0);
  for (NodeId v = 0; v < boost::num_vertices(g); ++v) {
    for (std::size_t i = 0; i < g[v].slices.size(); ++i) {
      ++seen[g[v].slices[i]];
      EXPECT_EQ(node_of_slice[g[v].slices[i]], v);
      if (i > 0) {
        EXPECT_TRUE(test::has_edge(s.graph, g[v].slices[i - 1], g[v].slices[i]));
      }
    }
  }
  for (int count : seen) EXPECT_EQ(count, 1);
  return g;
}

TEST(PillarContraction, ABlockIsOnePillar) {
  const DependencyGraph g = contracted(Configuration(testing::box(0, 0, 1, 6, 6, 6)));
  ASSERT_EQ(boost::num_vertices(g), 1u);
  EXPECT_EQ(g[0].slices.size(), 6u);
  EXPECT_EQ(g[0].z_min, 1);
  EXPECT_EQ(g[0].z_max, 6);
}

TEST(PillarContraction, SeparatePillarsStaySeparate) {
  std::vector<Cell> cells;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      cells = testing::join(cells, testing::box(9 * i, 9 * j, 1, 3, 3, 6));
  const DependencyGraph g = contracted(Configuration(cells));
  EXPECT_EQ(boost::num_vertices(g), 4u);
  EXPECT_EQ(boost::num_edges(g), 0u);
}

TEST(PillarContraction, BranchesAreNotContracted) {
  // A slab on the base carrying two posts: the slab has two successors.
  std::vector<Cell> cells = testing::box(0, 0, 1, 3, 1, 1);
  cells = testing::join(cells, testing::box(0, 0, 2, 1, 1, 3));
  cells = testing::join(cells, testing::box(2, 0, 2, 1, 1, 3));
  const DependencyGraph g = contracted(Configuration(cells));
  ASSERT_EQ(boost::num_vertices(g), 3u);
  EXPECT_EQ(boost::num_edges(g), 2u);
  EXPECT_EQ(boost::out_degree(0, g), 2u);  // the slab is node 0 (lowest slice)
}

TEST(PillarContraction, ABridgeMergesTwoPosts) {
  std::vector<Cell> cells =
      testing::join(testing::box(0, 0, 1, 1, 1, 3), testing::box(4, 0, 1, 1, 1, 3));
  cells = testing::join(cells, testing::box(1, 0, 3, 3, 1, 1));
  const DependencyGraph g = contracted(Configuration(cells));
  ASSERT_EQ(boost::num_vertices(g), 3u);  // two posts (z 1-2) and the beam layer with their tops
  EXPECT_EQ(boost::num_edges(g), 2u);
}

}  // namespace
}  // namespace voxplan::graphs
