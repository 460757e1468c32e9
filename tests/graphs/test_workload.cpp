#include <gtest/gtest.h>

#include <set>

#include "common.hpp"
#include "voxplan/graphs/topological_order.hpp"
#include "voxplan/graphs/workload.hpp"

namespace voxplan::graphs {
namespace {

DependencyGraph diamond() {
  // a -> b, a -> c, b -> d, c -> d with 1, 2, 3, 4 voxels: d is counted once in a's workload.
  DependencyGraph g(4);
  for (NodeId v = 0; v < 4; ++v) g[v].voxels.assign(v + 1, 0);
  boost::add_edge(0, 1, g);
  boost::add_edge(0, 2, g);
  boost::add_edge(1, 3, g);
  boost::add_edge(2, 3, g);
  return g;
}

TEST(Workload, CountsEveryDescendantOnce) {
  DependencyGraph g = diamond();
  compute_workloads(g);
  EXPECT_EQ(g[0].workload, 10u);
  EXPECT_EQ(g[1].workload, 6u);
  EXPECT_EQ(g[2].workload, 7u);
  EXPECT_EQ(g[3].workload, 4u);
}

TEST(Workload, LevelsAreLongestPathsFromRoots) {
  DependencyGraph g = diamond();
  boost::add_edge(0, 3, g);
  compute_levels(g);
  EXPECT_EQ(g[0].level, 0u);
  EXPECT_EQ(g[1].level, 1u);
  EXPECT_EQ(g[3].level, 2u);
}

TEST(Workload, AgreesWithDescendantSearchOnLargeRandomDags) {
  // More than one block of 1024 targets, so the blocked propagation is exercised.
  std::mt19937_64 rng(23);
  const std::size_t n = 2500;
  DependencyGraph g(n);
  for (NodeId v = 0; v < n; ++v) g[v].voxels.assign(1 + rng() % 5, 0);
  for (int e = 0; e < 6000; ++e) {
    const NodeId a = static_cast<NodeId>(rng() % n), b = static_cast<NodeId>(rng() % n);
    if (a < b && !boost::edge(a, b, g).second) boost::add_edge(a, b, g);
  }
  compute_workloads(g);
  for (NodeId v = 0; v < n; v += 97) {
    std::set<std::size_t> seen{v};
    std::vector<std::size_t> stack{v};
    std::uint64_t expected = 0;
    while (!stack.empty()) {
      const auto u = stack.back();
      stack.pop_back();
      expected += g[u].voxels.size();
      for (auto [e, end] = boost::out_edges(u, g); e != end; ++e)
        if (seen.insert(boost::target(*e, g)).second) stack.push_back(boost::target(*e, g));
    }
    EXPECT_EQ(g[v].workload, expected) << "node " << v;
  }
}

TEST(TopologicalOrder, IsDeterministicAndRespectsEdges) {
  const DependencyGraph g = diamond();
  EXPECT_EQ(topological_node_order(g), (std::vector<NodeId>{0, 1, 2, 3}));
  DependencyGraph cyclic = diamond();
  boost::add_edge(3, 0, cyclic);
  EXPECT_THROW(topological_node_order(cyclic), std::logic_error);
}

}  // namespace
}  // namespace voxplan::graphs
