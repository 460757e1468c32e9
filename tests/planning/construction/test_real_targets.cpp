// Builds of targets voxelised from real meshes (CGAL's sample meshes, Debian's libcgal-demo): the
// shapes CAD users bring — cavities under the body, overhangs, thin parts — checked through the
// independent plan verifier.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/builds.hpp"
#include "voxplan/geometry/shape_analysis.hpp"
#include "voxplan/io/target.hpp"
#include "voxplan/planning/construction/construction.hpp"

namespace voxplan::planning {
namespace {

std::string cgal_mesh(const std::string& name) {
  return std::string(VOXPLAN_CGAL_DATA) + "/" + name;
}

// A y-up mesh stood on the base, `resolution` cells along its longest side, floating bits dropped.
Scenario voxelised(const std::string& mesh, double resolution) {
  io::MeshTargetOptions options;
  options.resolution = resolution;
  options.transform.rotate_degrees = {90, 0, 0};
  options.keep_grounded_only = true;
  return io::voxelize_mesh_file(cgal_mesh(mesh), options).scenario;
}

void expect_valid_build(const Scenario& s, std::size_t teams, const std::string& what) {
  ConstructionOptions options;
  options.teams = teams;
  testing::expect_valid_build(s, plan_construction(s, options), what);
}

// The bunny at resolution 20 (1,600 voxels) shuts 47 empty cells in under its body. With 8 teams a
// crane parked there while the last voxel around them was placed and could never get home ("team 2
// cannot get back to its endpoints"); at resolution 24, 16 teams did the same.
TEST(RealTargets, TheBunnysCavityShutsNoCraneIn) {
  if (!std::filesystem::exists(cgal_mesh("bunny00.off"))) GTEST_SKIP() << "no libcgal-demo";
  const Scenario bunny = voxelised("bunny00.off", 20);
  ASSERT_EQ(bunny.target.size(), 1600u);
  ASSERT_FALSE(geometry::enclosed_cells(bunny.target).empty());
  expect_valid_build(bunny, 8, "bunny at 20, 8 teams");
}

}  // namespace
}  // namespace voxplan::planning
