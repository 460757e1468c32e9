#include "voxplan/geometry/lattice.hpp"

namespace voxplan::geometry {

std::string to_string(const Cell& c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}

std::string to_string(Direction d) {
  static constexpr const char* names[] = {"-x", "+x", "-y", "+y", "-z", "+z"};
  return names[index(d)];
}

}  // namespace voxplan::geometry
