// Exact integer lattice types: cells of the cubic voxel grid, axes, the six face directions and
// faces.
//
// All arithmetic is on 32-bit integers, so every geometric decision of the build-order engine is
// exact. Coordinates are bounded by `kMaxCoordinate` so that a cell packs losslessly into 64 bits
// (see `pack`), which is what the hash index of `Configuration` relies on.
#pragma once

#include <array>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <string>

namespace voxplan::geometry {

/// Largest absolute coordinate accepted on any axis (2^20 - 1). Cells beyond it are rejected by
/// `Configuration` with a clear error; the bound keeps `pack` injective.
inline constexpr std::int32_t kMaxCoordinate = (1 << 20) - 1;

/// A cell of the cubic lattice: the unit cube [x, x+1] x [y, y+1] x [z, z+1]. The base plane is z =
/// 0; structure voxels have z >= 1.
struct Cell {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int32_t z = 0;

  friend constexpr bool operator==(const Cell&, const Cell&) = default;
  /// Lexicographic on (z, y, x): the order the paper uses for ties and for its sorted baseline
  /// (§IV).
  friend constexpr std::strong_ordering operator<=>(const Cell& a, const Cell& b) {
    if (auto c = a.z <=> b.z; c != 0) return c;
    if (auto c = a.y <=> b.y; c != 0) return c;
    return a.x <=> b.x;
  }
  friend constexpr Cell operator+(const Cell& a, const Cell& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
  }
  friend constexpr Cell operator-(const Cell& a, const Cell& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
  }
};

/// The L1 (Manhattan) distance between two cells. O(1).
constexpr int manhattan_distance(const Cell& a, const Cell& b) {
  const Cell d = a - b;
  return (d.x < 0 ? -d.x : d.x) + (d.y < 0 ? -d.y : d.y) + (d.z < 0 ? -d.z : d.z);
}

/// The three lattice axes.
enum class Axis : std::uint8_t { x = 0, y = 1, z = 2 };
inline constexpr std::array<Axis, 3> kAxes = {Axis::x, Axis::y, Axis::z};

/// The six face directions. The numbering is 2 * axis + (positive ? 1 : 0), so `opposite(d)` is
/// `d ^ 1` and the directions of one axis are adjacent.
enum class Direction : std::uint8_t {
  minus_x = 0,
  plus_x = 1,
  minus_y = 2,
  plus_y = 3,
  minus_z = 4,
  plus_z = 5,
};
inline constexpr std::array<Direction, 6> kDirections = {Direction::minus_x, Direction::plus_x,
                                                         Direction::minus_y, Direction::plus_y,
                                                         Direction::minus_z, Direction::plus_z};
/// The four directions within a z-layer (4-connectivity of the slice graph, §III.A).
inline constexpr std::array<Direction, 4> kLayerDirections = {
    Direction::minus_x, Direction::plus_x, Direction::minus_y, Direction::plus_y};

/// Index 0..5 of a direction, for tables indexed by direction.
constexpr int index(Direction d) { return static_cast<int>(d); }
/// Index 0..2 of an axis.
constexpr int index(Axis a) { return static_cast<int>(a); }
/// The axis a direction runs along.
constexpr Axis axis_of(Direction d) { return static_cast<Axis>(index(d) >> 1); }
/// True for the +x, +y, +z directions.
constexpr bool is_positive(Direction d) { return (index(d) & 1) != 0; }
/// The reverse direction.
constexpr Direction opposite(Direction d) { return static_cast<Direction>(index(d) ^ 1); }
/// The direction along `axis` with the given sign.
constexpr Direction direction(Axis axis, bool positive) {
  return static_cast<Direction>(2 * index(axis) + (positive ? 1 : 0));
}

/// The unit offset of a direction: a table look-up (the searches take one for every foot of every
/// pose they generate).
constexpr Cell offset(Direction d) {
  constexpr std::array<Cell, 6> kOffsets{
      {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};
  return kOffsets[static_cast<std::size_t>(index(d))];
}

/// The face-adjacent cell of `c` in direction `d`.
constexpr Cell neighbour(const Cell& c, Direction d) { return c + offset(d); }

/// Coordinate of `c` along `axis`.
constexpr std::int32_t coordinate(const Cell& c, Axis axis) {
  return axis == Axis::x ? c.x : axis == Axis::y ? c.y : c.z;
}

/// A face of a cell: the side of `cell` whose outward normal is `normal`. The face is shared with
/// the cell `neighbour(cell, normal)`.
struct Face {
  Cell cell;
  Direction normal = Direction::plus_z;
  friend constexpr bool operator==(const Face&, const Face&) = default;
  /// The cell on the other side of the face.
  constexpr Cell outside() const { return neighbour(cell, normal); }
};

/// True if every coordinate of `c` lies within [-kMaxCoordinate, kMaxCoordinate].
constexpr bool is_within_limits(const Cell& c) {
  auto ok = [](std::int32_t v) { return v >= -kMaxCoordinate && v <= kMaxCoordinate; };
  return ok(c.x) && ok(c.y) && ok(c.z);
}

/// Packs a cell within limits into a unique 64-bit key (21 bits per axis, offset binary).
/// @pre is_within_limits(c). O(1).
constexpr std::uint64_t pack(const Cell& c) {
  constexpr std::uint64_t bias = std::uint64_t{1} << 20;
  constexpr std::uint64_t mask = (std::uint64_t{1} << 21) - 1;
  return ((static_cast<std::uint64_t>(c.x) + bias) & mask) |
         (((static_cast<std::uint64_t>(c.y) + bias) & mask) << 21) |
         (((static_cast<std::uint64_t>(c.z) + bias) & mask) << 42);
}

/// Hash of a cell for unordered containers: its packed form times a 64-bit odd constant
/// (Fibonacci hashing), so nearby cells spread over the buckets. O(1).
struct CellHash {
  std::size_t operator()(const Cell& c) const noexcept {
    return static_cast<std::size_t>(pack(c) * 0x9E3779B97F4A7C15ULL);
  }
};

/// An axis-aligned box of cells, `lo` to `hi` inclusive, and the numbering of its cells (x
/// fastest, then y, then z) that dense per-cell arrays are indexed by: the structure's occupancy,
/// the reservation table's timelines, SOLL-E stance keys, the order verifier's cell table. The
/// default box is empty. Every member is O(1).
class CellBox {
 public:
  constexpr CellBox() = default;
  /// The box from `lo` to `hi`; empty if hi < lo on some axis.
  constexpr CellBox(const Cell& lo, const Cell& hi)
      : lo_(lo), hi_(hi), nx_(side(lo.x, hi.x)), ny_(side(lo.y, hi.y)), nz_(side(lo.z, hi.z)) {}

  constexpr const Cell& lo() const { return lo_; }
  constexpr const Cell& hi() const { return hi_; }
  /// True if `c` lies in the box: each coordinate's offset from lo, taken unsigned, is below the
  /// side (one comparison per axis; a coordinate below lo wraps around to a large offset).
  constexpr bool contains(const Cell& c) const {
    return static_cast<std::uint64_t>(std::int64_t{c.x} - lo_.x) <
               static_cast<std::uint64_t>(nx_) &&
           static_cast<std::uint64_t>(std::int64_t{c.y} - lo_.y) <
               static_cast<std::uint64_t>(ny_) &&
           static_cast<std::uint64_t>(std::int64_t{c.z} - lo_.z) < static_cast<std::uint64_t>(nz_);
  }
  /// The cells of the box.
  constexpr std::size_t size() const { return static_cast<std::size_t>(nx_ * ny_ * nz_); }
  /// The number of `c` among the box's cells, in [0, size()). @pre contains(c).
  constexpr std::size_t index(const Cell& c) const {
    return static_cast<std::size_t>(((c.z - lo_.z) * ny_ + (c.y - lo_.y)) * nx_ + (c.x - lo_.x));
  }

 private:
  static constexpr std::int64_t side(std::int32_t lo, std::int32_t hi) {
    return hi < lo ? 0 : std::int64_t{hi} - lo + 1;
  }
  Cell lo_{0, 0, 0}, hi_{-1, -1, -1};
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0;
};

/// "(x, y, z)", for messages.
std::string to_string(const Cell& c);
/// "+x", "-z", ...
std::string to_string(Direction d);

}  // namespace voxplan::geometry
