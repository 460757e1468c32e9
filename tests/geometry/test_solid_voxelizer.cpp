#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "support/meshes.hpp"
#include "voxplan/geometry/solid_voxelizer.hpp"

namespace voxplan::geometry {
namespace {

using testing::add_box;

std::vector<Cell> sorted(std::vector<Cell> cells) {
  std::sort(cells.begin(), cells.end());
  return cells;
}

// Cells (i, j, k) of the unit grid at the origin whose centre satisfies `inside`, in a search box.
template <class Predicate>
std::vector<Cell> cells_where(int lo, int hi, Predicate inside) {
  std::vector<Cell> cells;
  for (int k = lo; k <= hi; ++k)
    for (int j = lo; j <= hi; ++j)
      for (int i = lo; i <= hi; ++i)
        if (inside(i + 0.5, j + 0.5, k + 0.5)) cells.push_back({i, j, k});
  return cells;
}

bool in_box(double x, double y, double z, std::array<double, 3> lo, std::array<double, 3> hi) {
  return x >= lo[0] && x <= hi[0] && y >= lo[1] && y <= hi[1] && z >= lo[2] && z <= hi[2];
}
bool in_open_box(double x, double y, double z, std::array<double, 3> lo, std::array<double, 3> hi) {
  return x > lo[0] && x < hi[0] && y > lo[1] && y < hi[1] && z > lo[2] && z < hi[2];
}

const VoxelGrid kUnit{1.0, {0.0, 0.0, 0.0}};

TEST(SolidVoxelizer, CubeWithFacesBetweenCentres) {
  const auto cells = voxelize_solid(testing::box({0, 0, 0}, {4, 3, 2}), kUnit);
  EXPECT_EQ(sorted(cells), sorted(cells_where(-2, 6, [](double x, double y, double z) {
              return in_box(x, y, z, {0, 0, 0}, {4, 3, 2});
            })));
  EXPECT_EQ(cells.size(), 24u);
}

TEST(SolidVoxelizer, CubeWhoseFacesEdgesAndVerticesLieOnCentrePlanes) {
  // Faces on the planes x, y, z = 0.5 and 3.5: every boundary centre is in (closed solid).
  const auto cells = voxelize_solid(testing::box({0.5, 0.5, 0.5}, {3.5, 3.5, 3.5}), kUnit);
  EXPECT_EQ(cells.size(), 64u);
  EXPECT_EQ(sorted(cells), sorted(cells_where(-2, 6, [](double x, double y, double z) {
              return in_box(x, y, z, {0.5, 0.5, 0.5}, {3.5, 3.5, 3.5});
            })));
}

TEST(SolidVoxelizer, SealedCavityStaysEmptyButItsBoundaryIsSolid) {
  testing::TriangleMesh m = testing::box({0, 0, 0}, {6, 6, 6});
  add_box(m, {1.5, 1.5, 1.5}, {4.5, 4.5, 4.5}, /*inward=*/true);
  const auto expected = cells_where(-2, 8, [](double x, double y, double z) {
    return in_box(x, y, z, {0, 0, 0}, {6, 6, 6}) &&
           !in_open_box(x, y, z, {1.5, 1.5, 1.5}, {4.5, 4.5, 4.5});
  });
  EXPECT_EQ(sorted(voxelize_solid(m, kUnit)), sorted(expected));
}

TEST(SolidVoxelizer, NestedShellsFollowTheParityRule) {
  testing::TriangleMesh m = testing::box({0, 0, 0}, {9, 9, 9});
  add_box(m, {2, 2, 2}, {7, 7, 7}, true);
  add_box(m, {3.5, 3.5, 3.5}, {5.5, 5.5, 5.5});  // an island inside the cavity
  const auto expected = cells_where(-2, 11, [](double x, double y, double z) {
    return (in_box(x, y, z, {0, 0, 0}, {9, 9, 9}) && !in_open_box(x, y, z, {2, 2, 2}, {7, 7, 7})) ||
           in_box(x, y, z, {3.5, 3.5, 3.5}, {5.5, 5.5, 5.5});
  });
  EXPECT_EQ(sorted(voxelize_solid(m, kUnit)), sorted(expected));
}

TEST(SolidVoxelizer, OrientationDoesNotMatter) {
  testing::TriangleMesh inward;
  add_box(inward, {0, 0, 0}, {3, 3, 3}, true);
  EXPECT_EQ(sorted(voxelize_solid(inward, kUnit)),
            sorted(voxelize_solid(testing::box({0, 0, 0}, {3, 3, 3}), kUnit)));
}

TEST(SolidVoxelizer, OctahedronWithVerticesAndEdgesOnRays) {
  // Vertices at centres, edges along centre lines: |x - 4.5| + |y - 4.5| + |z - 4.5| <= 3.
  const auto cells = voxelize_solid(testing::octahedron({4.5, 4.5, 4.5}, 3), kUnit);
  EXPECT_EQ(sorted(cells), sorted(cells_where(-1, 10, [](double x, double y, double z) {
              return std::abs(x - 4.5) + std::abs(y - 4.5) + std::abs(z - 4.5) <= 3;
            })));
}

TEST(SolidVoxelizer, AgreesWithTheExactReferenceOnCurvedAndRotatedShapes) {
  std::vector<std::pair<const char*, testing::TriangleMesh>> shapes;
  shapes.emplace_back("sphere", testing::sphere({0.3, -0.2, 0.1}, 5.0, 12));
  shapes.emplace_back("torus", testing::torus({0.0, 0.0, 0.0}, 5.0, 2.0, 12));
  shapes.emplace_back("octahedron", testing::octahedron({0.0, 0.0, 0.0}, 6.0));
  std::mt19937_64 rng(5);
  for (auto& [name, mesh] : shapes) {
    for (int trial = 0; trial < 3; ++trial) {
      VoxelGrid grid = grid_for_resolution(mesh, 10 + 5 * trial);
      if (trial == 2)
        grid.origin = {-0.5, -0.5, -0.5};  // centres through vertices of the octahedron
      const auto ours = sorted(voxelize_solid(mesh, grid));
      const auto reference = sorted(voxelize_solid_reference(mesh, grid));
      EXPECT_EQ(ours, reference) << name << " trial " << trial << ": " << ours.size() << " vs "
                                 << reference.size();
      EXPECT_FALSE(ours.empty());
    }
  }
}

TEST(SolidVoxelizer, RefusesAnOpenMesh) {
  testing::TriangleMesh m = testing::box({0, 0, 0}, {3, 3, 3});
  m.triangles.erase(m.triangles.begin() + 2,
                    m.triangles.begin() + 4);  // the top face: the box is open
  // Some column sees one crossing only.
  bool refused = false;
  try {
    voxelize_solid(m, {1.0, {0.25, 0.25, 0.25}});
  } catch (const NotASolid&) {
    refused = true;
  }
  EXPECT_TRUE(refused);
}

}  // namespace
}  // namespace voxplan::geometry
