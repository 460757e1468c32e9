// Voxels back into CAD programs as meshes (OBJ with a material per group, PLY with vertex colours,
// STL), in the units and frame of the mesh they came from, and voxel files that carry colours.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "voxplan/geometry/configuration.hpp"
#include "voxplan/graphs/build_order.hpp"
#include "voxplan/planning/model/plan.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::io {

/// The mesh formats voxels can be written as.
enum class VoxelMeshFormat : std::uint8_t { obj, ply, stl };

/// The mesh format of `path` by its extension (.obj, .ply, .stl, case-insensitive), or nullopt.
std::optional<VoxelMeshFormat> voxel_mesh_format_for(const std::string& path);

/// How the voxels are grouped and coloured: group[v] for voxel v of the configuration (a G_C
/// node, a team, a build-step band, ...), colour[g] (0xRRGGBB) for group g. Empty: one group, grey.
struct VoxelGroups {
  std::vector<std::uint32_t> group;
  std::vector<std::uint32_t> colour;
  /// The name of a group in OBJ materials ("node" gives node_0, node_1, ...).
  std::string kind = "group";
};

/// What voxels are grouped and coloured by.
enum class VoxelColouring : std::uint8_t {
  none,   ///< one group
  node,   ///< G_C node (needs the order)
  level,  ///< G_C level (needs the order)
  team,   ///< the team that placed it (needs a plan; unplaced voxels in a group of their own)
  step,   ///< the build step it was placed at, in ten bands from blue (first) to red (last)
};

/// The groups and colours of `voxels` by `by`, from `order` (node, level) or `plan` (team, step).
/// @throws std::invalid_argument if what `by` needs is missing. O(n + events).
VoxelGroups voxel_groups(const geometry::Configuration& voxels, VoxelColouring by,
                         const graphs::BuildOrder* order, const planning::Plan* plan);

/// A colour per category k: Tableau 10, then golden-angle hues (the viewer's palette).
std::uint32_t category_colour(std::size_t k);

/// Writes the voxels' outer surface — every cube face with no voxel beyond it, as a quad — in
/// `format`: OBJ with `usemtl <kind>_<g>` per group and `mtllib <mtl_name>` (write the MTL with
/// write_voxel_mtl), PLY (binary little-endian) with a colour per vertex, STL (binary; no colours).
/// Coordinates are those of the grid's source when `grid` is given (cell c spans origin +
/// (c - offset) * pitch to one pitch more, turned back for a y-up mesh), else cell units.
/// O(n).
void write_voxel_mesh(std::ostream& out, VoxelMeshFormat format,
                      const geometry::Configuration& voxels, const VoxelGroups& groups,
                      const std::optional<planning::GridMapping>& grid,
                      const std::string& mtl_name = "");

/// The OBJ's material library: one diffuse colour per group. O(groups).
void write_voxel_mtl(std::ostream& out, const VoxelGroups& groups);

}  // namespace voxplan::io
