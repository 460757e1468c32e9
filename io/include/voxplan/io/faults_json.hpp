// The fault model as a JSON file (docs/robot-model.md, "Faults"; docs/formats.md): how often a
// bolting fails and which robots stop for good when, for `voxplan plan --faults FILE`.
#pragma once

#include <string>
#include <vector>

#include "voxplan/io/format_error.hpp"
#include "voxplan/planning/construction/construction.hpp"

namespace voxplan::io {

/// What a faults file holds: the fields of planning::ConstructionOptions of the same names.
struct FaultModel {
  double placement_failure_rate = 0;
  std::vector<planning::RobotStop> robot_stops;
};

/// Most robot stops a faults file may list.
inline constexpr std::size_t kMaxRobotStops = 10'000;

/// Parses `{"placement_failure_rate": p, "robot_stops": [{"robot": r, "t": t}, ...]}`; both fields
/// optional, unknown fields refused. p is a number in [0, 0.9]; r an integer in [0, 2^31); t an
/// integer in [0, 10^12]; at most kMaxRobotStops stops. Whether the robots exist and stop once is
/// checked by the planner (std::invalid_argument). @throws FormatError naming `source`, the field
/// and the problem.
FaultModel parse_fault_model(const std::string& text, const std::string& source);

/// Reads and parses a faults file. @throws FormatError.
FaultModel read_fault_model(const std::string& path);

}  // namespace voxplan::io
