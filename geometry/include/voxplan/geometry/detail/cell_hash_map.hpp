// Open-addressing hash map from packed lattice cells to 32-bit ids (linear probing, power-of-two
// capacity, load factor <= 1/2). Undocumented helper of Configuration; not part of the public API.
#pragma once

#include <cstdint>
#include <vector>

#include "voxplan/geometry/lattice.hpp"

namespace voxplan::geometry::detail {

class CellHashMap {
 public:
  static constexpr std::uint32_t kAbsent = 0xFFFFFFFFu;

  /// Prepares room for `n` keys without rehashing. O(n).
  void reserve(std::size_t n) {
    std::size_t capacity = 16;
    while (capacity < 2 * n) capacity *= 2;
    keys_.assign(capacity, kEmptyKey);
    values_.assign(capacity, kAbsent);
    mask_ = capacity - 1;
    size_ = 0;
  }

  /// Inserts `key -> value` unless the key is present; returns the value stored for the key.
  /// @pre reserve() was called with room for this key. Expected O(1).
  std::uint32_t insert(const Cell& cell, std::uint32_t value) {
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

  /// The id stored for `cell`, or kAbsent. Cells outside the coordinate limits are absent. Expected O(1).
  std::uint32_t find(const Cell& cell) const {
    if (keys_.empty() || !is_within_limits(cell)) return kAbsent;
    const std::uint64_t key = pack(cell);
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmptyKey) return kAbsent;
    }
  }

  std::size_t size() const { return size_; }

 private:
  // pack() uses 63 bits, so all-ones never occurs as a key.
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};

  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & mask_;
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace voxplan::geometry::detail
