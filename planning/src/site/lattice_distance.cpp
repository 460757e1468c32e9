#include "voxplan/planning/site/lattice_distance.hpp"

#include <algorithm>

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;

LatticeDistances::LatticeDistances(const Scenario& site, const Cell& from) {
  const geometry::BoundingBox box = site.target.empty()
                                        ? geometry::BoundingBox{{0, 0, 1}, {0, 0, 1}}
                                        : site.target.bounding_box();
  lo_ = {std::min(box.min.x, site.base.min.x) - 1, std::min(box.min.y, site.base.min.y) - 1, 1};
  hi_ = {std::max(box.max.x, site.base.max.x) + 1, std::max(box.max.y, site.base.max.y) + 1,
         box.max.z + 1};
  nx_ = hi_.x - lo_.x + 1;
  ny_ = hi_.y - lo_.y + 1;
  const std::int64_t nz = hi_.z - lo_.z + 1;
  distance_.assign(static_cast<std::size_t>(nx_ * ny_ * nz), -1);
  if (!inside(from)) return;
  auto occupied = [&](const Cell& c) {
    return c.z == 0 ? site.base.contains(c.x, c.y) : site.target.contains(c);
  };
  std::vector<Cell> frontier{from}, next;
  distance_[index(from)] = 0;
  for (int d = 1; !frontier.empty(); ++d) {
    next.clear();
    for (const Cell& a : frontier) {
      auto visit = [&](const Cell& b) {
        if (!inside(b) || distance_[index(b)] >= 0) return;
        distance_[index(b)] = d;
        next.push_back(b);
      };
      for (const Direction d1 : geometry::kDirections) {
        const Cell c1 = geometry::neighbour(a, d1);
        visit(c1);
        for (const Direction d2 : geometry::kDirections) {
          if (geometry::axis_of(d2) <= geometry::axis_of(d1)) continue;  // each pair once
          const Cell c2 = geometry::neighbour(a, d2);
          if (occupied(c1) || occupied(c2)) visit(geometry::neighbour(c1, d2));
        }
      }
    }
    frontier.swap(next);
  }
}

}  // namespace voxplan::planning
