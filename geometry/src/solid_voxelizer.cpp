// Exact column-ray voxelisation. See solid_voxelizer.hpp for the contract and method.
//
// Numbers: mesh coordinates, pitch and origin are doubles taken as exact. A column's ray position
// X = ox + (i + 1/2) p is an exact rational; every sign and comparison is first evaluated in
// interval arithmetic (CGAL::Interval_nt, valid under the FPU rounding guard of each row) and, only
// if the interval cannot decide, again in exact rationals (CGAL::Exact_rational, GMP).
#include "voxplan/geometry/solid_voxelizer.hpp"

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <tuple>
#include <optional>
#include <string>
#include <thread>

#include "voxplan/geometry/detail/parallel_for.hpp"

namespace voxplan::geometry {

namespace {

using Exact = CGAL::Exact_rational;
using Interval = CGAL::Interval_nt<false>;
using Vec = std::array<double, 3>;

// The sign of an interval when it is certain, else nullopt.
std::optional<int> certain_sign(const Interval& v) {
  if (v.inf() > 0) return 1;
  if (v.sup() < 0) return -1;
  if (v.inf() == 0 && v.sup() == 0) return 0;
  return std::nullopt;
}
int sign(const Exact& v) { return static_cast<int>(CGAL::sign(v)); }

// A coordinate on the grid: origin + (n + 1/2) * pitch, as a double with an error bound, as an
// interval and, on demand, exactly.
struct GridCoordinate {
  double origin;
  double pitch;
  std::int64_t n;
  mutable std::optional<Exact> exact_;

  Interval interval() const {
    return Interval(origin) + (Interval(static_cast<double>(n)) + Interval(0.5)) * Interval(pitch);
  }
  const Exact& exact() const {
    if (!exact_)
      exact_ = Exact(origin) + (Exact(static_cast<double>(n)) + Exact(1) / Exact(2)) * Exact(pitch);
    return *exact_;
  }
};

// A column coordinate for the fast filter: the double value and a bound on its error. Two roundings
// (product, sum) of at most one ulp each, under any rounding mode: |error| <= 2^-51 (|o| + |m p|).
struct FilteredCoordinate {
  double value;
  double error;
  static FilteredCoordinate of(const GridCoordinate& c) {
    const double m = (static_cast<double>(c.n) + 0.5) * c.pitch;
    return {c.origin + m, 0x1p-51 * (std::abs(c.origin) + std::abs(m)) * 1.0000001};
  }
};

// 2D orientation of (a, b, q) in the xy-plane: the sign of (bx-ax)(qy-ay) - (by-ay)(qx-ax), q given
// as grid coordinates. A semi-static floating-point filter decides almost every case; the rest
// goes to intervals, then to exact rationals.
int orientation(const Vec& a, const Vec& b, const GridCoordinate& qx, const GridCoordinate& qy,
                const FilteredCoordinate& fx, const FilteredCoordinate& fy) {
  const double dx1 = b[0] - a[0], dy1 = b[1] - a[1];
  const double dx2 = fx.value - a[0], dy2 = fy.value - a[1];
  const double l = dx1 * dy2, r = dy1 * dx2, f = l - r;
  // Errors: the four differences and two products each round once (relative 2^-52 each under any
  // rounding mode), the final difference once more, plus the coordinates' own errors.
  // (0x1p-1000 covers underflow in the products, where relative bounds do not hold.)
  const double bound = 0x1p-49 * (std::abs(l) + std::abs(r)) + std::abs(dx1) * fy.error * 1.01 +
                       std::abs(dy1) * fx.error * 1.01 + 0x1p-1000;
  if (f > bound) return 1;
  if (f < -bound) return -1;
  const Interval g = (Interval(b[0]) - Interval(a[0])) * (qy.interval() - Interval(a[1])) -
                     (Interval(b[1]) - Interval(a[1])) * (qx.interval() - Interval(a[0]));
  if (const auto s = certain_sign(g)) return *s;
  return sign((Exact(b[0]) - Exact(a[0])) * (qy.exact() - Exact(a[1])) -
              (Exact(b[1]) - Exact(a[1])) * (qx.exact() - Exact(a[0])));
}

// 2D orientation of three mesh points in the xy-plane.
int orientation(const Vec& a, const Vec& b, const Vec& c) {
  const Interval f = (Interval(b[0]) - Interval(a[0])) * (Interval(c[1]) - Interval(a[1])) -
                     (Interval(b[1]) - Interval(a[1])) * (Interval(c[0]) - Interval(a[0]));
  if (const auto s = certain_sign(f)) return *s;
  return sign((Exact(b[0]) - Exact(a[0])) * (Exact(c[1]) - Exact(a[1])) -
              (Exact(b[1]) - Exact(a[1])) * (Exact(c[0]) - Exact(a[0])));
}

// The sign of orientation(a, b, q + (e, e^2)) for infinitesimal e > 0, given the unperturbed sign:
// orientation(a, b, q + d) = orientation(a, b, q) + (bx - ax) e^2 - (by - ay) e.
int perturbed(int raw, const Vec& a, const Vec& b) {
  if (raw != 0) return raw;
  if (b[1] != a[1]) return b[1] > a[1] ? -1 : 1;
  return b[0] > a[0] ? 1 : -1;  // a != b in xy for a triangle with non-degenerate projection
}

// A height on a column's ray: an interval and, on demand, the exact value.
struct Height {
  Interval approx;
  mutable std::optional<Exact> exact_;
  const Vec* a = nullptr;  // the triangle whose plane gives the height (null if exact_ is set)
  const Vec* b = nullptr;
  const Vec* c = nullptr;
  const GridCoordinate* x = nullptr;
  const GridCoordinate* y = nullptr;

  const Exact& exact() const {
    if (!exact_) {
      const Vec &p = *a, &q = *b, &r = *c;
      auto E = [](double v) { return Exact(v); };
      const Exact ux = E(q[0]) - E(p[0]), uy = E(q[1]) - E(p[1]), uz = E(q[2]) - E(p[2]);
      const Exact vx = E(r[0]) - E(p[0]), vy = E(r[1]) - E(p[1]), vz = E(r[2]) - E(p[2]);
      const Exact nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      exact_ = E(p[2]) - (nx * (x->exact() - E(p[0])) + ny * (y->exact() - E(p[1]))) / nz;
    }
    return *exact_;
  }
};

Height plane_height(const Vec& a, const Vec& b, const Vec& c, const GridCoordinate& x,
                    const GridCoordinate& y) {
  const Interval ux = Interval(b[0]) - Interval(a[0]), uy = Interval(b[1]) - Interval(a[1]),
                 uz = Interval(b[2]) - Interval(a[2]);
  const Interval vx = Interval(c[0]) - Interval(a[0]), vy = Interval(c[1]) - Interval(a[1]),
                 vz = Interval(c[2]) - Interval(a[2]);
  const Interval nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  Height h;
  // nz cannot contain 0 when the exact projection is non-degenerate but its interval might: then
  // only the exact value is meaningful.
  if (certain_sign(nz).value_or(0) != 0) {
    h.approx = Interval(a[2]) -
               (nx * (x.interval() - Interval(a[0])) + ny * (y.interval() - Interval(a[1]))) / nz;
  } else {
    h.approx = Interval::largest();
  }
  h.a = &a;
  h.b = &b;
  h.c = &c;
  h.x = &x;
  h.y = &y;
  return h;
}

Height exact_height(Exact value) {
  Height h;
  h.approx = CGAL::to_interval(value);
  h.exact_ = std::move(value);
  return h;
}

bool less(const Height& p, const Height& q) {
  if (p.approx.sup() < q.approx.inf()) return true;
  if (p.approx.inf() >= q.approx.sup()) return false;
  return p.exact() < q.exact();
}

// A double close to the height, to start the search for the cells it bounds.
double estimate(const Height& h) {
  if (std::isfinite(h.approx.inf()) && std::isfinite(h.approx.sup()))
    return CGAL::to_double(h.approx);
  return CGAL::to_double(h.exact());
}

// Compares the centre height of cell k with h: the sign of centre(k) - h.
int compare_centre(const GridCoordinate& centre, const Height& h) {
  if (const auto s = certain_sign(centre.interval() - h.approx)) return *s;
  return sign(centre.exact() - h.exact());
}

// The z-span where the vertical line at (x, y) meets a triangle whose projection is degenerate (a
// vertical or degenerate triangle), if it meets it. Exact; such contacts are rare.
std::optional<std::pair<Exact, Exact>> vertical_span(const Vec& a, const Vec& b, const Vec& c,
                                                     const GridCoordinate& x,
                                                     const GridCoordinate& y) {
  const Vec* p[3] = {&a, &b, &c};
  // The two projected points farthest apart span the projected segment.
  int u = 0, v = 1;
  double best = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const double d = std::abs((*p[i])[0] - (*p[j])[0]) + std::abs((*p[i])[1] - (*p[j])[1]);
      if (d > best) best = d, u = i, v = j;
    }
  const Exact X = x.exact(), Y = y.exact();
  std::optional<Exact> lo, hi;
  auto take = [&](const Exact& z) {
    if (!lo || z < *lo) lo = z;
    if (!hi || z > *hi) hi = z;
  };
  if (best == 0) {  // all three project to one point
    if (Exact(a[0]) != X || Exact(a[1]) != Y) return std::nullopt;
    for (const Vec* q : p) take(Exact((*q)[2]));
    return std::make_pair(*lo, *hi);
  }
  if (orientation(*p[u], *p[v], x, y, FilteredCoordinate::of(x), FilteredCoordinate::of(y)) != 0) {
    return std::nullopt;  // not on the projected line
  }
  const int axis = std::abs((*p[u])[0] - (*p[v])[0]) >= std::abs((*p[u])[1] - (*p[v])[1]) ? 0 : 1;
  const Exact s = axis == 0 ? X : Y;
  for (int i = 0; i < 3; ++i) {
    const Vec& q = *p[i];
    const Vec& r = *p[(i + 1) % 3];
    const Exact sq(q[axis]), sr(r[axis]);
    if (sq == s) take(Exact(q[2]));
    if ((sq < s && s < sr) || (sr < s && s < sq))
      take(Exact(q[2]) + (s - sq) * (Exact(r[2]) - Exact(q[2])) / (sr - sq));
  }
  if (!lo) return std::nullopt;
  return std::make_pair(*lo, *hi);
}

// Range of grid indices n whose centre coordinate origin + (n + 1/2) pitch may lie in [lo, hi]:
// computed in double and widened by far more than its rounding error (the exact tests decide).
std::pair<std::int64_t, std::int64_t> index_range(double lo, double hi, double origin,
                                                  double pitch) {
  const double tlo = (lo - origin) / pitch - 0.5, thi = (hi - origin) / pitch - 0.5;
  const double slack = 1e-9 * (1.0 + std::max(std::abs(tlo), std::abs(thi)));
  return {static_cast<std::int64_t>(std::ceil(tlo - slack)),
          static_cast<std::int64_t>(std::floor(thi + slack))};
}

}  // namespace

MeshBounds bounds_of(const TriangleMesh& mesh) {
  MeshBounds b{mesh.vertices.front(), mesh.vertices.front()};
  for (const Vec& v : mesh.vertices)
    for (int a = 0; a < 3; ++a)
      b.min[a] = std::min(b.min[a], v[a]), b.max[a] = std::max(b.max[a], v[a]);
  return b;
}

VoxelGrid grid_for_resolution(const TriangleMesh& mesh, double resolution) {
  const MeshBounds b = bounds_of(mesh);
  const double longest = std::max({b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]});
  return {longest / resolution, b.min};
}

std::vector<Cell> voxelize_solid(const TriangleMesh& mesh, const VoxelGrid& grid,
                                 const VoxelizeOptions& options) {
  std::vector<Cell> cells;
  if (mesh.triangles.empty()) return cells;
  const MeshBounds bounds = bounds_of(mesh);
  // Plain variables, not structured bindings: the lambdas below capture them (clang 14 cannot).
  std::int64_t i0, i1, j0, j1, k0, k1;
  std::tie(i0, i1) = index_range(bounds.min[0], bounds.max[0], grid.origin[0], grid.pitch);
  std::tie(j0, j1) = index_range(bounds.min[1], bounds.max[1], grid.origin[1], grid.pitch);
  const std::int64_t nx = i1 - i0 + 1, ny = j1 - j0 + 1;
  std::tie(k0, k1) = index_range(bounds.min[2], bounds.max[2], grid.origin[2], grid.pitch);
  if (!(grid.pitch > 0) || nx * ny > (std::int64_t{1} << 28) || k1 - k0 > (std::int64_t{1} << 20) ||
      std::max({std::abs(i0), std::abs(i1), std::abs(j0), std::abs(j1), std::abs(k0),
                std::abs(k1)}) > kMaxCoordinate) {
    throw std::invalid_argument("voxel grid too fine for the mesh: " + std::to_string(nx) + " x " +
                                std::to_string(ny) + " columns, " + std::to_string(k1 - k0 + 1) +
                                " layers");
  }
  const double grid_cells =
      static_cast<double>(nx) * static_cast<double>(ny) * static_cast<double>(k1 - k0 + 1);
  if (grid_cells > static_cast<double>(options.max_grid_cells)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.3g", grid_cells);
    throw std::invalid_argument("the voxel grid would have " + std::string(count) + " cells (" +
                                std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                                std::to_string(k1 - k0 + 1) + "), more than the limit of " +
                                std::to_string(options.max_grid_cells));
  }
  auto column = [&](std::int64_t i, std::int64_t j) {
    return static_cast<std::size_t>((j - j0) * nx + (i - i0));
  };

  // Bucket the triangles by the columns their xy-bounding boxes may cover (two counting passes).
  const std::size_t triangle_count = mesh.triangles.size();
  std::vector<std::array<std::int64_t, 4>> covers(triangle_count);
  std::vector<std::int8_t> projected_orientation(triangle_count);
  std::vector<std::size_t> start(static_cast<std::size_t>(nx * ny) + 1, 0);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    const auto [ia, ib] = index_range(std::min({a[0], b[0], c[0]}), std::max({a[0], b[0], c[0]}),
                                      grid.origin[0], grid.pitch);
    const auto [ja, jb] = index_range(std::min({a[1], b[1], c[1]}), std::max({a[1], b[1], c[1]}),
                                      grid.origin[1], grid.pitch);
    covers[t] = {std::max(ia, i0), std::min(ib, i1), std::max(ja, j0), std::min(jb, j1)};
    for (std::int64_t j = covers[t][2]; j <= covers[t][3]; ++j)
      for (std::int64_t i = covers[t][0]; i <= covers[t][1]; ++i) ++start[column(i, j) + 1];
  }
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<std::uint32_t> bucket(start.back());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < triangle_count; ++t)
      for (std::int64_t j = covers[t][2]; j <= covers[t][3]; ++j)
        for (std::int64_t i = covers[t][0]; i <= covers[t][1]; ++i)
          bucket[fill[column(i, j)]++] = static_cast<std::uint32_t>(t);
  }

  {
    CGAL::Protect_FPU_rounding<true> guard;
    for (std::size_t t = 0; t < triangle_count; ++t) {
      const auto& tri = mesh.triangles[t];
      projected_orientation[t] = static_cast<std::int8_t>(
          orientation(mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]));
    }
  }

  // Pass 1, rows in parallel: the runs [k_first, k_last] of filled cells of every column.
  struct Run {
    std::int64_t i, first, last;
  };
  std::vector<std::vector<Run>> row_runs(static_cast<std::size_t>(ny));
  std::atomic<std::int64_t> rows_done{0};
  const unsigned threads =
      std::max(1u, std::min<unsigned>(options.threads, static_cast<unsigned>(ny)));
  struct Buffers {
    std::vector<Height> crossings, touches;
    std::vector<std::pair<Height, Height>> spans;
    std::vector<std::pair<std::int64_t, std::int64_t>> runs;
  };
  std::vector<Buffers> buffers(threads);
  voxplan::detail::parallel_for(
      static_cast<std::size_t>(ny), threads, [&](std::size_t row, std::size_t worker) {
        Buffers& own = buffers[worker];
        auto& crossings = own.crossings;
        auto& touches = own.touches;
        auto& spans = own.spans;
        auto& runs = own.runs;
        const std::int64_t j = j0 + static_cast<std::int64_t>(row);
        CGAL::Protect_FPU_rounding<true> guard;  // intervals below need rounding towards +infinity
        std::vector<Run>& out = row_runs[static_cast<std::size_t>(j - j0)];
        const GridCoordinate y{grid.origin[1], grid.pitch, j, {}};
        const FilteredCoordinate fy = FilteredCoordinate::of(y);
        for (std::int64_t i = i0; i <= i1; ++i) {
          const std::size_t col = column(i, j);
          if (start[col] == start[col + 1]) continue;
          const GridCoordinate x{grid.origin[0], grid.pitch, i, {}};
          const FilteredCoordinate fx = FilteredCoordinate::of(x);
          crossings.clear();
          touches.clear();
          spans.clear();
          for (std::size_t e = start[col]; e < start[col + 1]; ++e) {
            const auto& tri = mesh.triangles[bucket[e]];
            const Vec &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]],
                      &c = mesh.vertices[tri[2]];
            const int ot = projected_orientation[bucket[e]];
            if (ot == 0) {
              if (auto span = vertical_span(a, b, c, x, y))
                spans.emplace_back(exact_height(span->first), exact_height(span->second));
              continue;
            }
            const int r1 = orientation(a, b, x, y, fx, fy);
            if (r1 == -ot) continue;
            const int r2 = orientation(b, c, x, y, fx, fy);
            if (r2 == -ot) continue;
            const int r3 = orientation(c, a, x, y, fx, fy);
            if (r3 == -ot) continue;
            const Height h = plane_height(a, b, c, x, y);
            touches.push_back(h);
            if (perturbed(r1, a, b) == ot && perturbed(r2, b, c) == ot && perturbed(r3, c, a) == ot)
              crossings.push_back(h);
          }
          if (crossings.size() % 2 != 0) {
            throw NotASolid("the ray of column (" + std::to_string(i) + ", " + std::to_string(j) +
                            ") crosses the mesh an odd number of times: the mesh is not closed");
          }
          std::sort(crossings.begin(), crossings.end(), less);
          for (std::size_t k = 0; k < crossings.size(); k += 2)
            spans.emplace_back(crossings[k], crossings[k + 1]);
          for (const Height& t : touches) spans.emplace_back(t, t);

          // Cells whose centre lies in a span [lo, hi].
          runs.clear();
          for (const auto& [lo, hi] : spans) {
            const double guess_lo = std::floor((estimate(lo) - grid.origin[2]) / grid.pitch - 0.5);
            GridCoordinate z{grid.origin[2], grid.pitch, static_cast<std::int64_t>(guess_lo), {}};
            while (compare_centre(z, lo) < 0) z = {z.origin, z.pitch, z.n + 1, {}};
            for (;;) {
              const GridCoordinate below{z.origin, z.pitch, z.n - 1, {}};
              if (compare_centre(below, lo) < 0) break;
              z = below;
            }
            const std::int64_t first = z.n;
            const double guess_hi = std::floor((estimate(hi) - grid.origin[2]) / grid.pitch - 0.5);
            GridCoordinate w{grid.origin[2],
                             grid.pitch,
                             std::max(first, static_cast<std::int64_t>(guess_hi)),
                             {}};
            while (w.n >= first && compare_centre(w, hi) > 0) w = {w.origin, w.pitch, w.n - 1, {}};
            for (;;) {
              const GridCoordinate above{w.origin, w.pitch, w.n + 1, {}};
              if (compare_centre(above, hi) > 0) break;
              w = above;
            }
            if (w.n >= first) runs.emplace_back(first, w.n);
          }
          std::sort(runs.begin(), runs.end());
          for (const auto& [first, last] : runs) {  // merge overlapping and touching runs
            if (!out.empty() && out.back().i == i && first <= out.back().last + 1) {
              out.back().last = std::max(out.back().last, last);
            } else {
              out.push_back({i, first, last});
            }
          }
        }
        const std::int64_t done = ++rows_done;
        if (worker == 0 && options.progress && (done % 16 == 0 || done == ny)) {
          options.progress(static_cast<double>(done) / static_cast<double>(ny));
        }
      });

  // Pass 2: the cells, row by row (deterministic whatever the number of threads).
  std::size_t total = 0;
  for (const auto& row : row_runs)
    for (const Run& r : row) total += static_cast<std::size_t>(r.last - r.first + 1);
  cells.reserve(total);
  for (std::int64_t j = j0; j <= j1; ++j) {
    for (const Run& r : row_runs[static_cast<std::size_t>(j - j0)]) {
      for (std::int64_t k = r.first; k <= r.last; ++k) {
        cells.push_back({static_cast<std::int32_t>(r.i), static_cast<std::int32_t>(j),
                         static_cast<std::int32_t>(k)});
      }
    }
  }
  return cells;
}

}  // namespace voxplan::geometry
