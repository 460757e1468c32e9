#include <gtest/gtest.h>

#include "support/configurations.hpp"
#include "voxplan/geometry/configuration.hpp"

namespace voxplan::geometry {
namespace {

TEST(Configuration, NeighbourTableMatchesCellLookups) {
  std::mt19937_64 rng(3);
  const Configuration c(testing::random_grounded_cells(rng, 200, 8));
  for (VoxelId v = 0; v < c.size(); ++v) {
    for (Direction d : kDirections) {
      const VoxelId w = c.neighbour(v, d);
      EXPECT_EQ(w, c.find(neighbour(c.cell(v), d)));
      if (w != kNoVoxel) {
        EXPECT_EQ(c.neighbour(w, opposite(d)), v);
      }
    }
  }
}

TEST(Configuration, AcceptsNegativeXAndY) {
  const Configuration c({{-3, -7, 1}, {-2, -7, 1}, {-2, -7, 2}});
  EXPECT_EQ(c.size(), 3u);
  EXPECT_EQ(c.neighbour(0, Direction::plus_x), 1u);
  EXPECT_EQ(c.neighbour(1, Direction::plus_z), 2u);
  EXPECT_TRUE(c.is_solid_beside(0, Direction::minus_z));  // the base
  EXPECT_FALSE(c.is_solid_beside(2, Direction::minus_x));
  const BoundingBox box = c.bounding_box();
  EXPECT_EQ(box.min, (Cell{-3, -7, 1}));
  EXPECT_EQ(box.max, (Cell{-2, -7, 2}));
}

TEST(Configuration, RejectsDuplicatesNamingTheCell) {
  try {
    Configuration c({{0, 0, 1}, {1, 0, 1}, {0, 0, 1}});
    FAIL() << "no exception";
  } catch (const InvalidConfiguration& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate voxel (0, 0, 1)"), std::string::npos)
        << e.what();
  }
}

TEST(Configuration, RejectsVoxelsBelowTheFirstLayer) {
  EXPECT_THROW(Configuration({{0, 0, 0}}), InvalidConfiguration);
  EXPECT_THROW(Configuration({{0, 0, 1}, {0, 0, -4}}), InvalidConfiguration);
}

TEST(Configuration, RejectsCellsBeyondTheCoordinateLimit) {
  EXPECT_THROW(Configuration({{kMaxCoordinate + 1, 0, 1}}), InvalidConfiguration);
  const Configuration edge({{kMaxCoordinate, 0, 1}});
  EXPECT_EQ(edge.neighbour(0, Direction::plus_x), kNoVoxel);
}

}  // namespace
}  // namespace voxplan::geometry

namespace voxplan::geometry {
namespace {

TEST(Configuration, SparseConfigurationsUseTheHashedIndexWithTheSameAnswers) {
  const Configuration sparse({{0, 0, 1}, {1000, -1000, 1}, {1000, -1000, 2}, {1001, -1000, 2}});
  EXPECT_EQ(sparse.find({1000, -1000, 2}), 2u);
  EXPECT_EQ(sparse.find({1000, -1000, 3}), kNoVoxel);
  EXPECT_EQ(sparse.neighbour(1, Direction::plus_z), 2u);
  EXPECT_EQ(sparse.neighbour(2, Direction::plus_x), 3u);
  EXPECT_EQ(sparse.neighbour(0, Direction::plus_x), kNoVoxel);
  EXPECT_THROW(Configuration({{0, 0, 1}, {5000, 0, 1}, {0, 0, 1}}), InvalidConfiguration);
}

}  // namespace
}  // namespace voxplan::geometry
