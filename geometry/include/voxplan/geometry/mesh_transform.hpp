// Affine transforms of meshes before voxelisation (scale, rotate, translate).
#pragma once

#include <array>

#include "voxplan/geometry/triangle_mesh.hpp"

namespace voxplan::geometry {

/// x -> translate + R * (scale * x), with R = Rz(rotate[2]) * Ry(rotate[1]) * Rx(rotate[0]):
/// rotations about the fixed x, then y, then z axes, in degrees.
struct MeshTransform {
  double scale = 1.0;
  std::array<double, 3> rotate_degrees{0.0, 0.0, 0.0};
  std::array<double, 3> translate{0.0, 0.0, 0.0};
  bool is_identity() const {
    return scale == 1.0 && rotate_degrees == std::array<double, 3>{0, 0, 0} &&
           translate == std::array<double, 3>{0, 0, 0};
  }
};

/// Applies `transform` to every vertex (Eigen, in double). The transformed coordinates, rounded to
/// double, are the mesh that is then voxelised exactly.
/// @throws std::invalid_argument if the scale is zero or not finite. O(vertices).
void transform_mesh(TriangleMesh& mesh, const MeshTransform& transform);

}  // namespace voxplan::geometry
