// Plan JSON (docs/robot-model.md, "Plan JSON"): every robot's pose at every step and the events.
#pragma once

#include <ostream>
#include <string>

#include "voxplan/io/format_error.hpp"
#include "voxplan/planning/model/plan.hpp"

namespace voxplan::io {

/// Writes `{"scenario", "makespan", "base", "depot", "timings", "prebuilt", "robots": [{"id",
/// "kind", "role", "team", "poses"}], "events": [{"t", "type", "robot" | "team", "cell"}]}`. A
/// SOLL-E pose is {"feet": [{"cell": [x,y,z], "normal": [dx,dy,dz]}, ...]}, an MMIC-I pose
/// {"cell": [x,y,z]}. O(robots · makespan).
void write_plan_json(std::ostream& out, const planning::Plan& plan);

/// Parses a plan file. @throws FormatError naming `source`, the JSON path and the problem.
planning::Plan parse_plan(const std::string& text, const std::string& source);

/// Reads and parses a plan file. @throws FormatError.
planning::Plan read_plan(const std::string& path);

}  // namespace voxplan::io
