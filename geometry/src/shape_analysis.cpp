#include "voxplan/geometry/shape_analysis.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "voxplan/geometry/connectivity.hpp"

namespace voxplan::geometry {

namespace {

constexpr std::int32_t kSky = std::numeric_limits<std::int32_t>::max() / 2;

// Union-find with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t find(std::size_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<std::size_t> parent_;
  std::vector<std::size_t> size_;
};

struct EmptyInterval {
  std::int32_t low;
  std::int32_t high;  // kSky for the interval open to the sky
};

struct Column {
  std::int32_t x;
  std::int32_t y;
  std::size_t first_interval;
  std::size_t interval_count;
};

// Euler characteristic of the voxel-centre cubical complex of `configuration`, and of its z = 1
// layer.
struct EulerCounts {
  std::int64_t solid = 0;
  std::int64_t bottom_layer = 0;
};

EulerCounts euler_counts(const Configuration& configuration) {
  EulerCounts result;
  auto has = [&](VoxelId v) { return v != kNoVoxel; };
  auto step = [&](VoxelId v, Direction d) {
    return has(v) ? configuration.neighbour(v, d) : kNoVoxel;
  };
  std::int64_t vertices = 0, edges = 0, squares = 0, cubes = 0;
  std::int64_t layer_vertices = 0, layer_edges = 0, layer_squares = 0;
  for (VoxelId v = 0; v < configuration.size(); ++v) {
    const bool bottom = configuration.cell(v).z == 1;
    const VoxelId px = step(v, Direction::plus_x), py = step(v, Direction::plus_y),
                  pz = step(v, Direction::plus_z);
    const VoxelId pxy = step(px, Direction::plus_y), pxz = step(px, Direction::plus_z),
                  pyz = step(py, Direction::plus_z), pxyz = step(pxy, Direction::plus_z);
    ++vertices;
    edges += has(px) + has(py) + has(pz);
    const bool square_xy = has(px) && has(py) && has(pxy);
    squares += square_xy + (has(px) && has(pz) && has(pxz)) + (has(py) && has(pz) && has(pyz));
    cubes += square_xy && has(pz) && has(pxz) && has(pyz) && has(pxyz);
    if (bottom) {
      ++layer_vertices;
      layer_edges += has(px) + has(py);
      layer_squares += square_xy;
    }
  }
  result.solid = vertices - edges + squares - cubes;
  result.bottom_layer = layer_vertices - layer_edges + layer_squares;
  return result;
}

// The empty space of a configuration above the base, as maximal empty z-intervals per occupied
// (x, y) column, joined into components by a union-find; every column beside an unoccupied column
// or open to the sky belongs to the outside. With `connectivity` faces, intervals of the four
// face-neighbouring columns join when they overlap in z; with faces_edges_corners, those of the
// eight neighbouring columns join when they overlap or touch.
class EmptySpace {
 public:
  EmptySpace(const Configuration& configuration, EmptyConnectivity connectivity);

  /// Calls visit(column, interval, low, high) for every interval inside a cavity, with a number
  /// naming its cavity (dense, in the order first met).
  template <class Visit>
  std::size_t for_each_cavity_interval(Visit&& visit) {
    const std::size_t outside_root = sets_.find(outside());
    std::vector<std::size_t> cavity_of_root(intervals_.size() + 1, SIZE_MAX);
    std::size_t cavities = 0;
    for (const Column& column : columns_) {
      for (std::size_t i = column.first_interval; i < column.first_interval + column.interval_count;
           ++i) {
        const std::size_t root = sets_.find(i);
        if (root == outside_root) continue;
        if (cavity_of_root[root] == SIZE_MAX) cavity_of_root[root] = cavities++;
        visit(column, intervals_[i], cavity_of_root[root]);
      }
    }
    return cavities;
  }

 private:
  std::size_t outside() const { return intervals_.size(); }

  std::vector<Column> columns_;
  std::vector<EmptyInterval> intervals_;
  DisjointSets sets_{0};
};

EmptySpace::EmptySpace(const Configuration& configuration, EmptyConnectivity connectivity) {
  const std::size_t n = configuration.size();
  // Columns of the footprint: voxels bucketed by (x, y) with a counting pass, each bucket sorted by
  // z (already sorted when the input is in (z, y, x) order). Then the empty intervals of each
  // column.
  detail::CellIndex column_index;
  {
    std::vector<Cell> footprint;
    footprint.reserve(n);
    for (const Cell& c : configuration.cells()) footprint.push_back({c.x, c.y, 0});
    column_index.prepare(footprint);
  }
  std::vector<std::uint32_t> column_of(n);
  for (VoxelId v = 0; v < n; ++v) {
    const Cell& c = configuration.cell(v);
    const auto next = static_cast<std::uint32_t>(columns_.size());
    column_of[v] = column_index.insert({c.x, c.y, 0}, next);
    if (column_of[v] == next) columns_.push_back({c.x, c.y, 0, 0});
  }
  std::vector<std::size_t> bucket_start(columns_.size() + 1, 0);
  for (VoxelId v = 0; v < n; ++v) ++bucket_start[column_of[v] + 1];
  for (std::size_t k = 0; k < columns_.size(); ++k) bucket_start[k + 1] += bucket_start[k];
  std::vector<std::int32_t> heights(n);
  {
    std::vector<std::size_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (VoxelId v = 0; v < n; ++v) heights[fill[column_of[v]]++] = configuration.cell(v).z;
  }
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const auto first = heights.begin() + static_cast<std::ptrdiff_t>(bucket_start[k]);
    const auto last = heights.begin() + static_cast<std::ptrdiff_t>(bucket_start[k + 1]);
    if (!std::is_sorted(first, last)) std::sort(first, last);
    columns_[k].first_interval = intervals_.size();
    std::int32_t next_empty = 1;
    for (auto it = first; it != last; ++it) {
      if (*it > next_empty) intervals_.push_back({next_empty, *it - 1});
      next_empty = *it + 1;
    }
    intervals_.push_back({next_empty, kSky});
    columns_[k].interval_count = intervals_.size() - columns_[k].first_interval;
  }

  const bool diagonal = connectivity == EmptyConnectivity::faces_edges_corners;
  // Intervals touching in z (low <= high + 1) are edge- or corner-adjacent; face-adjacent ones
  // overlap.
  const std::int32_t reach = diagonal ? 1 : 0;
  sets_ = DisjointSets(intervals_.size() + 1);
  for (const Column& column : columns_) {
    const std::size_t top = column.first_interval + column.interval_count - 1;
    sets_.unite(top, outside());
    bool beside_open_column = false;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        if ((dx == 0 && dy == 0) || (!diagonal && dx != 0 && dy != 0)) continue;
        const std::uint32_t other = column_index.find({column.x + dx, column.y + dy, 0});
        if (other == detail::CellIndex::kAbsent) {
          beside_open_column = true;
          continue;
        }
        // Each unordered pair of neighbouring columns is scanned once.
        if (std::make_pair(dx, dy) < std::make_pair(0, 0)) continue;
        const Column& b = columns_[other];
        std::size_t j = b.first_interval;
        const std::size_t b_end = b.first_interval + b.interval_count;
        for (std::size_t i = column.first_interval; i <= top; ++i) {
          const EmptyInterval& ia = intervals_[i];
          while (j < b_end && intervals_[j].high < ia.low - reach) ++j;
          for (std::size_t k = j; k < b_end && intervals_[k].low <= ia.high + reach; ++k)
            sets_.unite(i, k);
        }
      }
    }
    if (beside_open_column) {
      for (std::size_t i = column.first_interval; i <= top; ++i) sets_.unite(i, outside());
    }
  }
}

}  // namespace

ShapeAnalysis analyse_shape(const Configuration& configuration) {
  ShapeAnalysis result;
  const std::size_t n = configuration.size();

  for (VoxelId v = 0; v < n; ++v) {
    const Cell& c = configuration.cell(v);
    if (c.z >= 2 && configuration.neighbour(v, Direction::minus_z) == kNoVoxel) {
      result.overhangs.push_back(v);
    }
  }
  std::sort(result.overhangs.begin(), result.overhangs.end(),
            [&](VoxelId a, VoxelId b) { return configuration.cell(a) < configuration.cell(b); });

  // Cavities: interval components not joined to the outside.
  EmptySpace space(configuration, EmptyConnectivity::faces_edges_corners);
  std::vector<Cell> representatives;
  space.for_each_cavity_interval(
      [&](const Column& column, const EmptyInterval& interval, std::size_t cavity) {
        const Cell lowest{column.x, column.y, interval.low};
        if (cavity == representatives.size()) {
          representatives.push_back(lowest);
        } else {
          representatives[cavity] = std::min(representatives[cavity], lowest);
        }
        result.cavity_cells += static_cast<std::uint64_t>(interval.high - interval.low + 1);
      });
  std::sort(representatives.begin(), representatives.end());
  result.sealed_cavities = representatives.size();
  result.cavity_representatives = std::move(representatives);

  // Betti numbers of the solid S ∪ B (voxels and base): chi(S ∪ B) = chi(S) + chi(B) - chi(L1)
  // because the cells of the complex joining the base to the layer z = 1 mirror that layer.
  const EulerCounts euler = euler_counts(configuration);
  result.euler_characteristic = euler.solid + 1 - euler.bottom_layer;
  const auto components = 1 + static_cast<std::int64_t>(
                                  analyse_grounded_connectivity(configuration).floating_components);
  result.through_holes =
      components + static_cast<std::int64_t>(result.sealed_cavities) - result.euler_characteristic;
  return result;
}

std::vector<Cell> enclosed_cells(const Configuration& configuration,
                                 EmptyConnectivity connectivity) {
  std::vector<Cell> cells;
  EmptySpace space(configuration, connectivity);
  space.for_each_cavity_interval(
      [&](const Column& column, const EmptyInterval& interval, std::size_t) {
        for (std::int32_t z = interval.low; z <= interval.high; ++z)
          cells.push_back({column.x, column.y, z});
      });
  std::sort(cells.begin(), cells.end());
  return cells;
}

}  // namespace voxplan::geometry
