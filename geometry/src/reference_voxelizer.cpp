// Per-centre voxelisers with CGAL's Side_of_triangle_mesh: the exact reference and the inexact
// baseline of the benchmark.
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <cmath>

#include "voxplan/geometry/cgal/kernel.hpp"
#include "voxplan/geometry/solid_voxelizer.hpp"

namespace voxplan::geometry {

namespace {

template <class K>
CGAL::Surface_mesh<typename K::Point_3> to_surface_mesh(const TriangleMesh& mesh) {
  std::vector<typename K::Point_3> points;
  for (const auto& v : mesh.vertices) points.emplace_back(v[0], v[1], v[2]);
  std::vector<std::vector<std::size_t>> faces;
  for (const auto& t : mesh.triangles) faces.push_back({t[0], t[1], t[2]});
  CGAL::Surface_mesh<typename K::Point_3> result;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, result);
  return result;
}

// Classifies every centre of the grid box around the mesh; `centre(i)` gives coordinate values.
template <class K, class Centre>
std::vector<Cell> per_centre(const TriangleMesh& mesh, const VoxelGrid& grid, Centre centre) {
  const auto surface = to_surface_mesh<K>(mesh);
  const CGAL::Side_of_triangle_mesh<CGAL::Surface_mesh<typename K::Point_3>, K> side(surface);
  const MeshBounds b = bounds_of(mesh);
  std::array<std::int64_t, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    lo[a] =
        static_cast<std::int64_t>(std::floor((b.min[a] - grid.origin[a]) / grid.pitch - 0.5)) - 1;
    hi[a] =
        static_cast<std::int64_t>(std::ceil((b.max[a] - grid.origin[a]) / grid.pitch - 0.5)) + 1;
  }
  std::vector<Cell> cells;
  for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
        const typename K::Point_3 p(centre(0, i), centre(1, j), centre(2, k));
        if (side(p) != CGAL::ON_UNBOUNDED_SIDE) {
          cells.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
                           static_cast<std::int32_t>(k)});
        }
      }
  return cells;
}

}  // namespace

std::vector<Cell> voxelize_solid_reference(const TriangleMesh& mesh, const VoxelGrid& grid) {
  using FT = cgal::ExactKernel::FT;
  return per_centre<cgal::ExactKernel>(mesh, grid, [&](int axis, std::int64_t n) {
    return FT(grid.origin[axis]) + (FT(static_cast<double>(n)) + FT(0.5)) * FT(grid.pitch);
  });
}

std::vector<Cell> voxelize_solid_per_centre_inexact(const TriangleMesh& mesh,
                                                    const VoxelGrid& grid) {
  return per_centre<cgal::Kernel>(mesh, grid, [&](int axis, std::int64_t n) {
    return grid.origin[axis] + (static_cast<double>(n) + 0.5) * grid.pitch;
  });
}

}  // namespace voxplan::geometry
