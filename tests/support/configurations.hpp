// Test helpers: hand-made and random configurations, and an exhaustive search for valid orders.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <unordered_map>
#include <vector>

#include "voxplan/geometry/configuration.hpp"

namespace voxplan::testing {

using geometry::Cell;

/// All cells of the box [x0, x0+sx) x [y0, y0+sy) x [z0, z0+sz), in (z, y, x) order.
inline std::vector<Cell> box(int x0, int y0, int z0, int sx, int sy, int sz) {
  std::vector<Cell> cells;
  for (int z = z0; z < z0 + sz; ++z)
    for (int y = y0; y < y0 + sy; ++y)
      for (int x = x0; x < x0 + sx; ++x) cells.push_back({x, y, z});
  return cells;
}

/// A one-voxel pedestal and its top, (3, 3, 6) and (3, 3, 7), on a cross of four one-voxel arms at
/// z = 5 on a column (the soak's target 2669 in small, 11 voxels): no crane stance of the pedestal
/// or its top has a stance beside it a cargo robot can stand on, so the crane relays
/// (docs/robot-model.md).
inline std::vector<Cell> pedestal() {
  std::vector<Cell> cells = box(3, 3, 1, 1, 1, 5);
  for (const Cell& c :
       {Cell{2, 3, 5}, Cell{4, 3, 5}, Cell{3, 2, 5}, Cell{3, 4, 5}, Cell{3, 3, 6}, Cell{3, 3, 7}})
    cells.push_back(c);
  return cells;
}

/// Concatenation of cell lists.
inline std::vector<Cell> join(std::vector<Cell> a, const std::vector<Cell>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// `cells` without the cells of `removed`.
inline std::vector<Cell> minus(const std::vector<Cell>& cells, const std::vector<Cell>& removed) {
  std::vector<Cell> result;
  for (const Cell& c : cells) {
    bool keep = true;
    for (const Cell& r : removed) keep = keep && !(c == r);
    if (keep) result.push_back(c);
  }
  return result;
}

/// A random grounded configuration of `size` voxels inside [0, extent)^2 x [1, extent]: grown from
/// a few cells on the base by adding random face neighbours (sideways and downwards too, so it has
/// overhangs and hanging parts). Deterministic for a given generator state.
inline std::vector<Cell> random_grounded_cells(std::mt19937_64& rng, std::size_t size, int extent) {
  std::uniform_int_distribution<int> coordinate(0, extent - 1);
  std::uniform_int_distribution<int> direction(0, 5);
  std::vector<Cell> cells;
  auto contains = [&](const Cell& c) {
    for (const Cell& d : cells)
      if (d == c) return true;
    return false;
  };
  const int seeds = 1 + static_cast<int>(rng() % 3);
  for (int i = 0; i < seeds && cells.size() < size; ++i) {
    const Cell c{coordinate(rng), coordinate(rng), 1};
    if (!contains(c)) cells.push_back(c);
  }
  for (int attempts = 0; cells.size() < size && attempts < 100000; ++attempts) {
    const Cell from = cells[rng() % cells.size()];
    const Cell c = geometry::neighbour(from, geometry::kDirections[direction(rng)]);
    if (c.x < 0 || c.y < 0 || c.x >= extent || c.y >= extent || c.z < 1 || c.z > extent) continue;
    if (!contains(c)) cells.push_back(c);
  }
  return cells;
}

/// A random grounded configuration rich in hanging parts: one to three posts rise from the base; a
/// random walk at each post's top lays a beam; further random walks hang from the beams, going
/// sideways and down only. Hanging slices are unreachable from the ground until flipped (§III.A).
inline std::vector<Cell> random_hanging_cells(std::mt19937_64& rng, std::size_t size, int extent) {
  std::uniform_int_distribution<int> coordinate(0, extent - 1);
  std::uniform_int_distribution<int> height(2, extent);
  std::vector<Cell> cells;
  auto contains = [&](const Cell& c) {
    for (const Cell& d : cells)
      if (d == c) return true;
    return false;
  };
  auto add = [&](const Cell& c) {
    if (cells.size() >= size || c.x < 0 || c.y < 0 || c.x >= extent || c.y >= extent || c.z < 1 ||
        c.z > extent || contains(c))
      return false;
    cells.push_back(c);
    return true;
  };
  std::vector<Cell> tops;
  const int posts = 1 + static_cast<int>(rng() % 3);
  for (int p = 0; p < posts; ++p) {
    const int x = coordinate(rng), y = coordinate(rng), h = height(rng);
    for (int z = 1; z <= h; ++z) add({x, y, z});
    tops.push_back({x, y, h});
  }
  std::vector<Cell> beam = tops;
  for (int step = 0; step < static_cast<int>(size) && cells.size() < size; ++step) {
    const Cell from = beam[rng() % beam.size()];
    const Cell c = geometry::neighbour(from, geometry::kLayerDirections[rng() % 4]);
    if (add(c)) beam.push_back(c);
  }
  std::vector<Cell> hanging = beam;
  static constexpr geometry::Direction kDown[] = {
      geometry::Direction::minus_x, geometry::Direction::plus_x,  geometry::Direction::minus_y,
      geometry::Direction::plus_y,  geometry::Direction::minus_z, geometry::Direction::minus_z};
  for (int attempts = 0; cells.size() < size && attempts < 100000; ++attempts) {
    const Cell from = hanging[rng() % hanging.size()];
    const Cell c = geometry::neighbour(from, kDown[rng() % 6]);
    if (add(c)) hanging.push_back(c);
  }
  return cells;
}

/// Decides by exhaustive search (memoised over placed subsets) whether any valid order exists:
/// every placement attached (to a placed voxel or the base) and never between two occupied cells
/// along an axis. Independent of the engine. @pre at most 20 voxels.
inline bool has_valid_order(const std::vector<Cell>& cells) {
  const std::size_t n = cells.size();
  auto index_of = [&](const Cell& c) -> int {
    for (std::size_t i = 0; i < n; ++i)
      if (cells[i] == c) return static_cast<int>(i);
    return -1;
  };
  // For each voxel and direction: neighbour index, -1 for empty, -2 for the base.
  std::vector<std::array<int, 6>> next(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 6; ++d) {
      const Cell c = geometry::neighbour(cells[i], geometry::kDirections[d]);
      next[i][d] = c.z == 0 ? -2 : index_of(c);
    }
  std::vector<std::int8_t> memo(std::size_t{1} << n, -1);  // -1 unknown, 0 dead end, 1 completable
  std::function<bool(std::uint32_t)> solve = [&](std::uint32_t placed) -> bool {
    if (placed == (std::uint32_t{1} << n) - 1) return true;
    if (memo[placed] != -1) return memo[placed] == 1;
    auto occupied = [&](int k) { return k == -2 || (k >= 0 && (placed >> k & 1u)); };
    bool ok = false;
    for (std::size_t i = 0; i < n && !ok; ++i) {
      if (placed >> i & 1u) continue;
      bool attached = false, tight = false;
      for (int a = 0; a < 3; ++a) {
        const bool low = occupied(next[i][2 * a]), high = occupied(next[i][2 * a + 1]);
        tight = tight || (low && high);
        attached = attached || low || high;
      }
      if (attached && !tight) ok = solve(placed | (std::uint32_t{1} << i));
    }
    memo[placed] = ok ? 1 : 0;
    return ok;
  };
  return solve(0);
}

}  // namespace voxplan::testing
