#include <gtest/gtest.h>

#include "support/meshes.hpp"
#include "voxplan/geometry/mesh_transform.hpp"
#include "voxplan/geometry/solid_voxelizer.hpp"

namespace voxplan::geometry {
namespace {

TEST(MeshTransform, ScalesThenRotatesThenTranslates) {
  TriangleMesh m;
  m.vertices = {{1, 0, 0}};
  transform_mesh(m, {2.0, {0, 0, 90}, {10, 20, 30}});
  EXPECT_NEAR(m.vertices[0][0], 10.0, 1e-12);
  EXPECT_NEAR(m.vertices[0][1], 22.0, 1e-12);
  EXPECT_NEAR(m.vertices[0][2], 30.0, 1e-12);
  m.vertices = {{0, 1, 0}};
  transform_mesh(m, {1.0, {90, 0, 0}, {0, 0, 0}});  // about x: y -> z
  EXPECT_NEAR(m.vertices[0][2], 1.0, 1e-12);
}

TEST(MeshTransform, VoxelisesTheTransformedSolid) {
  TriangleMesh m = testing::box({0, 0, 0}, {2, 1, 1});
  transform_mesh(m, {2.0, {0, 0, 0}, {0.25, 0.25, 0.25}});  // the box [0.25, 4.25] x [0.25, 2.25]^2
  EXPECT_EQ(voxelize_solid(m, {1.0, {0, 0, 0}}).size(), 4u * 2u * 2u);
  EXPECT_THROW(transform_mesh(m, {0.0, {}, {}}), std::invalid_argument);
}

}  // namespace
}  // namespace voxplan::geometry
