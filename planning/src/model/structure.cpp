#include "voxplan/planning/model/structure.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;

Structure::Structure(const Scenario& scenario) {
  Cell lo{scenario.base.min.x, scenario.base.min.y, 0};
  Cell hi{scenario.base.max.x, scenario.base.max.y, 1};
  for (const Cell& c : scenario.target.cells()) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), 0};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
  box_ = geometry::CellBox(lo - Cell{1, 1, 0}, hi + Cell{1, 1, 1});
  occupied_.assign(box_.size(), 0);
  for (std::int32_t y = scenario.base.min.y; y <= scenario.base.max.y; ++y)
    for (std::int32_t x = scenario.base.min.x; x <= scenario.base.max.x; ++x)
      occupied_[offset({x, y, 0})] = 1;
  foothold_bits_.assign(occupied_.size(), 0);
  footholds_ = footholds_from_scratch();
  for (const Face& f : footholds_)
    foothold_bits_[offset(f.cell)] |=
        static_cast<std::uint8_t>(1U << static_cast<unsigned>(f.normal));
  adjacency_.assign(box_.size() * 6, 0);
  for (const Face& g : footholds_) mark_in_candidates(g, true);
}

std::uint32_t Structure::mask_from_footholds(const Face& f) const {
  std::uint32_t mask = 0;
  for (const Direction d : geometry::kDirections) {
    if (geometry::axis_of(d) == geometry::axis_of(f.normal)) continue;
    for (unsigned kind = 0; kind < 3; ++kind)
      if (is_foothold(adjacent_candidate(f, d, kind)))
        mask |= std::uint32_t{1} << (3 * static_cast<unsigned>(geometry::index(d)) + kind);
  }
  return mask;
}

// g is the candidate of the same kind of each of its candidates f: in direction -d (flat), along
// g's normal (convex) or against it (concave).
void Structure::mark_in_candidates(const Face& g, bool foothold) {
  for (const Direction d : geometry::kDirections) {
    if (geometry::axis_of(d) == geometry::axis_of(g.normal)) continue;
    const std::array<Direction, 3> back{geometry::opposite(d), g.normal,
                                        geometry::opposite(g.normal)};
    for (unsigned kind = 0; kind < 3; ++kind) {
      const Face f = adjacent_candidate(g, d, kind);
      if (!inside(f.cell)) continue;
      const std::uint32_t bit = std::uint32_t{1}
                                << (3 * static_cast<unsigned>(geometry::index(back[kind])) + kind);
      std::uint32_t& mask =
          adjacency_[offset(f.cell) * 6 + static_cast<std::size_t>(geometry::index(f.normal))];
      mask = foothold ? mask | bit : mask & ~bit;
    }
  }
}

void Structure::refresh(const Face& f) {
  if (!inside(f.cell)) return;  // not a foothold, nor ever was: its cell is never occupied
  const auto bit = static_cast<std::uint8_t>(1U << static_cast<unsigned>(f.normal));
  std::uint8_t& bits = foothold_bits_[offset(f.cell)];
  const bool was = (bits & bit) != 0, is = foothold_from_occupancy(f);
  if (is == was) return;
  if (is) {
    footholds_.insert(f);
    bits |= bit;
  } else {
    footholds_.erase(f);
    bits &= static_cast<std::uint8_t>(~bit);
  }
  mark_in_candidates(f, is);
}

void Structure::place(const Cell& c) {
  if (!inside(c) || c.z < 1 || is_occupied(c)) {
    throw std::invalid_argument("cannot place a voxel at " + geometry::to_string(c) +
                                " (occupied or outside the site)");
  }
  occupied_[offset(c)] = 1;
  for (const Direction d : geometry::kDirections) {
    refresh({c, d});                                              // the new voxel's own faces
    refresh({geometry::neighbour(c, d), geometry::opposite(d)});  // the faces it covers
  }
}

std::unordered_set<Face, FaceHash> Structure::footholds_from_scratch() const {
  std::unordered_set<Face, FaceHash> result;
  const auto [lo, hi] = bounds();
  for (std::int32_t z = lo.z; z <= hi.z; ++z)
    for (std::int32_t y = lo.y; y <= hi.y; ++y)
      for (std::int32_t x = lo.x; x <= hi.x; ++x)
        for (const Direction d : geometry::kDirections) {
          const Face f{{x, y, z}, d};
          if (foothold_from_occupancy(f)) result.insert(f);
        }
  return result;
}

}  // namespace voxplan::planning
