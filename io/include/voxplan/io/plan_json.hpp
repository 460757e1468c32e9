// Plan JSON (docs/robot-model.md, "Plan JSON"): every robot's pose at every step (or its runs) and
// the events.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "voxplan/io/format_error.hpp"
#include "voxplan/planning/model/plan.hpp"

namespace voxplan::io {

/// How a plan file holds each robot's poses: one per step (`"poses"`, the format every reader of
/// plans knows) or one per change (`"pose_runs"`: each pose with the step `"t"` it starts at; the
/// last holds to the makespan). `automatic` writes runs when the plan has more than
/// kPoseStepsWrittenEveryStep robot steps, where a pose per step makes files of gigabytes.
enum class PoseEncoding : std::uint8_t { automatic, every_step, runs };
inline constexpr std::array kPoseEncodings{PoseEncoding::automatic, PoseEncoding::every_step,
                                           PoseEncoding::runs};
/// Robot steps (robots · (makespan + 1)) up to which `automatic` writes a pose per step: 2·10^6,
/// about 120 MB of plan JSON (62 bytes per robot and step, measured on the bunny's plans).
inline constexpr std::size_t kPoseStepsWrittenEveryStep = 2'000'000;
/// The encoding `encoding` means for `plan` (never `automatic`). O(1).
PoseEncoding resolve(PoseEncoding encoding, const planning::Plan& plan);
/// The names "auto", "steps", "runs", and the value named `name` (nullopt if none).
std::string_view to_string(PoseEncoding encoding);
std::optional<PoseEncoding> pose_encoding_named(std::string_view name);

/// Writes `{"scenario", "makespan", "base", "depot", "timings", "prebuilt", "robots": [{"id",
/// "kind", "role", "team", "poses" | "pose_runs"}], "events": [{"t", "type", "robot" | "team",
/// "cell"}]}`. A SOLL-E pose is {"feet": [{"cell": [x,y,z], "normal": [dx,dy,dz]}, ...]}, an
/// MMIC-I pose {"cell": [x,y,z]}; a run is a pose with its first step, {"t", "feet"} or {"t",
/// "cell"}. O(robots · makespan) for a pose per step, O(changes of pose) for runs.
void write_plan_json(std::ostream& out, const planning::Plan& plan,
                     PoseEncoding encoding = PoseEncoding::automatic);

/// Parses a plan file. @throws FormatError naming `source`, the JSON path and the problem.
planning::Plan parse_plan(const std::string& text, const std::string& source);

/// Reads and parses a plan file. @throws FormatError.
planning::Plan read_plan(const std::string& path);

}  // namespace voxplan::io
