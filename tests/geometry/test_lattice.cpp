#include <gtest/gtest.h>

#include <set>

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

}  // namespace
}  // namespace voxplan::geometry
