#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "support/configurations.hpp"
#include "voxplan/geometry/shape_analysis.hpp"

namespace voxplan::geometry {
namespace {

using testing::box;
using testing::join;
using testing::minus;

ShapeAnalysis analyse(const std::vector<Cell>& cells) {
  return analyse_shape(Configuration(cells));
}

struct BruteForceCavities {
  std::size_t cavities = 0;
  std::vector<Cell> cells;  // sorted
};

// Reference: flood the empty space of the bounding box grown by one (z from 1 up), 26- or
// 6-connected, from its boundary; the empty cells and components the flood does not reach.
BruteForceCavities brute_force_cavities(
    const std::vector<Cell>& cells,
    EmptyConnectivity connectivity = EmptyConnectivity::faces_edges_corners) {
  const std::set<Cell> solid(cells.begin(), cells.end());
  Cell lo = cells[0], hi = cells[0];
  for (const Cell& c : cells) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
  lo = {lo.x - 1, lo.y - 1, 1};
  hi = {hi.x + 1, hi.y + 1, hi.z + 1};
  auto inside = [&](const Cell& c) {
    return c.x >= lo.x && c.y >= lo.y && c.z >= lo.z && c.x <= hi.x && c.y <= hi.y && c.z <= hi.z;
  };
  std::set<Cell> seen;
  auto flood = [&](Cell start) {
    std::vector<Cell> stack{start};
    seen.insert(start);
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            if (connectivity == EmptyConnectivity::faces &&
                std::abs(dx) + std::abs(dy) + std::abs(dz) != 1)
              continue;
            const Cell n{c.x + dx, c.y + dy, c.z + dz};
            if (inside(n) && !solid.count(n) && seen.insert(n).second) stack.push_back(n);
          }
    }
  };
  flood(hi);  // a corner of the grown box is always empty and outside
  const std::set<Cell> outside = seen;
  BruteForceCavities result;
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const Cell c{x, y, z};
        if (solid.count(c) || outside.count(c)) continue;
        result.cells.push_back(c);
        if (seen.count(c)) continue;
        flood(c);
        ++result.cavities;
      }
  std::sort(result.cells.begin(), result.cells.end());
  return result;
}

TEST(ShapeAnalysis, SolidBlockHasNoHoles) {
  const ShapeAnalysis s = analyse(box(0, 0, 1, 4, 3, 2));
  EXPECT_EQ(s.sealed_cavities, 0u);
  EXPECT_EQ(s.through_holes, 0);
  EXPECT_TRUE(s.overhangs.empty());
}

TEST(ShapeAnalysis, SealedHollowBox) {
  const ShapeAnalysis s = analyse(minus(box(0, 0, 1, 3, 3, 3), {{1, 1, 2}}));
  EXPECT_EQ(s.sealed_cavities, 1u);
  EXPECT_EQ(s.cavity_cells, 1u);
  ASSERT_EQ(s.cavity_representatives.size(), 1u);
  EXPECT_EQ(s.cavity_representatives[0], (Cell{1, 1, 2}));
  EXPECT_EQ(s.through_holes, 0);
}

TEST(ShapeAnalysis, TheBaseSealsACavity) {
  // Walls and a lid standing on the base enclose (1, 1, 1).
  const ShapeAnalysis s = analyse(minus(box(0, 0, 1, 3, 3, 2), {{1, 1, 1}}));
  EXPECT_EQ(s.sealed_cavities, 1u);
  EXPECT_EQ(s.through_holes, 0);
  EXPECT_EQ(s.overhangs.size(), 1u);  // the lid's centre has nothing below it
}

TEST(ShapeAnalysis, APitIsNeitherCavityNorTunnel) {
  const ShapeAnalysis s = analyse(minus(box(0, 0, 1, 3, 3, 1), {{1, 1, 1}}));
  EXPECT_EQ(s.sealed_cavities, 0u);
  EXPECT_EQ(s.through_holes, 0);
}

TEST(ShapeAnalysis, ALeakThroughACornerUnsealsTheCavity) {
  // The cavity (1, 1, 2) touches the removed corner (0, 0, 1) only at a vertex: air passes.
  const ShapeAnalysis s = analyse(minus(box(0, 0, 1, 3, 3, 3), {{1, 1, 2}, {0, 0, 1}}));
  EXPECT_EQ(s.sealed_cavities, 0u);
  EXPECT_EQ(s.through_holes, 0);
}

TEST(ShapeAnalysis, RingOnAPostHasOneThroughHole) {
  std::vector<Cell> cells = minus(box(0, 0, 2, 3, 3, 1), {{1, 1, 2}});
  cells.push_back({0, 0, 1});
  const ShapeAnalysis s = analyse(cells);
  EXPECT_EQ(s.through_holes, 1);
  EXPECT_EQ(s.sealed_cavities, 0u);
  EXPECT_EQ(s.overhangs.size(), 7u);
}

TEST(ShapeAnalysis, ArchOnTheBaseHasOneThroughHole) {
  const std::vector<Cell> arch = {{0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {1, 0, 3},
                                  {2, 0, 3}, {2, 0, 2}, {2, 0, 1}};
  EXPECT_EQ(analyse(arch).through_holes, 1);
}

TEST(ShapeAnalysis, PipeHasOneThroughHoleAndTwoArchesHaveTwo) {
  // A pipe along x: 3x3 cross-section without its centre line.
  std::vector<Cell> pipe;
  for (const Cell& c : box(0, 0, 1, 5, 3, 3))
    if (!(c.y == 1 && c.z == 2)) pipe.push_back(c);
  EXPECT_EQ(analyse(pipe).through_holes, 1);
  EXPECT_EQ(analyse(pipe).sealed_cavities, 0u);
  const std::vector<Cell> two = minus(box(0, 0, 1, 5, 1, 2), {{1, 0, 1}, {3, 0, 1}});
  EXPECT_EQ(analyse(two).through_holes, 2);
}

TEST(ShapeAnalysis, MushroomCapOverhangs) {
  std::vector<Cell> cells = {{1, 1, 1}, {1, 1, 2}};
  const auto cap = box(0, 0, 3, 3, 3, 1);
  cells.insert(cells.end(), cap.begin(), cap.end());
  const ShapeAnalysis s = analyse(cells);
  EXPECT_EQ(s.overhangs.size(), 8u);
  EXPECT_EQ(s.through_holes, 0);
  EXPECT_EQ(s.sealed_cavities, 0u);
}

TEST(ShapeAnalysis, TwoCavities) {
  const ShapeAnalysis s = analyse(minus(box(0, 0, 1, 5, 3, 3), {{1, 1, 2}, {3, 1, 2}}));
  EXPECT_EQ(s.sealed_cavities, 2u);
  EXPECT_EQ(s.cavity_cells, 2u);
}

TEST(ShapeAnalysis, CavitiesAgreeWithABruteForceFloodOnRandomConfigurations) {
  std::mt19937_64 rng(11);
  int with_cavities = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto cells = testing::random_grounded_cells(rng, 20 + rng() % 120, 6);
    const BruteForceCavities expected = brute_force_cavities(cells);
    const ShapeAnalysis s = analyse(cells);
    EXPECT_EQ(s.sealed_cavities, expected.cavities) << "trial " << trial;
    EXPECT_EQ(s.cavity_cells, expected.cells.size()) << "trial " << trial;
    EXPECT_EQ(enclosed_cells(Configuration(cells), EmptyConnectivity::faces_edges_corners),
              expected.cells)
        << "trial " << trial;
    EXPECT_GE(s.through_holes, 0);
    with_cavities += expected.cavities > 0;
  }
  EXPECT_GT(with_cavities, 10);  // the sample does exercise cavities
}

TEST(EnclosedCells, ALeakThroughACornerLetsAirOutButNotARobot) {
  const Configuration leaky(minus(box(0, 0, 1, 3, 3, 3), {{1, 1, 2}, {0, 0, 1}}));
  EXPECT_TRUE(enclosed_cells(leaky, EmptyConnectivity::faces_edges_corners).empty());
  EXPECT_EQ(enclosed_cells(leaky), (std::vector<Cell>{{1, 1, 2}}));
}

TEST(EnclosedCells, UnderAnArchOnTheBaseNothingIsEnclosed) {
  const std::vector<Cell> arch = {{0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {1, 0, 3},
                                  {2, 0, 3}, {2, 0, 2}, {2, 0, 1}};
  EXPECT_TRUE(enclosed_cells(Configuration(arch)).empty());
}

TEST(EnclosedCells, AgreeWithAFaceConnectedBruteForceFloodOnRandomConfigurations) {
  std::mt19937_64 rng(12);
  int with_cavities = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto cells = testing::random_grounded_cells(rng, 20 + rng() % 120, 6);
    const BruteForceCavities expected = brute_force_cavities(cells, EmptyConnectivity::faces);
    EXPECT_EQ(enclosed_cells(Configuration(cells)), expected.cells) << "trial " << trial;
    with_cavities += expected.cavities > 0;
  }
  EXPECT_GT(with_cavities, 10);
}

}  // namespace
}  // namespace voxplan::geometry
