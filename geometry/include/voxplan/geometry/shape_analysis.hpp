// Topology of a configuration standing on its base: sealed cavities, through-holes and overhangs.
#pragma once

#include <cstdint>
#include <vector>

#include "voxplan/geometry/configuration.hpp"

namespace voxplan::geometry {

/// How empty cells connect: through faces only (6-connectivity, the way a robot's body moves from
/// cell to cell) or through faces, edges and corners (26-connectivity, the way air passes).
enum class EmptyConnectivity : std::uint8_t { faces, faces_edges_corners };

/// Result of `analyse_shape`.
struct ShapeAnalysis {
  /// Bounded components of empty space (26-connected) enclosed by the voxels and the base.
  std::size_t sealed_cavities = 0;
  /// Number of empty cells inside sealed cavities.
  std::uint64_t cavity_cells = 0;
  /// One empty cell per sealed cavity (its lowest in (z, y, x)), in increasing order.
  std::vector<Cell> cavity_representatives;
  /// Tunnels through the solid formed by the voxels and the base: its first Betti number. An arch
  /// on the base, a ring on a post and a pipe each count one.
  std::int64_t through_holes = 0;
  /// Euler characteristic of the solid (voxels together with the base plane).
  std::int64_t euler_characteristic = 0;
  /// Voxels with z >= 2 and no voxel directly below them, sorted by cell (z, y, x).
  std::vector<VoxelId> overhangs;
};

/// Computes the holes and overhangs of `configuration` together with the base plane z = 0.
///
/// Model: voxels are connected through faces (6-connectivity), empty space through faces, edges and
/// corners (26-connectivity) — the consistent pair of digital topology, and the physical one: air
/// (or a robot's view) passes a diagonal gap between two voxels that touch only along an edge.
///
/// Method: empty space is represented per occupied (x, y) column (voxels bucketed by a counting
/// pass) as maximal empty z-intervals (at most one more than the column's voxels); intervals of the
/// eight neighbouring columns are joined by a merge scan in a union-find, and every column beside
/// an unoccupied column or open to the sky belongs to the outside. Through-holes follow from the
/// Euler characteristic of the voxel-centre cubical complex (V - E + F - C) corrected for the base:
/// b1 = b0 + b2 - chi. Complexity: expected O(n) for n voxels (plus sorting each column by z,
/// skipped when the input is in (z, y, x) order); independent of the bounding-box volume.
ShapeAnalysis analyse_shape(const Configuration& configuration);

/// The empty cells (z >= 1) of the sealed cavities of `configuration` standing on the base plane:
/// those not connected to the outside through empty cells with `connectivity`, sorted by cell
/// (z, y, x). With faces, these are the cells a robot inside would be shut in once the whole
/// configuration is built; every other empty cell stays connected to the outside at every stage of
/// the build, since a stage holds a subset of the voxels. Method as `analyse_shape`; O(n + cavity
/// cells) expected.
std::vector<Cell> enclosed_cells(const Configuration& configuration,
                                 EmptyConnectivity connectivity = EmptyConnectivity::faces);

}  // namespace voxplan::geometry
