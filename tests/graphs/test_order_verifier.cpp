// The verifiers must fail on each kind of fault: a verifier that cannot fail proves nothing.
#include <gtest/gtest.h>

#include "common.hpp"

namespace voxplan::graphs {

using geometry::Cell;
using geometry::Configuration;
namespace {

const Configuration kRow({{0, 0, 1}, {1, 0, 1}, {2, 0, 1}});

TEST(VerifyOrder, AcceptsAValidOrder) {
  EXPECT_TRUE(verify_order(kRow, std::vector<Cell>{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}}));
  EXPECT_TRUE(verify_order(kRow, std::vector<Cell>{{1, 0, 1}, {2, 0, 1}, {0, 0, 1}}));
}

TEST(VerifyOrder, FindsAUnitWideGapAlongX) {
  const OrderVerdict v = verify_order(kRow, std::vector<Cell>{{0, 0, 1}, {2, 0, 1}, {1, 0, 1}});
  EXPECT_EQ(v.fault, OrderFault::tight_gap);
  EXPECT_EQ(v.step, 2u);
  EXPECT_EQ(v.cell, (Cell{1, 0, 1}));
  EXPECT_NE(v.message.find("along x"), std::string::npos);
}

TEST(VerifyOrder, FindsAGapAgainstTheBase) {
  // (0,0,1) placed after (0,0,2) lies between the base and (0,0,2).
  const Configuration c({{0, 0, 1}, {0, 0, 2}, {1, 0, 1}, {1, 0, 2}});
  const OrderVerdict v =
      verify_order(c, std::vector<Cell>{{1, 0, 1}, {1, 0, 2}, {0, 0, 2}, {0, 0, 1}});
  EXPECT_EQ(v.fault, OrderFault::tight_gap);
  EXPECT_NE(v.message.find("along z"), std::string::npos);
}

TEST(VerifyOrder, FindsEachOtherFault) {
  EXPECT_EQ(verify_order(kRow, std::vector<Cell>{{0, 0, 1}, {5, 0, 1}}).fault,
            OrderFault::not_in_target);
  EXPECT_EQ(verify_order(kRow, std::vector<Cell>{{0, 0, 1}, {0, 0, 1}}).fault,
            OrderFault::placed_twice);
  EXPECT_EQ(verify_order(kRow, std::vector<Cell>{{0, 0, 1}, {1, 0, 1}}).fault, OrderFault::missing);
  const Configuration hanging({{0, 0, 1}, {0, 0, 2}, {1, 0, 2}});
  const OrderVerdict v = verify_order(hanging, std::vector<Cell>{{1, 0, 2}, {0, 0, 1}, {0, 0, 2}});
  EXPECT_EQ(v.fault, OrderFault::not_attached);
  EXPECT_EQ(v.step, 0u);
}

TEST(VerifyAllInterleavings, CatchesUnrelatedNodesThatCanCloseAGap) {
  // (0,0,1) and (2,0,1) in independent nodes; (1,0,1) in a node after neither: some interleaving
  // places both ends first. After both, it is a gap in every interleaving.
  std::vector<NodeSchedule> nodes = {{{{0, 0, 1}}, {}}, {{{2, 0, 1}}, {}}, {{{1, 0, 1}}, {0}}};
  OrderVerdict v = verify_all_interleavings(kRow, nodes);
  EXPECT_EQ(v.fault, OrderFault::tight_gap);
  EXPECT_NE(v.message.find("some interleaving"), std::string::npos);
  nodes[2].predecessors = {0, 1};
  EXPECT_EQ(verify_all_interleavings(kRow, nodes).fault, OrderFault::tight_gap);
  // Made safe: the end node waits for the middle.
  nodes = {{{{0, 0, 1}}, {}}, {{{2, 0, 1}}, {2}}, {{{1, 0, 1}}, {0}}};
  EXPECT_TRUE(verify_all_interleavings(kRow, nodes));
}

TEST(VerifyAllInterleavings, CatchesAttachmentThatDependsOnTheInterleaving) {
  const Configuration c({{0, 0, 1}, {0, 0, 2}, {1, 0, 2}});
  // (1,0,2) attaches only to (0,0,2), which is in a node it does not wait for.
  const std::vector<NodeSchedule> nodes = {{{{0, 0, 1}, {0, 0, 2}}, {}}, {{{1, 0, 2}}, {}}};
  EXPECT_EQ(verify_all_interleavings(c, nodes).fault, OrderFault::not_attached);
}

TEST(VerifyAllInterleavings, ChecksTheStructure) {
  EXPECT_EQ(verify_all_interleavings(
                kRow, std::vector<NodeSchedule>{{{{0, 0, 1}}, {1}}, {{{1, 0, 1}, {2, 0, 1}}, {0}}})
                .fault,
            OrderFault::cyclic);
  EXPECT_EQ(verify_all_interleavings(
                kRow, std::vector<NodeSchedule>{{{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}}, {7}}})
                .fault,
            OrderFault::bad_predecessor);
  EXPECT_EQ(
      verify_all_interleavings(kRow, std::vector<NodeSchedule>{{{{0, 0, 1}, {1, 0, 1}}, {}}}).fault,
      OrderFault::missing);
  EXPECT_EQ(verify_all_interleavings(kRow, std::vector<NodeSchedule>{{{{0, 0, 1}, {1, 0, 1}}, {}},
                                                                     {{{1, 0, 1}, {2, 0, 1}}, {0}}})
                .fault,
            OrderFault::placed_twice);
}

TEST(RandomInterleaving, RespectsNodeOrdersAndDependencies) {
  const Configuration c(testing::box(0, 0, 1, 4, 4, 3));
  std::vector<NodeSchedule> nodes(3);
  for (const Cell& cell : c.cells())
    nodes[cell.x < 2 ? 0 : cell.x == 2 ? 1 : 2].voxels.push_back(cell);
  nodes[2].predecessors = {1};
  bool interleaved = false;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const std::vector<Cell> sequence = random_interleaving(nodes, seed);
    ASSERT_EQ(sequence.size(), c.size());
    std::size_t next[3] = {0, 0, 0};
    std::size_t last_of_node1 = 0, first_of_node2 = sequence.size();
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      const int node = sequence[i].x < 2 ? 0 : sequence[i].x == 2 ? 1 : 2;
      EXPECT_EQ(sequence[i], nodes[node].voxels[next[node]++]);
      if (node == 1) last_of_node1 = i;
      if (node == 2) first_of_node2 = std::min(first_of_node2, i);
      if (i > 0 && node == 0 && (sequence[i - 1].x >= 2)) interleaved = true;
    }
    EXPECT_LT(last_of_node1, first_of_node2);
  }
  EXPECT_TRUE(interleaved);
}

}  // namespace
}  // namespace voxplan::graphs
