// Mesh reading and validation: every format, every refusal, the repairs, and real CGAL meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "support/meshes.hpp"
#include "voxplan/geometry/solid_voxelizer.hpp"
#include "voxplan/io/mesh_io.hpp"

namespace voxplan::io {
namespace {

using geometry::TriangleMesh;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "voxplan_mesh_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name;
}

std::string write_off(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << m.vertices.size() << " " << m.triangles.size() << " 0\n";
  for (const auto& v : m.vertices) out << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& t : m.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return path;
}

std::string write_obj(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path);
  out.precision(17);
  for (const auto& v : m.vertices) out << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& t : m.triangles)
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return path;
}

std::string write_ply(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path);
  out.precision(17);
  out << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
      << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) out << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& t : m.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return path;
}

std::string write_stl_ascii(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path);
  out.precision(17);
  out << "solid test\n";
  for (const auto& t : m.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (const auto i : t)
      out << "vertex " << m.vertices[i][0] << " " << m.vertices[i][1] << " " << m.vertices[i][2]
          << "\n";
    out << "endloop\nendfacet\n";
  }
  out << "endsolid test\n";
  return path;
}

std::string write_stl_binary(const TriangleMesh& m, const std::string& name) {
  const std::string path = temp(name);
  std::ofstream out(path, std::ios::binary);
  char header[80] = "binary stl written by the voxplan tests";
  out.write(header, 80);
  const auto count = static_cast<std::uint32_t>(m.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : m.triangles) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        values[3 + 3 * k + a] = static_cast<float>(
            m.vertices[t[static_cast<std::size_t>(k)]][static_cast<std::size_t>(a)]);
    out.write(reinterpret_cast<const char*>(values), sizeof values);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  return path;
}

std::string error_of(const std::string& path, bool repair = false) {
  try {
    read_mesh(path, {repair});
  } catch (const FormatError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

std::vector<geometry::Cell> sorted(std::vector<geometry::Cell> cells) {
  std::sort(cells.begin(), cells.end());
  return cells;
}

// A box of integer coordinates (exact in float too, for binary STL).
const TriangleMesh kBox = testing::box({0, 0, 0}, {4, 3, 2});

TEST(MeshIo, ReadsEveryFormatToTheSameSolid) {
  const geometry::VoxelGrid grid{0.5, {0, 0, 0}};
  const auto expected = sorted(geometry::voxelize_solid(kBox, grid));
  for (const std::string& path :
       {write_off(kBox, "b.off"), write_obj(kBox, "b.obj"), write_ply(kBox, "b.ply"),
        write_stl_ascii(kBox, "a.stl"), write_stl_binary(kBox, "b.stl")}) {
    const LoadedMesh loaded = read_mesh(path);
    EXPECT_EQ(loaded.mesh.triangles.size(), 12u) << path;
    EXPECT_EQ(loaded.mesh.vertices.size(), 8u) << path;  // STL corners merged
    EXPECT_EQ(sorted(geometry::voxelize_solid(loaded.mesh, grid)), expected) << path;
  }
}

TEST(MeshIo, TriangulatesPolygonFaces) {
  const std::string path = temp("quads.off");
  std::ofstream(path) << "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                         "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  const LoadedMesh loaded = read_mesh(path);
  EXPECT_EQ(loaded.mesh.triangles.size(), 12u);
  ASSERT_EQ(loaded.report.notes.size(), 1u);
  EXPECT_NE(loaded.report.notes[0].find("triangulated 6 polygonal faces"), std::string::npos);
}

// OFF is read by voxplan's own reader (docs/formats.md): the keyword's variants give the same
// geometry, what follows the coordinates or the indices (normals, colours, texture coordinates) is
// ignored, comments and blank lines may come between items, and a file that asks the reader for
// what it does not hold is refused by name.
TEST(MeshIo, ReadsTheOffVariantsToTheSameSolidAndRefusesWhatTheyDoNotHold) {
  const geometry::VoxelGrid grid{0.5, {0, 0, 0}};
  const auto expected = sorted(geometry::voxelize_solid(kBox, grid));
  // The box with every vertex line given `before` and `after` its coordinates' line and w, and
  // every face line `tail`.
  auto variant = [&](const std::string& name, const std::string& header, double w,
                     const std::string& vertex_tail, const std::string& face_tail) {
    const std::string path = temp(name);
    std::ofstream out(path);
    out << "# a comment\n"
        << header << "\n\n"
        << kBox.vertices.size() << " " << kBox.triangles.size() << " 18\n";
    for (const auto& v : kBox.vertices) {
      out << v[0] * w << " " << v[1] * w << " " << v[2] * w;
      if (header.find('4') != std::string::npos) out << " " << w;
      out << vertex_tail << "\n# between vertices\n";
    }
    for (const auto& t : kBox.triangles)
      out << "3 " << t[0] << " " << t[1] << " " << t[2] << face_tail << "\n";
    return path;
  };
  for (const std::string& path :
       {variant("c.off", "COFF", 1, " 255 0 0 1", " 0.5 0.5 0.5"),
        variant("n.off", "NOFF", 1, " 0 0 1", ""), variant("h.off", "4OFF", 2, "", ""),
        variant("d.off", "nOFF 3", 1, "", " # a comment"),
        variant("t.off", "STCNOFF", 1, " 0 0 1 7 0.25 0.75", " 3")}) {
    const LoadedMesh loaded = read_mesh(path);
    EXPECT_EQ(loaded.mesh.triangles.size(), 12u) << path;
    EXPECT_EQ(sorted(geometry::voxelize_solid(loaded.mesh, grid)), expected) << path;
  }
  auto refused = [&](const std::string& name, const std::string& text) {
    const std::string path = temp(name);
    std::ofstream(path) << text;
    return error_of(path);
  };
  const std::string triangle = "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_NE(
      refused("4d.off", "nOFF 4 3 1 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n").find("dimension 4"),
      std::string::npos);
  EXPECT_NE(refused("w0.off", "4OFF\n3 1 0\n0 0 0 0\n1 0 0 1\n0 1 0 1\n3 0 1 2\n")
                .find("vertex 0 has w = 0"),
            std::string::npos);
  EXPECT_NE(refused("neg.off", "OFF\n3 -1 0\n" + triangle).find("negative face count"),
            std::string::npos);
  EXPECT_NE(refused("frac.off", "OFF\n3 1 0\n" + triangle + "3 0 1 1.5\n").find("no integer"),
            std::string::npos);
  EXPECT_NE(refused("short.off", "OFF\n3 2 0\n" + triangle + "3 0 1 2\n").find("ends after 1"),
            std::string::npos);
  EXPECT_NE(refused("skel.off", "SKEL\n3 0\n" + triangle).find("no OFF keyword"),
            std::string::npos);
  EXPECT_NE(refused("none.off", "3 1 0\n" + triangle + "3 0 1 2\n").find("no OFF keyword"),
            std::string::npos);
}

// The box as binary PLY, little or big endian, with an element CGAL skips after the faces.
std::string write_ply_binary(const TriangleMesh& m, const std::string& name, bool little_endian) {
  const std::string path = temp(name);
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat " << (little_endian ? "binary_little_endian" : "binary_big_endian")
      << " 1.0\ncomment written by the voxplan tests\nelement vertex " << m.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
      << m.triangles.size()
      << "\nproperty list uchar int vertex_indices\nelement material 1\nproperty list ushort "
         "uchar name\nend_header\n";
  auto put = [&](auto value) {
    char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);
    if (!little_endian) std::reverse(bytes, bytes + sizeof value);  // this machine: little endian
    out.write(bytes, sizeof value);
  };
  for (const auto& v : m.vertices)
    for (const double c : v) put(static_cast<float>(c));
  for (const auto& t : m.triangles) {
    put(static_cast<std::uint8_t>(3));
    for (const auto i : t) put(static_cast<std::int32_t>(i));
  }
  put(static_cast<std::uint16_t>(2));
  put(static_cast<std::uint8_t>('o'));
  put(static_cast<std::uint8_t>('k'));
  return path;
}

TEST(MeshIo, ReadsPlyAsCgalDoesAndRefusesWhatItsReaderTakesOnTrust) {
  const geometry::VoxelGrid grid{0.5, {0, 0, 0}};
  const auto expected = sorted(geometry::voxelize_solid(kBox, grid));
  for (const std::string& path : {write_ply(kBox, "a.ply"), write_ply_binary(kBox, "le.ply", true),
                                  write_ply_binary(kBox, "be.ply", false)}) {
    const LoadedMesh loaded = read_mesh(path);
    EXPECT_EQ(loaded.mesh.triangles.size(), 12u) << path;
    EXPECT_EQ(sorted(geometry::voxelize_solid(loaded.mesh, grid)), expected) << path;
  }
  auto refused = [&](const std::string& name, const std::string& text) {
    const std::string path = temp(name);
    std::ofstream(path, std::ios::binary) << text;
    return error_of(path);
  };
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
      "float z\nelement face 1\n";
  const std::string triangle = "0 0 0\n1 0 0\n0 1 0\n";
  // CGAL sizes a list by its count before reading it: the count must fit in what is left.
  std::string binary = header + "property list int int vertex_indices\nend_header\n";
  binary.replace(binary.find("ascii"), 5, "binary_little_endian");
  binary += std::string(36, '\0') + std::string("\0\0\0\x40", 4) + std::string(12, '\0');
  EXPECT_NE(refused("huge_list.ply", binary)
                .find("face, item 0, property vertex_indices: a list "
                      "of 1073741824 items, more than the file holds"),
            std::string::npos);
  const std::string uint_list = header + "property list uint int vertex_indices\nend_header\n";
  EXPECT_NE(refused("overflow.ply", uint_list + triangle + "99999999999 0 1 2\n")
                .find("the list's count cannot be read"),
            std::string::npos);
  EXPECT_NE(refused("wrapped.ply", uint_list + triangle + "-1 0 1 2\n")
                .find("a list of 4294967295 items"),
            std::string::npos);
  const std::string int_list = header + "property list int int vertex_indices\nend_header\n";
  EXPECT_NE(
      refused("negative.ply", int_list + triangle + "-3 0 1 2\n").find("a negative list count, -3"),
      std::string::npos);
  // A body that does not read in full: CGAL would go on reading counts from the failed stream.
  EXPECT_NE(refused("truncated.ply", int_list + "0 0 0\n1 0 0\n0 1")
                .find("vertex, item 2, property z cannot be read"),
            std::string::npos);
  EXPECT_NE(refused("short_list.ply", int_list + triangle + "3 0 1\n").find("a list of 3 items"),
            std::string::npos);
  EXPECT_NE(refused("1e.ply", int_list + "0 0 0\n1e 0 0\n0 1 0\n3 0 1 2\n")
                .find("vertex, item 1, property x cannot be read"),
            std::string::npos);
  // The format is line 2's, as CGAL reads it; a later format line is no format.
  std::string late_format = int_list + triangle + "3 0 1 2\n";
  late_format.replace(late_format.find("format ascii"), 12, "format binary_little_endian");
  late_format.insert(late_format.find("element"), "format ascii 1.0\n");
  EXPECT_NE(
      refused("late_format.ply", late_format).find("vertex, item 2, property x cannot be read"),
      std::string::npos);
  EXPECT_NE(refused("float_count.ply", header + "property list float int vertex_indices\n" +
                                           "end_header\n" + triangle + "3 0 1 2\n")
                .find("a PLY list counted by float"),
            std::string::npos);
  EXPECT_NE(
      refused(
          "colour.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
          "float y\nproperty float z\nproperty uchar red\nproperty uchar "
          "green\nproperty float blue\nproperty uchar b\nelement face 1\nproperty list uchar int "
          "vertex_indices\nend_header\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 "
          "2\n")
          .find("PLY colour blue is float, not uchar"),
      std::string::npos);
  EXPECT_NE(refused("halfedge.ply", header +
                                        "property list uchar int vertex_indices\nelement "
                                        "halfedge 1\nproperty float source\nend_header\n" +
                                        triangle + "3 0 1 2\n0.5\n")
                .find("PLY halfedge source is float, not uint"),
            std::string::npos);
}

TEST(MeshIo, RefusesMissingGarbledAndEmptyFiles) {
  EXPECT_NE(error_of(temp("missing.off")).find("cannot open file"), std::string::npos);
  const std::string garbled = temp("garbled.off");
  std::ofstream(garbled) << "OFF\n3 1 0\n0 0 zero\n";
  EXPECT_NE(error_of(garbled).find("cannot read the mesh"), std::string::npos);
  const std::string empty = temp("empty.off");
  std::ofstream(empty) << "OFF\n0 0 0\n";
  EXPECT_NE(error_of(empty).find("empty mesh"), std::string::npos);
  EXPECT_NE(error_of(temp("x.dae")).find("unknown mesh extension"), std::string::npos);
}

TEST(MeshIo, RefusesAnOpenMeshCountingBorderEdges) {
  TriangleMesh open = kBox;
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);
  EXPECT_NE(error_of(write_off(open, "open.off")).find("not closed: 4 border edges"),
            std::string::npos);
}

TEST(MeshIo, RefusesInconsistentOrientationUnlessRepaired) {
  TriangleMesh flipped = kBox;
  std::swap(flipped.triangles[5][1], flipped.triangles[5][2]);
  const std::string path = write_off(flipped, "flipped.off");
  EXPECT_NE(error_of(path).find("inconsistently oriented"), std::string::npos);
  const LoadedMesh repaired = read_mesh(path, {true});
  ASSERT_FALSE(repaired.report.repairs.empty());
  EXPECT_NE(repaired.report.repairs[0].find("oriented the faces consistently"), std::string::npos);
  EXPECT_EQ(sorted(geometry::voxelize_solid(repaired.mesh, {0.5, {0, 0, 0}})),
            sorted(geometry::voxelize_solid(kBox, {0.5, {0, 0, 0}})));
}

TEST(MeshIo, RefusesNonManifoldMeshes) {
  // Two boxes sharing one edge: that edge has four faces.
  TriangleMesh two = testing::box({0, 0, 0}, {1, 1, 1});
  testing::add_box(two, {1, 1, 0}, {2, 2, 1});
  const std::string path = temp("two.off");
  {
    // Weld the shared edge: vertices (1,1,0) and (1,1,1) appear in both boxes; write them once.
    std::ofstream out(path);
    std::vector<std::array<double, 3>> unique;
    std::vector<std::uint32_t> remap;
    for (const auto& v : two.vertices) {
      const auto it = std::find(unique.begin(), unique.end(), v);
      remap.push_back(static_cast<std::uint32_t>(it - unique.begin()));
      if (it == unique.end()) unique.push_back(v);
    }
    out << "OFF\n" << unique.size() << " " << two.triangles.size() << " 0\n";
    for (const auto& v : unique) out << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (const auto& t : two.triangles)
      out << "3 " << remap[t[0]] << " " << remap[t[1]] << " " << remap[t[2]] << "\n";
  }
  EXPECT_NE(error_of(path).find("non-manifold"), std::string::npos) << error_of(path);
}

TEST(MeshIo, RefusesSelfIntersectingMeshesEvenWithRepair) {
  TriangleMesh overlapping = testing::box({0, 0, 0}, {2, 2, 2});
  testing::add_box(overlapping, {1, 1, 1}, {3, 3, 3});
  const std::string path = write_off(overlapping, "overlap.off");
  EXPECT_NE(error_of(path).find("self-intersecting"), std::string::npos);
  EXPECT_NE(error_of(path, true).find("self-intersecting"), std::string::npos);
}

TEST(MeshIo, DegenerateFacesAreRefusedOrRemoved) {
  TriangleMesh degenerate = kBox;
  degenerate.triangles.push_back({0, 0, 1});
  const std::string path = write_off(degenerate, "degenerate.off");
  EXPECT_NE(error_of(path).find("1 degenerate face"), std::string::npos);
  const LoadedMesh repaired = read_mesh(path, {true});
  EXPECT_EQ(repaired.mesh.triangles.size(), 12u);
  EXPECT_NE(repaired.report.repairs.front().find("removed 1 degenerate face"), std::string::npos);
}

TEST(MeshIo, CoincidentVerticesAreMergedLosslessly) {
  // The box written with each face's own four corners, as STL and many exporters do.
  const std::string path = temp("unstitched.off");
  {
    std::ofstream out(path);
    out << "OFF\n24 12 0\n";
    for (std::size_t f = 0; f < 6; ++f) {
      const auto& t1 = kBox.triangles[2 * f];
      const auto& t2 = kBox.triangles[2 * f + 1];
      for (const std::uint32_t v : {t1[0], t1[1], t1[2], t2[2]}) {
        const auto& p = kBox.vertices[v];
        out << p[0] << " " << p[1] << " " << p[2] << "\n";
      }
    }
    for (std::size_t f = 0; f < 6; ++f) {
      const std::size_t b = 4 * f;
      out << "3 " << b << " " << b + 1 << " " << b + 2 << "\n3 " << b << " " << b + 2 << " "
          << b + 3 << "\n";
    }
  }
  const LoadedMesh loaded = read_mesh(path);
  EXPECT_EQ(loaded.mesh.vertices.size(), 8u);
  ASSERT_FALSE(loaded.report.notes.empty());
  EXPECT_NE(loaded.report.notes[0].find("merged 16 coincident vertices"), std::string::npos);
}

// Real meshes from Debian's libcgal-demo (extracted at configure time into VOXPLAN_CGAL_DATA).
std::string cgal_mesh(const std::string& name) {
  return std::string(VOXPLAN_CGAL_DATA) + "/" + name;
}
bool have_cgal_data() { return std::filesystem::exists(cgal_mesh("cube.off")); }

TEST(MeshIo, RealClosedMeshesAgreeWithTheExactReference) {
  if (!have_cgal_data()) GTEST_SKIP() << "libcgal-demo is not installed";
  for (const auto& [name, resolution] : std::vector<std::pair<std::string, double>>{
           {"cube.off", 7}, {"knot1.off", 14}, {"bunny00.off", 14}, {"cheese.off", 12}}) {
    const LoadedMesh loaded = read_mesh(cgal_mesh(name));
    const geometry::VoxelGrid grid = geometry::grid_for_resolution(loaded.mesh, resolution);
    const auto ours = sorted(geometry::voxelize_solid(loaded.mesh, grid));
    EXPECT_FALSE(ours.empty()) << name;
    EXPECT_EQ(ours, sorted(geometry::voxelize_solid_reference(loaded.mesh, grid))) << name;
  }
}

TEST(MeshIo, RealOpenMeshesAreRefused) {
  if (!have_cgal_data()) GTEST_SKIP() << "libcgal-demo is not installed";
  EXPECT_NE(error_of(cgal_mesh("cube-ouvert.off")).find("not closed: 4 border edges"),
            std::string::npos);
  EXPECT_NE(error_of(cgal_mesh("blobby_3cc.off")).find("not closed"), std::string::npos);
  EXPECT_NE(error_of(cgal_mesh("elephant-with-holes.off"), true).find("not closed"),
            std::string::npos);
}

}  // namespace
}  // namespace voxplan::io
