// The structure robots stand on: the base plus the voxels placed so far, with its footholds kept up
// to date at every placement (paper §II; issue "Robots on the lattice").
#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "voxplan/geometry/lattice.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::planning {

/// Hash of a face: its packed cell and its normal.
struct FaceHash {
  std::size_t operator()(const geometry::Face& f) const noexcept {
    std::uint64_t h =
        geometry::pack(f.cell) * 6 + static_cast<std::uint64_t>(geometry::index(f.normal));
    h ^= h >> 31;
    h *= 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// The occupied cells — the base rectangle at z = 0 and the placed voxels — over a fixed box, and
/// the set of footholds: faces (c, n) of occupied cells whose outside cell c + n is empty and has
/// z >= 1.
class Structure {
 public:
  /// The base of `scenario` with no voxel placed; the box also covers the target (grown by one),
  /// which every later placement must lie in. O(box volume).
  explicit Structure(const Scenario& scenario);

  /// True if `c` is occupied (a base cell or a placed voxel). O(1).
  bool is_occupied(const geometry::Cell& c) const { return inside(c) && occupied_[offset(c)] != 0; }
  /// True if the face is a foothold. O(1): a bit per face, kept by `place` (the searches ask this
  /// for every move they generate; from the occupancy it was a tenth of a large build's time).
  bool is_foothold(const geometry::Face& f) const {
    return inside(f.cell) &&
           (foothold_bits_[offset(f.cell)] >> static_cast<unsigned>(f.normal) & 1U) != 0;
  }
  /// Which of the 18 candidates of face `f` are footholds: bit 3 · index(d) + k for direction d
  /// and kind k (0 flat, 1 convex, 2 concave; see for_each_adjacent_foothold). Kept by `place` for
  /// every face of the box, computed from the foothold bits for a face outside it. The searches
  /// ask for a stance's moves at every expansion: from the foothold bits, 24 look-ups per stance
  /// were a quarter of a build's instructions. O(1).
  std::uint32_t adjacent_foothold_mask(const geometry::Face& f) const {
    return inside(f.cell) ? adjacency_[offset(f.cell) * 6 +
                                       static_cast<std::size_t>(geometry::index(f.normal))]
                          : mask_from_footholds(f);
  }
  /// The candidate of kind `kind` (0 flat, 1 convex, 2 concave) in direction d of face f: (c + d,
  /// n), (c, d) or (c + n + d, -d) for f = (c, n), d perpendicular to n. A face is a candidate of
  /// each of its own candidates. O(1).
  static geometry::Face adjacent_candidate(const geometry::Face& f, geometry::Direction d,
                                           unsigned kind) {
    switch (kind) {
      case 0:
        return {geometry::neighbour(f.cell, d), f.normal};
      case 1:
        return {f.cell, d};
      default:
        return {geometry::neighbour(f.outside(), d), geometry::opposite(d)};
    }
  }
  /// The current footholds.
  const std::unordered_set<geometry::Face, FaceHash>& footholds() const { return footholds_; }

  /// Places a voxel: footholds appear on its free faces and vanish where it covers a face.
  /// @pre `c` is empty, z >= 1, inside the box. O(1): only the 12 faces it touches change.
  void place(const geometry::Cell& c);

  /// The box of cells the structure covers (base, target and a margin of one), inclusive.
  std::pair<geometry::Cell, geometry::Cell> bounds() const { return {box_.lo(), box_.hi()}; }
  /// The same box, with the numbering of its cells the structure's arrays use.
  const geometry::CellBox& box() const { return box_; }

  /// Recomputes every foothold from the occupancy (what `place` keeps current); for tests. O(box).
  std::unordered_set<geometry::Face, FaceHash> footholds_from_scratch() const;

 private:
  // Inline: the robot searches ask these for every neighbour they generate.
  std::size_t offset(const geometry::Cell& c) const { return box_.index(c); }
  bool inside(const geometry::Cell& c) const { return box_.contains(c); }
  void refresh(const geometry::Face& f);
  /// adjacent_foothold_mask of f from the foothold bits (a face outside the box). O(1).
  std::uint32_t mask_from_footholds(const geometry::Face& f) const;
  /// Sets (or clears) foothold g's bit in the masks of its candidates.
  void mark_in_candidates(const geometry::Face& g, bool foothold);
  /// Whether f is a foothold, from the occupancy.
  bool foothold_from_occupancy(const geometry::Face& f) const {
    const geometry::Cell out = f.outside();
    return out.z >= 1 && is_occupied(f.cell) && !is_occupied(out);
  }

  geometry::CellBox box_;
  std::vector<std::uint8_t> occupied_;
  std::vector<std::uint8_t> foothold_bits_;  // by cell: bit d set if face (cell, d) is a foothold
  std::vector<std::uint32_t> adjacency_;     // by face (cell · 6 + normal): adjacent_foothold_mask
  std::unordered_set<geometry::Face, FaceHash> footholds_;
};

}  // namespace voxplan::planning
