// Lattice distances: face steps everywhere, diagonal steps only around a cell of the structure.
#include <gtest/gtest.h>

#include "voxplan/planning/site/lattice_distance.hpp"

namespace voxplan::planning {
namespace {

TEST(LatticeDistances, FaceStepsOnABareBaseDiagonalsAroundTheStructure) {
  const Scenario site =
      make_scenario("one", geometry::Configuration({{5, 5, 1}}), BaseRectangle{{0, 0}, {10, 10}});
  const LatticeDistances from(site, {0, 0, 1});
  // On the bare base no cell at z = 1 is occupied, so steps in the plane are face steps: Manhattan.
  EXPECT_EQ(from.to({0, 0, 1}), 0);
  EXPECT_EQ(from.to({3, 4, 1}), 7);
  // Up one and over one: a diagonal around a base cell... but the base is at z = 0, below both
  // cells, so (0,0,1) -> (1,0,2) needs (1,0,1) or (0,0,2) occupied: two face steps.
  EXPECT_EQ(from.to({1, 0, 2}), 2);
  // Around the voxel at (5, 5, 1): (4, 5, 1) -> (5, 5, 2) is one diagonal step.
  const LatticeDistances beside(site, {4, 5, 1});
  EXPECT_EQ(beside.to({5, 5, 2}), 1);
  EXPECT_EQ(beside.to({5, 4, 1}), 1);  // round the voxel's vertical edge
  EXPECT_EQ(beside.to({6, 5, 1}), 2);  // past it: two diagonals
  EXPECT_EQ(beside.to({5, 5, 1}), 1);  // the voxel's own cell counts (it is empty at first)
  EXPECT_EQ(beside.to({99, 0, 1}), -1);
}

}  // namespace
}  // namespace voxplan::planning
