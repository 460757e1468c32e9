// A target configuration: a finite set of voxels standing on the base plane z = 0.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "voxplan/error.hpp"
#include "voxplan/geometry/detail/cell_index.hpp"
#include "voxplan/geometry/lattice.hpp"

namespace voxplan::geometry {

/// Dense id of a voxel of a Configuration, 0 .. size()-1.
using VoxelId = std::uint32_t;
/// "No voxel here" in neighbour tables.
inline constexpr VoxelId kNoVoxel = detail::CellIndex::kAbsent;

/// Thrown when a voxel set is not a valid configuration (duplicate cell, z < 1, out of limits).
/// The message names the offending cell.
class InvalidConfiguration : public Error {
 public:
  using Error::Error;
};

/// Axis-aligned integer bounding box, inclusive on both ends.
struct BoundingBox {
  Cell min;
  Cell max;
};

/// A set of voxels (cells with z >= 1) on the base plane z = 0, with an O(1) cell index and a
/// face-neighbour table, so that every later algorithm touches each voxel a constant number of
/// times.
///
/// Voxels keep the order they were given in: `cell(id)` is the id-th input cell.
class Configuration {
 public:
  Configuration() = default;

  /// Builds the configuration, its cell index (a flat array over the bounding box when the voxels
  /// fill at least 1/8 of it, a hash table otherwise) and its neighbour table.
  /// @throws InvalidConfiguration naming the first cell that is duplicated, has z < 1, or lies
  ///         outside +/-kMaxCoordinate.
  /// Complexity: expected O(n) for n voxels.
  explicit Configuration(std::vector<Cell> voxels);

  /// Number of voxels.
  std::size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }

  /// The cell of voxel `id`. @pre id < size().
  const Cell& cell(VoxelId id) const { return cells_[id]; }
  /// All cells, indexed by VoxelId.
  std::span<const Cell> cells() const { return cells_; }

  /// The id of the voxel at `c`, or kNoVoxel. Expected O(1).
  VoxelId find(const Cell& c) const { return index_.find(c); }
  /// True if `c` is a voxel of the configuration. Expected O(1).
  bool contains(const Cell& c) const { return find(c) != kNoVoxel; }

  /// The voxel face-adjacent to `id` in direction `d`, or kNoVoxel. O(1) (a table look-up).
  VoxelId neighbour(VoxelId id, Direction d) const { return neighbours_[id][index(d)]; }

  /// True if the cell adjacent to voxel `id` in direction `d` is solid: a voxel, or the base plane
  /// (below a voxel at z = 1).
  bool is_solid_beside(VoxelId id, Direction d) const {
    return neighbour(id, d) != kNoVoxel || (d == Direction::minus_z && cells_[id].z == 1);
  }

  /// Bounding box of the voxels. @pre !empty().
  BoundingBox bounding_box() const;

 private:
  std::vector<Cell> cells_;
  std::vector<std::array<VoxelId, 6>> neighbours_;
  detail::CellIndex index_;
};

}  // namespace voxplan::geometry
