// The error for configurations that cannot be built.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "voxplan/error.hpp"
#include "voxplan/geometry/lattice.hpp"

namespace voxplan::graphs {

/// Thrown when no valid build order can be given: voxels not connected to the base, or a voxel that
/// could only be placed into a unit-wide gap. `offending()` lists the voxels at fault; the message
/// names the first few.
class UnbuildableConfiguration : public Error {
 public:
  UnbuildableConfiguration(const std::string& problem, std::vector<geometry::Cell> offending)
      : Error(describe(problem, offending)), offending_(std::move(offending)) {}
  const std::vector<geometry::Cell>& offending() const { return offending_; }

 private:
  static std::string describe(const std::string& problem,
                              const std::vector<geometry::Cell>& cells) {
    std::string text = problem;
    const std::size_t shown = std::min<std::size_t>(cells.size(), 5);
    for (std::size_t i = 0; i < shown; ++i)
      text += (i == 0 ? ": " : ", ") + geometry::to_string(cells[i]);
    if (cells.size() > shown) text += " and " + std::to_string(cells.size() - shown) + " more";
    return text;
  }
  std::vector<geometry::Cell> offending_;
};

}  // namespace voxplan::graphs
