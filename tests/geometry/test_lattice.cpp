#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "voxplan/geometry/lattice.hpp"

namespace voxplan::geometry {
namespace {

TEST(Lattice, DirectionsPairUpWithTheirOpposites) {
  for (Direction d : kDirections) {
    EXPECT_EQ(opposite(opposite(d)), d);
    EXPECT_NE(opposite(d), d);
    EXPECT_EQ(axis_of(opposite(d)), axis_of(d));
    EXPECT_NE(is_positive(opposite(d)), is_positive(d));
    EXPECT_EQ(offset(d) + offset(opposite(d)), (Cell{0, 0, 0}));
    EXPECT_EQ(direction(axis_of(d), is_positive(d)), d);
    EXPECT_EQ(coordinate(offset(d), axis_of(d)), is_positive(d) ? 1 : -1);
  }
}

TEST(Lattice, CellsOrderByZThenYThenX) {
  EXPECT_LT((Cell{5, 5, 1}), (Cell{0, 0, 2}));
  EXPECT_LT((Cell{5, 0, 1}), (Cell{0, 1, 1}));
  EXPECT_LT((Cell{-1, 0, 1}), (Cell{0, 0, 1}));
}

TEST(Lattice, PackIsInjectiveAtTheLimits) {
  std::set<std::uint64_t> keys;
  std::vector<int> values = {-kMaxCoordinate,    -kMaxCoordinate + 1, -1, 0, 1,
                             kMaxCoordinate - 1, kMaxCoordinate};
  for (int x : values)
    for (int y : values)
      for (int z : values) {
        const Cell c{x, y, z};
        ASSERT_TRUE(is_within_limits(c));
        EXPECT_TRUE(keys.insert(pack(c)).second) << to_string(c);
        EXPECT_NE(pack(c), ~std::uint64_t{0});
      }
  EXPECT_FALSE(is_within_limits(Cell{kMaxCoordinate + 1, 0, 1}));
  EXPECT_FALSE(is_within_limits(Cell{0, -kMaxCoordinate - 1, 1}));
}

TEST(Lattice, FacesKnowTheCellOutside) {
  const Face f{{1, 2, 3}, Direction::minus_y};
  EXPECT_EQ(f.outside(), (Cell{1, 1, 3}));
  EXPECT_EQ(to_string(Direction::minus_y), "-y");
  EXPECT_EQ(to_string(Cell{-1, 2, 3}), "(-1, 2, 3)");
}

// A box numbers its cells 0 .. size() - 1, each once, x fastest, and contains exactly the cells
// between its corners; the default box and one with its corners crossed contain none.
TEST(CellBox, NumbersItsCellsOnceEachAndContainsNothingElse) {
  const CellBox box({-2, 1, 0}, {1, 3, 4});
  ASSERT_EQ(box.size(), 4u * 3u * 5u);
  std::vector<int> seen(box.size(), 0);
  for (int z = -1; z <= 5; ++z)
    for (int y = 0; y <= 4; ++y)
      for (int x = -3; x <= 2; ++x) {
        const Cell c{x, y, z};
        const bool inside = x >= -2 && x <= 1 && y >= 1 && y <= 3 && z >= 0 && z <= 4;
        ASSERT_EQ(box.contains(c), inside) << to_string(c);
        if (inside) ++seen.at(box.index(c));
      }
  for (const int n : seen) EXPECT_EQ(n, 1);
  EXPECT_EQ(box.index({-2, 1, 0}), 0u);
  EXPECT_EQ(box.index({-1, 1, 0}), 1u);  // x fastest
  EXPECT_EQ(box.index({-2, 2, 0}), 4u);
  EXPECT_EQ(box.index({1, 3, 4}), box.size() - 1);
  EXPECT_EQ(CellBox().size(), 0u);
  EXPECT_FALSE(CellBox().contains({0, 0, 0}));
  const CellBox crossed({0, 0, 0}, {-1, 5, 5});
  EXPECT_EQ(crossed.size(), 0u);
  EXPECT_FALSE(crossed.contains({0, 0, 0}));
}

}  // namespace
}  // namespace voxplan::geometry
