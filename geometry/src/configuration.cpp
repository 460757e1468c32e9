#include "voxplan/geometry/configuration.hpp"

#include <algorithm>

namespace voxplan::geometry {

Configuration::Configuration(std::vector<Cell> voxels) : cells_(std::move(voxels)) {
  for (const Cell& c : cells_) {
    if (!is_within_limits(c)) {
      throw InvalidConfiguration("voxel " + to_string(c) +
                                 " lies outside the coordinate limit +/-" +
                                 std::to_string(kMaxCoordinate));
    }
    if (c.z < 1) {
      throw InvalidConfiguration("voxel " + to_string(c) +
                                 " has z < 1 (the base plane is z = 0; voxels stand at z >= 1)");
    }
  }
  index_.prepare(cells_);
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const Cell& c = cells_[i];
    const auto id = static_cast<VoxelId>(i);
    if (index_.insert(c, id) != id) throw InvalidConfiguration("duplicate voxel " + to_string(c));
  }
  neighbours_.resize(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    for (Direction d : kDirections)
      neighbours_[i][index(d)] = index_.find(geometry::neighbour(cells_[i], d));
  }
}

BoundingBox Configuration::bounding_box() const {
  BoundingBox box{cells_.front(), cells_.front()};
  for (const Cell& c : cells_) {
    box.min = {std::min(box.min.x, c.x), std::min(box.min.y, c.y), std::min(box.min.z, c.z)};
    box.max = {std::max(box.max.x, c.x), std::max(box.max.y, c.y), std::max(box.max.z, c.z)};
  }
  return box;
}

}  // namespace voxplan::geometry
