// Reading a target whatever file it comes in: a scenario, a voxel file, or a mesh voxelised on the
// way in.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "voxplan/geometry/mesh_transform.hpp"
#include "voxplan/geometry/solid_voxelizer.hpp"
#include "voxplan/io/mesh_io.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::io {

/// Which axis of a mesh points up. CAD programs and voxplan put z up; CGAL's sample meshes, the
/// Stanford models and many game formats put y up.
enum class UpAxis : std::uint8_t { z, y };

/// How a mesh becomes a target (the grid contract of docs/formats.md).
struct MeshTargetOptions {
  /// The mesh's up axis: with y, every vertex (x, y, z) becomes (x, -z, y) first (a rotation by 90
  /// degrees about x, exact), so the mesh stands on the base; then `transform` applies.
  UpAxis up = UpAxis::z;
  /// p = (longest side of the mesh's bounding box) / resolution, computed in double...
  std::optional<double> resolution;
  /// ...or the pitch given directly. Exactly one of the two is required for a mesh.
  std::optional<double> pitch;
  /// Grid origin; default the bounding-box minimum of the (transformed) mesh.
  std::optional<std::array<double, 3>> origin;
  /// Applied to the mesh (Eigen) before voxelising.
  geometry::MeshTransform transform;
  MeshReadOptions read;
  /// Keep only the voxels connected to the base, and report what was dropped.
  bool keep_grounded_only = false;
  /// Progress of the voxelisation, 0..1; may be empty.
  std::function<void(double)> progress;
  /// The most cells the grid over the mesh may have (geometry::VoxelizeOptions::max_grid_cells).
  std::uint64_t max_grid_cells = geometry::VoxelizeOptions{}.max_grid_cells;
};

/// A mesh voxelised into a scenario, with what happened on the way.
struct MeshTarget {
  planning::Scenario scenario;
  MeshReport report;
  geometry::VoxelGrid grid;
  /// Voxels and face-connected parts of the voxelised target that do not reach the base (before
  /// keep_grounded_only dropped them).
  std::size_t floating_voxels = 0;
  std::size_t floating_parts = 0;
  /// Voxels dropped by keep_grounded_only.
  std::size_t dropped_voxels = 0;
  double voxelise_seconds = 0;
};

/// Reads, validates, transforms and voxelises a mesh file into a scenario whose lowest layer is
/// z = 1; `scenario.grid` records pitch, origin and translation, so cells map back to mesh
/// coordinates. @throws FormatError for every problem (naming the file), including a missing grid
/// option and a mesh that covers no cell centre.
MeshTarget voxelize_mesh_file(const std::string& path, const MeshTargetOptions& options);

/// The same for a mesh in memory (a CAD program's): the same validation and repair (load_mesh), the
/// same grid and the same result as voxelize_mesh_file on a file holding that mesh. `name` names
/// the scenario and, in messages, the mesh. @throws FormatError as voxelize_mesh_file does.
MeshTarget voxelize_mesh(MeshArrays mesh, const std::string& name,
                         const MeshTargetOptions& options);

/// Reads the target of a planning command: a scenario (".json") as it is; a voxel file (".txt"
/// Goxel, ".binvox", ".vox") translated along z so its lowest layer is z = 1; or a mesh (".off",
/// ".obj", ".stl", ".ply") voxelised with `mesh_options`. Voxel files and meshes get the default
/// site. @throws FormatError naming the file and the problem.
planning::Scenario read_target(const std::string& path, const MeshTargetOptions& mesh_options = {});

}  // namespace voxplan::io
