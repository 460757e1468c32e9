// Voxels as meshes: the surface written as OBJ, PLY or STL is a closed solid that voxelises back to
// the very voxels (on the grid they came from, in its units, y-up turned back); groups become OBJ
// materials and PLY colours; voxel files carry the colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "support/configurations.hpp"
#include "voxplan/io/target.hpp"
#include "voxplan/io/voxel_formats.hpp"
#include "voxplan/io/voxel_mesh.hpp"

namespace voxplan::io {
namespace {

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "voxplan_voxel_mesh_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name;
}

// A block with a smaller block on top and one overhanging: face contacts only, so the surface of
// the union of cubes is a manifold solid.
geometry::Configuration stepped() {
  auto cells = voxplan::testing::box(0, 0, 1, 4, 3, 2);
  for (const auto& c : voxplan::testing::box(1, 0, 3, 2, 2, 2)) cells.push_back(c);
  cells.push_back({4, 1, 2});
  return geometry::Configuration(std::move(cells));
}

std::vector<geometry::Cell> sorted(std::span<const geometry::Cell> cells) {
  std::vector<geometry::Cell> out(cells.begin(), cells.end());
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  return out;
}

TEST(VoxelMesh, EveryFormatVoxelisesBackToTheVoxels) {
  const geometry::Configuration voxels = stepped();
  const VoxelGroups groups = voxel_groups(voxels, VoxelColouring::none, nullptr, nullptr);
  for (const char* ext : {".obj", ".ply", ".stl"}) {
    const std::string path = temp(std::string("stepped") + ext);
    {
      std::ofstream out(path, std::ios::binary);
      write_voxel_mesh(out, *voxel_mesh_format_for(path), voxels, groups, std::nullopt);
    }
    MeshTargetOptions options;
    options.pitch = 1;
    options.origin = {0.0, 0.0, 0.0};
    const MeshTarget back = voxelize_mesh_file(path, options);
    EXPECT_TRUE(back.report.repairs.empty()) << ext;
    EXPECT_EQ(sorted(back.scenario.target.cells()), sorted(voxels.cells())) << ext;
  }
}

TEST(VoxelMesh, MeshesAreInTheUnitsAndFrameOfTheirSource) {
  // Voxelise a y-up box mesh (pitch 0.5, origin shifted), write its voxels as STL, and voxelise
  // that STL again with the same grid: the same voxels.
  MeshArrays box;
  for (int i = 0; i < 8; ++i)
    box.vertices.push_back({(i & 1) ? 3.25 : 1.25, (i & 2) ? 2.5 : 0.0, (i & 4) ? -1.0 : -2.5});
  box.faces = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  MeshTargetOptions options;
  options.pitch = 0.5;
  options.up = UpAxis::y;
  const MeshTarget first = voxelize_mesh(box, "box", options);
  ASSERT_TRUE(first.scenario.grid && first.scenario.grid->y_up);
  const std::string path = temp("box.stl");
  {
    std::ofstream out(path, std::ios::binary);
    write_voxel_mesh(out, VoxelMeshFormat::stl, first.scenario.target,
                     voxel_groups(first.scenario.target, VoxelColouring::none, nullptr, nullptr),
                     first.scenario.grid);
  }
  const LoadedMesh stl = read_mesh(path);
  const auto bounds = geometry::bounds_of(stl.mesh);
  EXPECT_NEAR(bounds.min[0], 1.25, 1e-6);
  EXPECT_NEAR(bounds.max[1], 2.5, 1e-6) << "y is up again, as in the source";
  EXPECT_NEAR(bounds.min[2], -2.5, 1e-6);
  options.origin = first.grid.origin;
  const MeshTarget again = voxelize_mesh_file(path, options);
  EXPECT_EQ(sorted(again.scenario.target.cells()), sorted(first.scenario.target.cells()));
}

TEST(VoxelMesh, GroupsBecomeMaterialsAndColours) {
  const geometry::Configuration voxels = stepped();
  const graphs::BuildOrder order = graphs::compute_build_order(voxels);
  const VoxelGroups groups = voxel_groups(voxels, VoxelColouring::node, &order, nullptr);
  ASSERT_EQ(groups.group.size(), voxels.size());
  EXPECT_EQ(groups.colour.size(), boost::num_vertices(order.graph));
  std::ostringstream obj, mtl;
  write_voxel_mesh(obj, VoxelMeshFormat::obj, voxels, groups, std::nullopt, "stepped.mtl");
  write_voxel_mtl(mtl, groups);
  EXPECT_NE(obj.str().find("mtllib stepped.mtl"), std::string::npos);
  for (std::size_t g = 0; g < groups.colour.size(); ++g) {
    EXPECT_NE(obj.str().find("usemtl node_" + std::to_string(g)), std::string::npos);
    EXPECT_NE(mtl.str().find("newmtl node_" + std::to_string(g)), std::string::npos);
  }
  EXPECT_THROW(voxel_groups(voxels, VoxelColouring::team, nullptr, nullptr), std::invalid_argument);
}

TEST(VoxelMesh, VoxelFilesCarryTheColours) {
  const std::vector<geometry::Cell> cells{{0, 0, 1}, {1, 0, 1}, {1, 0, 2}};
  const std::vector<std::uint32_t> colours{0xff0000, 0x00ff00, 0xff0000};
  std::ostringstream goxel;
  write_goxel_text(goxel, cells, colours);
  EXPECT_NE(goxel.str().find("1 0 1 00ff00"), std::string::npos);
  EXPECT_EQ(parse_goxel_text(goxel.str(), "g.txt").size(), 3u);
  std::ostringstream vox;
  write_vox(vox, cells, colours, "v.vox");
  const std::string bytes = vox.str();
  EXPECT_NE(bytes.find("RGBA"), std::string::npos);
  EXPECT_EQ(parse_vox(bytes, "v.vox").size(), 3u);
  std::ostringstream plain;
  write_vox(plain, cells, "v.vox");
  EXPECT_EQ(plain.str().find("RGBA"), std::string::npos) << "no colours: as before";
}

}  // namespace
}  // namespace voxplan::io
