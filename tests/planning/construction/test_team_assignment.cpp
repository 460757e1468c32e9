#include <gtest/gtest.h>

#include "voxplan/graphs/workload.hpp"
#include "voxplan/planning/construction/team_assignment.hpp"

namespace voxplan::planning {

using graphs::DependencyGraph;
using graphs::NodeId;
namespace {

// root (2 voxels) -> left (3), root -> right (10).
DependencyGraph fork() {
  DependencyGraph g(3);
  g[0].voxels.assign(2, 0);
  g[1].voxels.assign(3, 0);
  g[2].voxels.assign(10, 0);
  boost::add_edge(0, 1, g);
  boost::add_edge(0, 2, g);
  graphs::compute_workloads(g);
  return g;
}

TEST(TeamAssignment, TakesAFreeNodeWhosePredecessorsAreComplete) {
  const DependencyGraph g = fork();
  std::vector<NodeProgress> p = {{2, false, 0}, {3, false, 0}, {10, false, 0}};
  EXPECT_EQ(choose_node_for_team(g, p), NodeId{0});
  p[0] = {0, true, 0};
  EXPECT_EQ(choose_node_for_team(g, p), NodeId{2});  // the free node of highest workload
  p[2].teams = 1;
  EXPECT_EQ(choose_node_for_team(g, p), NodeId{1});
}

TEST(TeamAssignment, JoinsTheNodeOfHighestWorkloadPerTeamWhenNoneIsFree) {
  const DependencyGraph g = fork();
  std::vector<NodeProgress> p = {{0, true, 0}, {3, false, 1}, {10, false, 4}};
  EXPECT_EQ(choose_node_for_team(g, p), NodeId{1});  // 3/1 > 10/4
  p[2].teams = 2;
  EXPECT_EQ(choose_node_for_team(g, p), NodeId{2});  // 10/2 > 3/1
  p[0] = {2, false, 1};                              // the root, not yet complete, blocks both
  p[1] = {3, false, 0};
  p[2] = {10, false, 0};
  EXPECT_EQ(choose_node_for_team(g, p), NodeId{0});
  p[0].unclaimed = 0;  // every voxel claimed: nothing to do
  EXPECT_EQ(choose_node_for_team(g, p), std::nullopt);
}

}  // namespace
}  // namespace voxplan::planning
