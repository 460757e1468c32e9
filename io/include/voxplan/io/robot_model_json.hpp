// The robot model as a JSON file (docs/robot-model.md): timings and the SOLL-E's stance kinds, so
// other lattice robots can be described without recompiling.
#pragma once

#include <ostream>
#include <string>

#include "voxplan/io/format_error.hpp"
#include "voxplan/planning/model/robot_model.hpp"

namespace voxplan::io {

/// Writes `{"timings": {"move", "load", "handoff", "bolt"}, "soll_e": {"flat", "convex",
/// "concave"}}`.
void write_robot_model_json(std::ostream& out, const planning::RobotModel& model);

/// Parses a robot model; every field is optional (the defaults of planning::RobotModel), unknown
/// fields are refused (a typo would otherwise be silently ignored). Timings are integers in
/// [0, 1000], `move` must be 1 (the planner's time step); at least one stance kind must be on.
/// @throws FormatError naming `source`, the field and the problem.
planning::RobotModel parse_robot_model(const std::string& text, const std::string& source);

/// Reads and parses a robot model file. @throws FormatError.
planning::RobotModel read_robot_model(const std::string& path);

}  // namespace voxplan::io
