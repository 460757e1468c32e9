// Lattice distances over a site: how many cells a SOLL-E's body must cross, at the least, to get
// from one place to another (docs/algorithms.md, "Bounds").
#pragma once

#include <cstdint>
#include <vector>

#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::planning {

/// Distances from one cell to every cell above the base (z >= 1, in the box of the base and the
/// target grown by one), in lattice steps: face steps, and diagonal steps around the edge of a cell
/// of the finished structure (base or target). The cells a SOLL-E occupies are the outside cells
/// of its feet, and a move puts the swung foot's cell at most one such step from the kept foot's
/// (flat: a face step; convex: a diagonal around the kept foot's cell; concave: none), so the
/// nearest of a robot's cells gets at most one step closer per move. Every cell counts as passable
/// (it is empty at some time) and the finished structure's cells as occupied (occupancy only
/// grows), so these distances bound the moves from below at every step of a build.
/// Breadth-first search: O(box) time and memory.
class LatticeDistances {
 public:
  LatticeDistances(const Scenario& site, const geometry::Cell& from);
  /// The distance to `cell`, or -1 if it lies outside the box or cannot be reached. O(1).
  int to(const geometry::Cell& cell) const { return inside(cell) ? distance_[index(cell)] : -1; }

 private:
  bool inside(const geometry::Cell& c) const {
    return c.x >= lo_.x && c.y >= lo_.y && c.z >= lo_.z && c.x <= hi_.x && c.y <= hi_.y &&
           c.z <= hi_.z;
  }
  std::size_t index(const geometry::Cell& c) const {
    return static_cast<std::size_t>(((c.z - lo_.z) * ny_ + (c.y - lo_.y)) * nx_ + (c.x - lo_.x));
  }
  geometry::Cell lo_, hi_;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<int> distance_;
};

}  // namespace voxplan::planning
