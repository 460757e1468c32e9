// Exact solid voxelisation of a closed triangle mesh.
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "voxplan/error.hpp"
#include "voxplan/geometry/lattice.hpp"
#include "voxplan/geometry/triangle_mesh.hpp"

namespace voxplan::geometry {

/// The voxel grid of a voxelisation (a contract, docs/formats.md): cell (i, j, k) has its centre at
/// origin + (i + 1/2, j + 1/2, k + 1/2) * pitch, taken as the exact real number.
struct VoxelGrid {
  double pitch = 1.0;
  std::array<double, 3> origin{0.0, 0.0, 0.0};
};

/// The grid whose pitch is (longest side of the mesh's bounding box) / resolution, computed in
/// double, with its origin at the bounding-box minimum. @pre resolution > 0, mesh not empty.
VoxelGrid grid_for_resolution(const TriangleMesh& mesh, double resolution);

/// Thrown when the mesh cannot be voxelised as a solid (a column crosses it an odd number of times:
/// it is not closed).
class NotASolid : public Error {
 public:
  using Error::Error;
};

/// Options of `voxelize_solid`.
struct VoxelizeOptions {
  /// Called now and then with the fraction of rows of columns done (0..1), from the calling
  /// thread; may be empty.
  std::function<void(double)> progress;
  /// Worker threads (rows of columns are independent); the result does not depend on it.
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  /// The most cells the grid over the mesh's bounding box may have (columns x layers): a finer
  /// grid is refused before any work, as a typo's resolution (16,000 on a cube: 4·10^12 cells)
  /// would otherwise run until memory ends. 2^28 = 268,435,456: a 640^3 grid; a solid that fills it
  /// would be 3 GB of cells, far past what the planner builds.
  std::uint64_t max_grid_cells = std::uint64_t{1} << 28;
};

/// The cells (i, j, k) of `grid` whose exact centre lies inside the closed mesh or on its boundary.
/// Several shells follow the parity rule (a sealed cavity stays empty, a shell inside it is
/// filled); orientation does not matter.
///
/// Method: one vertical ray per grid column. Triangles are bucketed by the columns their
/// xy-bounding boxes cover; for each candidate the ray is decided exactly — interval arithmetic
/// first, exact rationals (GMP) when an interval cannot decide. Rays through edges and vertices are
/// resolved by symbolic perturbation of the ray, (x + e, y + e^2), so every crossing of the surface
/// is counted exactly once; the unperturbed ray still records every point where it touches the
/// surface (including vertical faces it runs along), and those cells are in. Cells between pairs of
/// crossings, and touched cells, are filled per column.
/// @pre the mesh is closed (every edge shared by two triangles); otherwise NotASolid may be thrown.
/// Cells come out row by row (j), then column (i), then k.
/// Complexity: O(T·c + C·(k log k) + cells) for T triangles covering c columns each, C columns and
/// k candidates per column — it grows with columns and crossings, not with cells tested. Rows are
/// shared among `threads` workers.
std::vector<Cell> voxelize_solid(const TriangleMesh& mesh, const VoxelGrid& grid,
                                 const VoxelizeOptions& options = {});

/// Reference: every cell centre of the grid box around the mesh classified separately by CGAL's
/// Side_of_triangle_mesh with exact constructions (Epeck), on the exact centres. For tests and
/// benchmarks; O(cells · log T). @pre closed mesh.
std::vector<Cell> voxelize_solid_reference(const TriangleMesh& mesh, const VoxelGrid& grid);

/// Baseline for speed comparisons: the same per-centre classification with
/// Exact_predicates_inexact_constructions_kernel, centres rounded to double (not the exact
/// contract).
std::vector<Cell> voxelize_solid_per_centre_inexact(const TriangleMesh& mesh,
                                                    const VoxelGrid& grid);

}  // namespace voxplan::geometry
