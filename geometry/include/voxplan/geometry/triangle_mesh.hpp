// A triangle mesh as plain data (no CGAL types), the input of voxelisation.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace voxplan::geometry {

/// Vertices (double coordinates, taken as exact) and triangles (vertex indices).
struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Axis-aligned bounding box of the vertices, inclusive. @pre !mesh.vertices.empty().
struct MeshBounds {
  std::array<double, 3> min;
  std::array<double, 3> max;
};
MeshBounds bounds_of(const TriangleMesh& mesh);

}  // namespace voxplan::geometry
