// Index from lattice cells to 32-bit ids: a flat array over the bounding box when the cells fill it
// densely enough, an open-addressing hash table (linear probing, load <= 1/2) otherwise.
// Undocumented helper of Configuration; not part of the public API.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "voxplan/geometry/lattice.hpp"

namespace voxplan::geometry::detail {

class CellIndex {
 public:
  static constexpr std::uint32_t kAbsent = 0xFFFFFFFFu;
  /// The dense layout is used while the bounding box holds at most this many cells per voxel.
  static constexpr std::uint64_t kMaxDenseCellsPerVoxel = 8;

  /// Prepares an index for `cells` (all within limits), choosing the layout. O(n).
  void prepare(std::span<const Cell> cells) {
    dense_.clear();
    keys_.clear();
    values_.clear();
    size_ = 0;
    if (cells.empty()) {
      reserve_hashed(0);
      return;
    }
    lo_ = hi_ = cells.front();
    for (const Cell& c : cells) {
      lo_ = {std::min(lo_.x, c.x), std::min(lo_.y, c.y), std::min(lo_.z, c.z)};
      hi_ = {std::max(hi_.x, c.x), std::max(hi_.y, c.y), std::max(hi_.z, c.z)};
    }
    sx_ = static_cast<std::uint64_t>(hi_.x - lo_.x) + 1;
    sy_ = static_cast<std::uint64_t>(hi_.y - lo_.y) + 1;
    const std::uint64_t sz = static_cast<std::uint64_t>(hi_.z - lo_.z) + 1;
    const std::uint64_t volume = sx_ * sy_ * sz;  // < 2^63: each side < 2^21
    if (volume <= kMaxDenseCellsPerVoxel * cells.size() + 4096) {
      dense_.assign(volume, kAbsent);
    } else {
      reserve_hashed(cells.size());
    }
  }

  /// Inserts `cell -> value` unless present; returns the value stored for the cell.
  /// @pre prepare() was called with a list containing `cell`. Expected O(1).
  std::uint32_t insert(const Cell& cell, std::uint32_t value) {
    if (!dense_.empty()) {
      std::uint32_t& slot = dense_[offset(cell)];
      if (slot == kAbsent) {
        slot = value;
        ++size_;
      }
      return slot;
    }
    const std::uint64_t key = pack(cell);
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmptyKey) {
        keys_[i] = key;
        values_[i] = value;
        ++size_;
        return value;
      }
    }
  }

  /// The id stored for `cell`, or kAbsent (also for any cell outside the coordinate limits).
  /// O(1) in the dense layout, expected O(1) hashed.
  std::uint32_t find(const Cell& cell) const {
    if (!dense_.empty()) {
      if (cell.x < lo_.x || cell.y < lo_.y || cell.z < lo_.z || cell.x > hi_.x || cell.y > hi_.y ||
          cell.z > hi_.z) {
        return kAbsent;
      }
      return dense_[offset(cell)];
    }
    if (keys_.empty() || !is_within_limits(cell)) return kAbsent;
    const std::uint64_t key = pack(cell);
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmptyKey) return kAbsent;
    }
  }

  std::size_t size() const { return size_; }
  bool is_dense() const { return !dense_.empty(); }

 private:
  // pack() uses 63 bits, so all-ones never occurs as a key.
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};

  void reserve_hashed(std::size_t n) {
    std::size_t capacity = 16;
    while (capacity < 2 * n) capacity *= 2;
    keys_.assign(capacity, kEmptyKey);
    values_.assign(capacity, kAbsent);
    mask_ = capacity - 1;
  }
  std::size_t offset(const Cell& c) const {
    return static_cast<std::size_t>(
        (static_cast<std::uint64_t>(c.z - lo_.z) * sy_ + static_cast<std::uint64_t>(c.y - lo_.y)) *
            sx_ +
        static_cast<std::uint64_t>(c.x - lo_.x));
  }
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & mask_;
  }

  // Dense layout.
  std::vector<std::uint32_t> dense_;
  Cell lo_, hi_;
  std::uint64_t sx_ = 0, sy_ = 0;
  // Hashed layout.
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace voxplan::geometry::detail
