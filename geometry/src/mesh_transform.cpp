#include "voxplan/geometry/mesh_transform.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace voxplan::geometry {

void transform_mesh(TriangleMesh& mesh, const MeshTransform& transform) {
  if (!std::isfinite(transform.scale) || transform.scale == 0.0) {
    throw std::invalid_argument("the scale must be a non-zero finite number");
  }
  if (transform.is_identity()) return;
  constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;
  const auto& r = transform.rotate_degrees;
  const Eigen::Affine3d affine =
      Eigen::Translation3d(transform.translate[0], transform.translate[1], transform.translate[2]) *
      Eigen::AngleAxisd(r[2] * kRadiansPerDegree, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(r[1] * kRadiansPerDegree, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(r[0] * kRadiansPerDegree, Eigen::Vector3d::UnitX()) *
      Eigen::Scaling(transform.scale);
  for (auto& v : mesh.vertices) {
    const Eigen::Vector3d p = affine * Eigen::Vector3d(v[0], v[1], v[2]);
    v = {p.x(), p.y(), p.z()};
  }
}

}  // namespace voxplan::geometry
