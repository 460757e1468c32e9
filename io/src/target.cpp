#include "voxplan/io/target.hpp"

#include <chrono>
#include <filesystem>

#include "voxplan/geometry/connectivity.hpp"
#include "voxplan/io/scenario_json.hpp"
#include "voxplan/io/voxel_formats.hpp"

namespace voxplan::io {

namespace {

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

void check_grid_options(const std::string& path, const MeshTargetOptions& options) {
  if (options.resolution.has_value() == options.pitch.has_value()) {
    throw FormatError(path, "a mesh needs exactly one of a grid resolution or a pitch");
  }
  if (options.resolution && !(*options.resolution > 0))
    throw FormatError(path, "the grid resolution must be positive");
  if (options.pitch && !(*options.pitch > 0))
    throw FormatError(path, "the grid pitch must be positive");
}

/// Voxelises a validated mesh (the shared second half of voxelize_mesh_file and voxelize_mesh).
MeshTarget voxelize_loaded(LoadedMesh loaded, const std::string& path, const std::string& name,
                           const MeshTargetOptions& options) {
  MeshTarget result;
  result.report = std::move(loaded.report);
  if (loaded.mesh.triangles.empty() || loaded.mesh.vertices.empty())
    throw FormatError(path, "no triangles are left of the mesh (after repair)");
  const auto started = std::chrono::steady_clock::now();
  if (options.up == UpAxis::y) {
    for (auto& v : loaded.mesh.vertices) v = {v[0], -v[2], v[1]};
  }
  try {
    geometry::transform_mesh(loaded.mesh, options.transform);
  } catch (const std::invalid_argument& e) {
    throw FormatError(path, e.what());
  }
  result.grid = options.resolution
                    ? geometry::grid_for_resolution(loaded.mesh, *options.resolution)
                    : geometry::VoxelGrid{*options.pitch, geometry::bounds_of(loaded.mesh).min};
  if (options.origin) result.grid.origin = *options.origin;
  std::vector<geometry::Cell> cells;
  try {
    geometry::VoxelizeOptions voxelize;
    voxelize.progress = options.progress;
    voxelize.max_grid_cells = options.max_grid_cells;
    cells = geometry::voxelize_solid(loaded.mesh, result.grid, voxelize);
  } catch (const std::exception& e) {  // NotASolid, a grid too fine
    throw FormatError(path, e.what());
  }
  result.voxelise_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (cells.empty()) {
    throw FormatError(path, "the mesh covers no cell centre of the grid (pitch " +
                                std::to_string(result.grid.pitch) + ")");
  }

  planning::GridMapping mapping{
      {0, 0, 0}, result.grid.pitch, result.grid.origin, options.up == UpAxis::y};
  try {
    result.scenario = planning::scenario_from_grid_cells(name, std::move(cells), mapping);
    const geometry::GroundedConnectivity grounding =
        geometry::analyse_grounded_connectivity(result.scenario.target);
    result.floating_voxels = grounding.floating.size();
    result.floating_parts = grounding.floating_components;
    if (options.keep_grounded_only && !grounding.is_grounded()) {
      std::vector<char> floating(result.scenario.target.size(), 0);
      for (const auto v : grounding.floating) floating[v] = 1;
      std::vector<geometry::Cell> kept;
      for (geometry::VoxelId v = 0; v < result.scenario.target.size(); ++v) {
        if (!floating[v]) kept.push_back(result.scenario.target.cell(v));
      }
      result.dropped_voxels = grounding.floating.size();
      const planning::GridMapping shifted = *result.scenario.grid;
      result.scenario = planning::make_scenario(name, geometry::Configuration(std::move(kept)));
      result.scenario.grid = shifted;  // the lowest layer (grounded) did not move
    }
  } catch (const Error& e) {  // InvalidConfiguration, InvalidScenario
    throw FormatError(path, e.what());
  }
  return result;
}

}  // namespace

MeshTarget voxelize_mesh_file(const std::string& path, const MeshTargetOptions& options) {
  check_grid_options(path, options);
  return voxelize_loaded(read_mesh(path, options.read), path, stem(path), options);
}

MeshTarget voxelize_mesh(MeshArrays mesh, const std::string& name,
                         const MeshTargetOptions& options) {
  check_grid_options(name, options);
  return voxelize_loaded(load_mesh(std::move(mesh), options.read, name), name, name, options);
}

planning::Scenario read_target(const std::string& path, const MeshTargetOptions& mesh_options) {
  if (is_mesh_file(path)) return voxelize_mesh_file(path, mesh_options).scenario;
  if (!voxel_format_for(path)) return read_scenario(path);
  std::vector<geometry::Cell> cells = read_voxel_file(path);
  try {
    return planning::scenario_from_grid_cells(stem(path), std::move(cells));
  } catch (const Error& e) {  // InvalidConfiguration, InvalidScenario
    throw FormatError(path, e.what());
  }
}

}  // namespace voxplan::io
