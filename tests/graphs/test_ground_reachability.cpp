#include <gtest/gtest.h>

#include <boost/graph/topological_sort.hpp>

#include "common.hpp"

namespace voxplan::graphs {

using geometry::Cell;
using geometry::Configuration;
namespace {

using test::slice_at;

// Every slice reachable from a slice at z = 1 along the edges.
bool all_reachable_from_ground(const SliceDigraph& g) {
  std::vector<char> seen(boost::num_vertices(g), 0);
  std::vector<std::size_t> stack;
  for (std::size_t v = 0; v < seen.size(); ++v)
    if (g[v].z == 1) seen[v] = 1, stack.push_back(v);
  while (!stack.empty()) {
    const auto u = stack.back();
    stack.pop_back();
    for (auto [e, end] = boost::out_edges(u, g); e != end; ++e)
      if (!seen[boost::target(*e, g)])
        seen[boost::target(*e, g)] = 1, stack.push_back(boost::target(*e, g));
  }
  return std::all_of(seen.begin(), seen.end(), [](char s) { return s != 0; });
}

bool is_acyclic(const SliceDigraph& g) {
  std::vector<std::size_t> order;
  try {
    boost::topological_sort(g, std::back_inserter(order));
    return true;
  } catch (const boost::not_a_dag&) {
    return false;
  }
}

// Lemma 1: no slice has predecessors both above and below it.
bool predecessors_on_one_side(const SliceDigraph& g) {
  for (std::size_t v = 0; v < boost::num_vertices(g); ++v) {
    bool above = false, below = false;
    for (auto [e, end] = boost::in_edges(v, g); e != end; ++e) {
      (g[boost::source(*e, g)].z > g[v].z ? above : below) = true;
    }
    if (above && below) return false;
  }
  return true;
}

TEST(GroundReachability, Fig3FlipsBothHangingLayers) {
  const Configuration c(test::fig3_cells());
  SliceGraph s = build_slice_graph(c);
  std::vector<FlippedEdge> flipped;
  ASSERT_TRUE(make_reachable_from_ground(s, flipped));
  ASSERT_EQ(flipped.size(), 2u);
  // Highest first: the layer at z = 3 now hangs from the beam, then the cell at z = 2 from it.
  EXPECT_EQ(flipped[0].from, slice_at(c, s, {0, 0, 4}));
  EXPECT_EQ(flipped[0].to, slice_at(c, s, {3, 0, 3}));
  EXPECT_EQ(flipped[1].from, slice_at(c, s, {3, 0, 3}));
  EXPECT_EQ(flipped[1].to, slice_at(c, s, {5, 0, 2}));
  EXPECT_TRUE(all_reachable_from_ground(s.graph));
  EXPECT_TRUE(test::has_edge(s.graph, slice_at(c, s, {3, 0, 3}), slice_at(c, s, {5, 0, 2})));
}

TEST(GroundReachability, ConfigurationsStandingOnTheBaseNeedNoFlips) {
  const Configuration c(testing::box(0, 0, 1, 3, 3, 4));
  SliceGraph s = build_slice_graph(c);
  std::vector<FlippedEdge> flipped;
  EXPECT_TRUE(make_reachable_from_ground(s, flipped));
  EXPECT_TRUE(flipped.empty());
}

// A slice v (z = 2) hangs under two reachable slices u2 and u (z = 3), which both carry the roof w
// (z = 4); u2 rests on a post. Flipping only (v, u), as a literal reading of §III.A suggests, would
// leave v -> u2 and close the cycle u2 -> w -> u -> v -> u2; flipping all of v's edges into the
// reachable set keeps G_C acyclic.
TEST(GroundReachability, FlippingOneEdgeOnlyWouldCloseACycle) {
  const std::vector<Cell> cells = {{0, 0, 1}, {0, 0, 2},             // post
                                   {0, 0, 3}, {1, 0, 3}, {2, 0, 3},  // u2 (with the post's top)
                                   {2, 0, 2}, {3, 0, 2}, {4, 0, 2},  // v
                                   {4, 0, 3},                        // u
                                   {0, 0, 4}, {1, 0, 4}, {2, 0, 4}, {3, 0, 4}, {4, 0, 4}};  // w
  const Configuration c(cells);
  SliceGraph s = build_slice_graph(c);
  const SliceId v = slice_at(c, s, {3, 0, 2}), u = slice_at(c, s, {4, 0, 3}),
                u2 = slice_at(c, s, {1, 0, 3});

  SliceGraph literal = s;  // the one-edge variant: flip (u, w), then only (v, u)
  const SliceId w = slice_at(c, s, {2, 0, 4});
  boost::remove_edge(u, w, literal.graph);
  boost::add_edge(w, u, literal.graph);
  boost::remove_edge(v, u, literal.graph);
  boost::add_edge(u, v, literal.graph);
  EXPECT_FALSE(is_acyclic(literal.graph));

  std::vector<FlippedEdge> flipped;
  ASSERT_TRUE(make_reachable_from_ground(s, flipped));
  EXPECT_EQ(flipped.size(), 3u);
  EXPECT_TRUE(is_acyclic(s.graph));
  EXPECT_TRUE(test::has_edge(s.graph, u, v));
  EXPECT_TRUE(test::has_edge(s.graph, u2, v));
  EXPECT_TRUE(predecessors_on_one_side(s.graph));
  test::expect_valid_build(c, compute_build_order(c));
}

TEST(GroundReachability, RandomHangingConfigurationsKeepLemma1) {
  std::mt19937_64 rng(17);
  int with_flips = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Configuration c(testing::random_hanging_cells(rng, 10 + rng() % 80, 7));
    SliceGraph s = build_slice_graph(c);
    const std::size_t edges = boost::num_edges(s.graph);
    std::vector<FlippedEdge> flipped;
    ASSERT_TRUE(make_reachable_from_ground(s, flipped));
    with_flips += !flipped.empty();
    EXPECT_EQ(boost::num_edges(s.graph), edges);
    EXPECT_TRUE(all_reachable_from_ground(s.graph));
    EXPECT_TRUE(is_acyclic(s.graph));
    EXPECT_TRUE(predecessors_on_one_side(s.graph)) << "trial " << trial;
    for (const FlippedEdge& f : flipped) EXPECT_GT(s.graph[f.from].z, s.graph[f.to].z);
  }
  EXPECT_GT(with_flips, 50);
}

}  // namespace
}  // namespace voxplan::graphs
