#include <gtest/gtest.h>

#include "support/configurations.hpp"
#include "voxplan/geometry/connectivity.hpp"

namespace voxplan::geometry {
namespace {

TEST(GroundedConnectivity, EverythingOnTheBaseIsGrounded) {
  // Two separate pillars are both grounded: the base connects them.
  const Configuration c(
      testing::join(testing::box(0, 0, 1, 1, 1, 3), testing::box(5, 5, 1, 1, 1, 2)));
  EXPECT_TRUE(analyse_grounded_connectivity(c).is_grounded());
}

TEST(GroundedConnectivity, FindsFloatingPartsAndCountsThem) {
  std::vector<Cell> cells = testing::box(0, 0, 1, 1, 1, 2);
  cells.push_back({0, 0, 4});  // floating part 1
  cells.push_back({3, 3, 5});  // floating part 2 ...
  cells.push_back({3, 4, 5});  // ... two voxels
  cells.push_back({1, 1, 3});  // touches (0,0,2) only along an edge: floating
  const GroundedConnectivity g = analyse_grounded_connectivity(Configuration(cells));
  EXPECT_FALSE(g.is_grounded());
  EXPECT_EQ(g.floating_components, 3u);
  ASSERT_EQ(g.floating.size(), 4u);
}

}  // namespace
}  // namespace voxplan::geometry
