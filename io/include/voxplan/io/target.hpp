// Reading a target whatever file it comes in: a scenario, or a voxel file placed on the base.
#pragma once

#include <string>

#include "voxplan/planning/scenario.hpp"

namespace voxplan::io {

/// Reads the target of a planning command: a scenario (".json") as it is, or a voxel file (".txt"
/// Goxel, ".binvox", ".vox") whose cells are translated along z so the lowest layer is z = 1, with
/// the default site and `grid` recording the translation.
/// @throws FormatError naming the file and the problem.
planning::Scenario read_target(const std::string& path);

}  // namespace voxplan::io
