#include <gtest/gtest.h>

#include "common.hpp"
#include "voxplan/graphs/node_order.hpp"

namespace voxplan::graphs {

using geometry::Cell;
using geometry::Configuration;
namespace {

using testing::box;
using testing::join;
using testing::minus;

BuildOrder build(const std::vector<Cell>& cells, Configuration& configuration) {
  configuration = Configuration(cells);
  BuildOrder b = compute_build_order(configuration);
  test::expect_valid_build(configuration, b);
  return b;
}

TEST(NodeOrder, Fig3BuildsTheHangingLayersFromTheBeamDown) {
  Configuration c;
  const BuildOrder b = build(test::fig3_cells(), c);
  EXPECT_LT(test::position_of(c, b, {5, 0, 4}), test::position_of(c, b, {5, 0, 3}));
  EXPECT_LT(test::position_of(c, b, {5, 0, 3}), test::position_of(c, b, {5, 0, 2}));
}

TEST(NodeOrder, SealedHollowBox) {
  Configuration c;
  build(minus(box(0, 0, 1, 4, 4, 4), box(1, 1, 2, 2, 2, 2)), c);
}

TEST(NodeOrder, RingWithAThroughHole) {
  Configuration c;
  std::vector<Cell> cells = minus(box(0, 0, 3, 5, 5, 1), box(1, 1, 3, 3, 3, 1));
  cells = join(cells, box(0, 0, 1, 1, 1, 2));
  build(cells, c);
}

TEST(NodeOrder, ColumnHangingFromABeamIsBuiltTopDown) {
  Configuration c;
  std::vector<Cell> cells = join(box(0, 0, 1, 1, 1, 5), box(1, 0, 5, 4, 1, 1));  // post and beam
  cells = join(cells, box(4, 0, 2, 1, 1, 3));                                    // the column
  const BuildOrder b = build(cells, c);
  for (int z = 2; z < 5; ++z) {
    EXPECT_LT(test::position_of(c, b, {4, 0, z + 1}), test::position_of(c, b, {4, 0, z}));
  }
}

TEST(NodeOrder, MushroomCapGrowsFromItsStem) {
  Configuration c;
  const std::vector<Cell> cells = join({{2, 2, 1}, {2, 2, 2}}, box(0, 0, 3, 5, 5, 1));
  const BuildOrder b = build(cells, c);
  const std::size_t centre = test::position_of(c, b, {2, 2, 3});
  for (const Cell& cap : box(0, 0, 3, 5, 5, 1)) EXPECT_LE(centre, test::position_of(c, b, cap));
}

TEST(NodeOrder, ALayerIsSeededAtABracedVoxelRatherThanOnAPedestal) {
  // A row at z = 3 held by a one-voxel pedestal at x = 0 (its holding cell (0, 0, 2) has no
  // neighbour in its layer) and by a braced pair at x = 2, 3: the row starts at x = 2, though
  // x = 0 is lower in (y, x), and grows from there.
  Configuration c;
  std::vector<Cell> cells = box(0, 0, 3, 4, 1, 1);
  cells = join(cells, {{0, 0, 1}, {0, 0, 2}});
  cells = join(cells, box(2, 0, 1, 2, 1, 2));
  const BuildOrder b = build(cells, c);
  const std::size_t seed = test::position_of(c, b, {2, 0, 3});
  for (const Cell& row : box(0, 0, 3, 4, 1, 1)) EXPECT_LE(seed, test::position_of(c, b, row));
  EXPECT_LT(test::position_of(c, b, {1, 0, 3}), test::position_of(c, b, {0, 0, 3}));
  // With no braced holder, the lowest held voxel seeds the layer, as before.
  Configuration alone;
  const BuildOrder pedestal = build(join(box(0, 0, 3, 3, 1, 1), {{0, 0, 1}, {0, 0, 2}}), alone);
  EXPECT_LT(test::position_of(alone, pedestal, {0, 0, 3}),
            test::position_of(alone, pedestal, {1, 0, 3}));
}

// The BFS rounds a slice's order takes: the largest in-layer distance from the slice's first voxel
// in the order (its seed) to any other voxel of the same layer.
int rounds_of_layer(const Configuration& c, const BuildOrder& b, int z) {
  const Cell* seed = nullptr;
  int rounds = 0;
  for (const geometry::VoxelId v : b.order) {
    const Cell& cell = c.cell(v);
    if (cell.z != z) continue;
    if (!seed) seed = &c.cell(v);
    rounds = std::max(rounds, std::abs(cell.x - seed->x) + std::abs(cell.y - seed->y));
  }
  return rounds;
}

TEST(NodeOrder, CentralSeedStartsAtTheSlicesCentre) {
  // A 20 x 20 slab two layers high: the first seed is the corner (0, 0), the central one the
  // first of the four centre cells; the BFS from it takes 20 rounds, not 38.
  const Configuration c(box(0, 0, 1, 20, 20, 2));
  const BuildOrder first = compute_build_order(c, {.seed = SliceSeed::first});
  const BuildOrder central = compute_build_order(c, {.seed = SliceSeed::central});
  test::expect_valid_build(c, central);
  EXPECT_EQ(c.cell(first.order.front()), (Cell{0, 0, 1}));
  EXPECT_EQ(c.cell(central.order.front()), (Cell{9, 9, 1}));
  for (const int z : {1, 2}) {
    EXPECT_EQ(rounds_of_layer(c, first, z), 38);
    EXPECT_EQ(rounds_of_layer(c, central, z), 20);
  }
  // automatic: central from kCentralSeedVoxels voxels a slice on (20 x 20 = 400), first below.
  static_assert(kCentralSeedVoxels == 400);
  EXPECT_EQ(compute_build_order(c).order, central.order);
  const Configuration smaller(box(0, 0, 1, 19, 20, 1));
  EXPECT_EQ(smaller.cell(compute_build_order(smaller).order.front()), (Cell{0, 0, 1}));
}

TEST(NodeOrder, CentralSeedOfARingLiesOnTheRingAwayFromItsCorners) {
  // A 21 x 21 ring around an 11 x 11 hole: the centre is no voxel, so the seed is the ring's
  // voxel nearest all four extremes, the middle of a side, and the order is valid.
  const std::vector<Cell> ring = minus(box(0, 0, 1, 21, 21, 1), box(5, 5, 1, 11, 11, 1));
  Configuration c(ring);
  const BuildOrder b = compute_build_order(c, {.seed = SliceSeed::central});
  test::expect_valid_build(c, b);
  const Cell seed = c.cell(b.order.front());
  const bool mid_side = (seed.x == 10 && (seed.y <= 4 || seed.y >= 16)) ||
                        (seed.y == 10 && (seed.x <= 4 || seed.x >= 16));
  EXPECT_TRUE(mid_side) << seed.x << " " << seed.y;
  EXPECT_LT(rounds_of_layer(c, b, 1),
            rounds_of_layer(c, compute_build_order(c, {.seed = SliceSeed::first}), 1));
}

TEST(NodeOrder, SliceSeedNamesRoundTrip) {
  for (const SliceSeed seed : kSliceSeeds) EXPECT_EQ(slice_seed_named(to_string(seed)), seed);
  EXPECT_EQ(slice_seed_named("centre"), std::nullopt);
}

TEST(NodeOrder, RepairsARowThatTheBfsReachesFromBothEnds) {
  // A ring layer held by one post under the middle of its front side: the BFS from the post
  // reaches the back side from both ends, and (2, 2, 2) would close a unit-wide gap.
  Configuration c;
  std::vector<Cell> cells = minus(box(0, 0, 2, 5, 3, 1), box(1, 1, 2, 3, 1, 1));
  cells.push_back({2, 0, 1});
  build(cells, c);
}

TEST(NodeOrder, AccountsForBuiltNeighboursOutsideTheNode) {
  // A slab on two posts and a third post that ends just below it: the slab is built after all three
  // posts, and must be seeded on a voxel touching them, never sandwiching anything.
  Configuration c;
  std::vector<Cell> cells = join(box(0, 0, 1, 1, 1, 3), box(4, 0, 1, 1, 1, 3));
  cells = join(cells, box(2, 0, 1, 1, 1, 3));
  cells = join(cells, box(0, 0, 4, 5, 1, 1));
  build(cells, c);
}

TEST(NodeOrder, RefusesAVoxelSandwichedBetweenBuiltSlices) {
  // Force a slice to have built slices both below and above it (which Lemma 1 rules out for G_C):
  // the guard names the voxel instead of producing an invalid order.
  const Configuration c(box(0, 0, 1, 1, 1, 3));
  SliceGraph s = build_slice_graph(c);
  const SliceId middle = s.slice_of[c.find({0, 0, 2})], top = s.slice_of[c.find({0, 0, 3})];
  boost::remove_edge(middle, top, s.graph);
  boost::add_edge(top, middle, s.graph);
  const SliceId bottom = s.slice_of[c.find({0, 0, 1})];
  boost::add_edge(bottom, top, s.graph);  // keep the top reachable
  std::vector<NodeId> node_of_slice;
  DependencyGraph g = contract_pillars(s, node_of_slice);
  try {
    order_node_voxels(c, s, g);
    FAIL() << "no exception";
  } catch (const UnbuildableConfiguration& e) {
    ASSERT_EQ(e.offending().size(), 1u);
    EXPECT_EQ(e.offending()[0], (Cell{0, 0, 2}));
    EXPECT_NE(std::string(e.what()).find("(0, 0, 2)"), std::string::npos);
  }
}

TEST(NodeOrder, FloatingVoxelsAreNamed) {
  try {
    compute_build_order(Configuration({{0, 0, 1}, {3, 3, 3}, {3, 4, 3}}));
    FAIL() << "no exception";
  } catch (const UnbuildableConfiguration& e) {
    EXPECT_EQ(e.offending().size(), 2u);
    // The count is of the voxels named (it read 0 when the cells were moved first).
    EXPECT_NE(std::string(e.what()).find("2 voxels in 1 parts are not connected to the base"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(3, 3, 3)"), std::string::npos);
  }
}

TEST(NodeOrder, EmptyConfigurationHasAnEmptyOrder) {
  const BuildOrder b = compute_build_order(Configuration());
  EXPECT_TRUE(b.order.empty());
  EXPECT_EQ(boost::num_vertices(b.graph), 0u);
}

}  // namespace
}  // namespace voxplan::graphs
