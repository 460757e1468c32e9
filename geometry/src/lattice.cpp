#include "voxplan/geometry/lattice.hpp"

namespace voxplan::geometry {

std::string to_string(const Cell& c) {
  std::string text = "(";
  text += std::to_string(c.x);
  text += ", ";
  text += std::to_string(c.y);
  text += ", ";
  text += std::to_string(c.z);
  text += ')';
  return text;
}

std::string to_string(Direction d) {
  static constexpr const char* names[] = {"-x", "+x", "-y", "+y", "-z", "+z"};
  return names[index(d)];
}

}  // namespace voxplan::geometry
