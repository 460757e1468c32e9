// Reading triangle and polygon meshes (OFF, OBJ, STL ASCII/binary, PLY) through CGAL, with the
// validation a solid voxelisation needs and an opt-in repair that reports what it changed.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "voxplan/geometry/triangle_mesh.hpp"
#include "voxplan/io/format_error.hpp"

namespace voxplan::io {

/// True for the mesh extensions: .off, .obj, .stl, .ply (case-insensitive).
bool is_mesh_file(const std::string& path);

/// Options of `read_mesh`.
struct MeshReadOptions {
  /// Stitch borders, remove degenerate faces, orient the faces consistently and the whole mesh to
  /// bound a volume, where CGAL can. Every change is listed in the report; without this option
  /// nothing changes the shape, and a mesh that needs any of it is refused.
  bool repair = false;
};

/// What `read_mesh` found and did.
struct MeshReport {
  std::size_t input_vertices = 0;
  std::size_t input_faces = 0;
  /// Changes that keep the shape: coincident vertices merged (STL stores each triangle's corners),
  /// polygons triangulated.
  std::vector<std::string> notes;
  /// Changes made by --repair.
  std::vector<std::string> repairs;
  /// Wall time of reading the file and of validating (and repairing) the mesh, in seconds.
  double read_seconds = 0;
  double validate_seconds = 0;
};

/// A mesh ready to voxelise: triangles only, closed, manifold, consistently oriented, not
/// self-intersecting.
struct LoadedMesh {
  geometry::TriangleMesh mesh;
  MeshReport report;
};

/// A mesh that is not a valid solid. `repairable()`: reading it with MeshReadOptions::repair may
/// fix it (degenerate faces, orientation, non-manifold sheets, borders that stitch).
class MeshDefect : public FormatError {
 public:
  MeshDefect(const std::string& source, const std::string& problem, bool repairable)
      : FormatError(source, problem), repairable_(repairable) {}
  bool repairable() const { return repairable_; }

 private:
  bool repairable_;
};

/// A mesh given in memory, as a CAD program holds one: vertex coordinates and polygons (indices
/// into `vertices`, three or more each).
struct MeshArrays {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::vector<std::size_t>> faces;
};

/// Validates (and with options.repair repairs) a mesh given in memory, with the very checks and
/// repairs read_mesh applies to a file (read_mesh calls it); `source` names the mesh in messages.
/// @throws FormatError / MeshDefect as read_mesh does, and for a non-finite coordinate.
LoadedMesh load_mesh(MeshArrays mesh, const MeshReadOptions& options, const std::string& source);

/// Reads and validates a mesh file.
/// @throws FormatError with one line naming the file and the problem: missing or unreadable file,
///         garbled content, an empty mesh, degenerate polygons, a non-manifold or inconsistently
///         oriented mesh, a mesh that is not closed (with its number of border edges), or a
///         self-intersecting one (MeshDefect for the last five) — with repair, only what repair
///         could not fix.
LoadedMesh read_mesh(const std::string& path, const MeshReadOptions& options = {});

}  // namespace voxplan::io
