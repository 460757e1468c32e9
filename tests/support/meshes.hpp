// Analytic triangle meshes for voxelisation tests: boxes (with reversed inner shells for cavities),
// octahedra, spheres and tori.
#pragma once

#include <cmath>

#include "voxplan/geometry/triangle_mesh.hpp"

namespace voxplan::testing {

using geometry::TriangleMesh;

/// Appends the 12 triangles of the box [lo, hi], outward-facing (inward if `inward`).
inline void add_box(TriangleMesh& m, std::array<double, 3> lo, std::array<double, 3> hi,
                    bool inward = false) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back({k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]});
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    std::array<std::uint32_t, 3> t1{base + q[0], base + q[1], base + q[2]},
        t2{base + q[0], base + q[2], base + q[3]};
    if (inward) std::swap(t1[1], t1[2]), std::swap(t2[1], t2[2]);
    m.triangles.push_back(t1);
    m.triangles.push_back(t2);
  }
}

inline TriangleMesh box(std::array<double, 3> lo, std::array<double, 3> hi) {
  TriangleMesh m;
  add_box(m, lo, hi);
  return m;
}

/// The octahedron |x - cx| + |y - cy| + |z - cz| <= r.
inline TriangleMesh octahedron(std::array<double, 3> c, double r) {
  TriangleMesh m;
  m.vertices = {{c[0] + r, c[1], c[2]}, {c[0] - r, c[1], c[2]}, {c[0], c[1] + r, c[2]},
                {c[0], c[1] - r, c[2]}, {c[0], c[1], c[2] + r}, {c[0], c[1], c[2] - r}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

/// A UV sphere of radius r with `n` segments and rings.
inline TriangleMesh sphere(std::array<double, 3> c, double r, int n) {
  TriangleMesh m;
  const double pi = std::acos(-1.0);
  m.vertices.push_back({c[0], c[1], c[2] + r});
  for (int ring = 1; ring < n; ++ring) {
    const double phi = pi * ring / n;
    for (int s = 0; s < 2 * n; ++s) {
      const double theta = pi * s / n;
      m.vertices.push_back({c[0] + r * std::sin(phi) * std::cos(theta),
                            c[1] + r * std::sin(phi) * std::sin(theta), c[2] + r * std::cos(phi)});
    }
  }
  m.vertices.push_back({c[0], c[1], c[2] - r});
  const auto at = [&](int ring, int s) {
    return static_cast<std::uint32_t>(1 + (ring - 1) * 2 * n + (s % (2 * n)));
  };
  const auto south = static_cast<std::uint32_t>(m.vertices.size() - 1);
  for (int s = 0; s < 2 * n; ++s) {
    m.triangles.push_back({0, at(1, s), at(1, s + 1)});
    for (int ring = 1; ring + 1 < n; ++ring) {
      m.triangles.push_back({at(ring, s), at(ring + 1, s), at(ring + 1, s + 1)});
      m.triangles.push_back({at(ring, s), at(ring + 1, s + 1), at(ring, s + 1)});
    }
    m.triangles.push_back({at(n - 1, s), south, at(n - 1, s + 1)});
  }
  return m;
}

/// A torus around the z-axis through `c`: tube radius r, centre-line radius R.
inline TriangleMesh torus(std::array<double, 3> c, double R, double r, int n) {
  TriangleMesh m;
  const double pi = std::acos(-1.0);
  for (int u = 0; u < 2 * n; ++u)
    for (int v = 0; v < n; ++v) {
      const double a = pi * u / n, b = 2 * pi * v / n;
      m.vertices.push_back({c[0] + (R + r * std::cos(b)) * std::cos(a),
                            c[1] + (R + r * std::cos(b)) * std::sin(a), c[2] + r * std::sin(b)});
    }
  const auto at = [&](int u, int v) {
    return static_cast<std::uint32_t>((u % (2 * n)) * n + (v % n));
  };
  for (int u = 0; u < 2 * n; ++u)
    for (int v = 0; v < n; ++v) {
      m.triangles.push_back({at(u, v), at(u + 1, v), at(u + 1, v + 1)});
      m.triangles.push_back({at(u, v), at(u + 1, v + 1), at(u, v + 1)});
    }
  return m;
}

}  // namespace voxplan::testing
