// Meshes in memory become targets exactly as files do (one code path), a y-up mesh stands on the
// base with --up y, and what the file readers refuse the in-memory path refuses too.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "voxplan/io/format_error.hpp"
#include "voxplan/io/target.hpp"

namespace voxplan::io {
namespace {

std::string cgal_mesh(const std::string& name) {
  return std::string(VOXPLAN_CGAL_DATA) + "/" + name;
}
bool have_cgal_data() { return std::filesystem::exists(cgal_mesh("bunny00.off")); }

MeshArrays arrays_of(const geometry::TriangleMesh& mesh) {
  MeshArrays a;
  a.vertices = mesh.vertices;
  for (const auto& t : mesh.triangles) a.faces.push_back({t[0], t[1], t[2]});
  return a;
}

// A unit cube with y up, standing on y = 0: [0, 2] x [0, 5] x [0, 3].
MeshArrays tall_box() {
  MeshArrays a;
  for (int i = 0; i < 8; ++i)
    a.vertices.push_back({(i & 1) ? 2.0 : 0.0, (i & 2) ? 5.0 : 0.0, (i & 4) ? 3.0 : 0.0});
  // Outward-oriented quads of the box, as a CAD program hands them over.
  a.faces = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  return a;
}

TEST(MeshTarget, AMeshInMemoryGivesTheTargetOfItsFile) {
  if (!have_cgal_data()) GTEST_SKIP() << "libcgal-demo is not installed";
  MeshTargetOptions options;
  options.resolution = 16;
  options.up = UpAxis::y;
  const MeshTarget from_file = voxelize_mesh_file(cgal_mesh("bunny00.off"), options);
  const MeshTarget from_memory =
      voxelize_mesh(arrays_of(read_mesh(cgal_mesh("bunny00.off")).mesh), "bunny", options);
  ASSERT_EQ(from_file.scenario.target.size(), from_memory.scenario.target.size());
  const auto a = from_file.scenario.target.cells(), b = from_memory.scenario.target.cells();
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));
  EXPECT_EQ(from_file.grid.pitch, from_memory.grid.pitch);
  EXPECT_EQ(from_file.grid.origin, from_memory.grid.origin);
  EXPECT_EQ(from_memory.scenario.name, "bunny");
}

TEST(MeshTarget, UpYStandsAYUpMeshOnTheBase) {
  MeshTargetOptions options;
  options.pitch = 1;
  options.up = UpAxis::y;
  const MeshTarget box = voxelize_mesh(tall_box(), "box", options);
  const auto bounds = box.scenario.target.bounding_box();
  EXPECT_EQ(bounds.max.z - bounds.min.z + 1, 5) << "the box's 5 units of y are its height";
  EXPECT_EQ(bounds.min.z, 1);
  EXPECT_EQ(box.scenario.target.size(), 2u * 5u * 3u);
  EXPECT_EQ(box.report.notes.size(), 1u) << "the quads were triangulated";
  options.up = UpAxis::z;
  const auto flat = voxelize_mesh(tall_box(), "box", options).scenario.target.bounding_box();
  EXPECT_EQ(flat.max.z - flat.min.z + 1, 3);

  if (!have_cgal_data()) return;
  // The bunny is y-up: with --up y its height in layers is its y extent in cells.
  MeshTargetOptions bunny;
  bunny.pitch = 0.01;
  bunny.up = UpAxis::y;
  const auto mesh = read_mesh(cgal_mesh("bunny00.off")).mesh;
  const auto extent = geometry::bounds_of(mesh);
  const auto upright = voxelize_mesh_file(cgal_mesh("bunny00.off"), bunny).scenario.target;
  const auto b = upright.bounding_box();
  EXPECT_NEAR(b.max.z - b.min.z + 1, (extent.max[1] - extent.min[1]) / 0.01, 1.0);
  EXPECT_NEAR(b.max.y - b.min.y + 1, (extent.max[2] - extent.min[2]) / 0.01, 1.0);
}

std::string error_of(MeshArrays mesh, bool repair = false) {
  MeshTargetOptions options;
  options.pitch = 1;
  options.read.repair = repair;
  try {
    voxelize_mesh(std::move(mesh), "cad-object", options);
  } catch (const FormatError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshTarget, InMemoryMeshesAreCheckedLikeFiles) {
  MeshArrays infinite = tall_box();
  infinite.vertices[3][1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of(infinite),
            "cad-object: vertex 3 has a coordinate that is not a finite number");
  MeshArrays nan = tall_box();
  nan.vertices[0][0] = std::nan("");
  EXPECT_NE(error_of(nan).find("not a finite number"), std::string::npos);
  MeshArrays open = tall_box();
  open.faces.pop_back();
  EXPECT_NE(error_of(open).find("cad-object: not closed: 4 border edges"), std::string::npos);
  MeshArrays dangling = tall_box();
  dangling.faces[0][1] = 99;
  EXPECT_NE(error_of(dangling).find("vertex 99, which does not exist"), std::string::npos);
  MeshArrays sliver = tall_box();
  sliver.faces.push_back({0, 1});
  EXPECT_NE(error_of(sliver).find("fewer than three vertices"), std::string::npos);
  EXPECT_NE(error_of(MeshArrays{}).find("empty mesh"), std::string::npos);
  MeshArrays inside_out = tall_box();
  for (auto& f : inside_out.faces) std::reverse(f.begin(), f.end());
  EXPECT_EQ(error_of(inside_out, true), "") << "repair orients it to bound a volume";
}

}  // namespace
}  // namespace voxplan::io
