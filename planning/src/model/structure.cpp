#include "voxplan/planning/model/structure.hpp"

#include <algorithm>
#include <stdexcept>

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;

Structure::Structure(const Scenario& scenario) {
  lo_ = {scenario.base.min.x, scenario.base.min.y, 0};
  hi_ = {scenario.base.max.x, scenario.base.max.y, 1};
  for (const Cell& c : scenario.target.cells()) {
    lo_ = {std::min(lo_.x, c.x), std::min(lo_.y, c.y), 0};
    hi_ = {std::max(hi_.x, c.x), std::max(hi_.y, c.y), std::max(hi_.z, c.z)};
  }
  lo_ = lo_ - Cell{1, 1, 0};
  hi_ = hi_ + Cell{1, 1, 1};
  nx_ = hi_.x - lo_.x + 1;
  ny_ = hi_.y - lo_.y + 1;
  occupied_.assign(static_cast<std::size_t>(nx_ * ny_ * (hi_.z - lo_.z + 1)), 0);
  for (std::int32_t y = scenario.base.min.y; y <= scenario.base.max.y; ++y)
    for (std::int32_t x = scenario.base.min.x; x <= scenario.base.max.x; ++x)
      occupied_[offset({x, y, 0})] = 1;
  foothold_bits_.assign(occupied_.size(), 0);
  footholds_ = footholds_from_scratch();
  for (const Face& f : footholds_)
    foothold_bits_[offset(f.cell)] |=
        static_cast<std::uint8_t>(1U << static_cast<unsigned>(f.normal));
}

void Structure::refresh(const Face& f) {
  if (!inside(f.cell)) return;  // not a foothold, nor ever was: its cell is never occupied
  const auto bit = static_cast<std::uint8_t>(1U << static_cast<unsigned>(f.normal));
  std::uint8_t& bits = foothold_bits_[offset(f.cell)];
  if (foothold_from_occupancy(f)) {
    footholds_.insert(f);
    bits |= bit;
  } else {
    footholds_.erase(f);
    bits &= static_cast<std::uint8_t>(~bit);
  }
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
  for (std::int32_t z = lo_.z; z <= hi_.z; ++z)
    for (std::int32_t y = lo_.y; y <= hi_.y; ++y)
      for (std::int32_t x = lo_.x; x <= hi_.x; ++x)
        for (const Direction d : geometry::kDirections) {
          const Face f{{x, y, z}, d};
          if (foothold_from_occupancy(f)) result.insert(f);
        }
  return result;
}

}  // namespace voxplan::planning
