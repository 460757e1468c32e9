// A multi-robot plan: every robot's pose at every step (held as runs) and the events
// (docs/robot-model.md, "Plan JSON").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "voxplan/planning/model/pose_graph.hpp"
#include "voxplan/planning/model/pose_runs.hpp"
#include "voxplan/planning/model/robot_model.hpp"

namespace voxplan::planning {

enum class RobotKind : std::uint8_t { soll_e, mmic_i };
enum class Role : std::uint8_t { cargo, crane, bolter, free };

/// The names of robot kinds, roles and event types in plan files and summaries: "soll-e",
/// "mmic-i"; "cargo", "crane", "bolter", "free"; "load", "handoff", "place", "fail", "unload",
/// "stop".
std::string_view to_string(RobotKind kind);
std::string_view to_string(Role role);
/// The value named `name`, or nullopt.
std::optional<RobotKind> robot_kind_named(std::string_view name);
std::optional<Role> role_named(std::string_view name);

/// One robot's trajectory: its pose at t = 0, 1, ..., makespan (stances for a SOLL-E, cells for an
/// MMIC-I), held as runs (PoseRuns). It starts and ends at its dedicated endpoint.
struct RobotTrajectory {
  RobotId id = 0;
  RobotKind kind = RobotKind::soll_e;
  Role role = Role::free;
  std::optional<int> team;
  PoseRuns<Stance> stances;        ///< SOLL-E poses, by step
  PoseRuns<geometry::Cell> cells;  ///< MMIC-I poses, by step
  std::size_t steps() const { return kind == RobotKind::soll_e ? stances.size() : cells.size(); }
  /// Keeps the first n steps of the poses of its kind, or holds the last pose on up to n steps
  /// (PoseRuns::resize).
  void resize(std::size_t n) {
    if (kind == RobotKind::soll_e) {
      stances.resize(n);
    } else {
      cells.resize(n);
    }
  }
};

/// Something that happens at a step: a SOLL-E loads a voxel at the depot (for `load` steps from t),
/// hands it off (for `handoff` steps from t), or a team's voxel becomes part of the structure at t.
/// With faults (docs/robot-model.md, "Faults"): a team's bolting ends at t without the bolt taking
/// (`fail`: the crane still holds the voxel; it bolts again or carries it back), or a SOLL-E
/// unloads a voxel it holds at a depot (`unload`, for `load` steps from t), or a robot stops for
/// good (`stop`: from t on it keeps its pose and does nothing, an obstacle to the others).
struct PlanEvent {
  enum Type : std::uint8_t { load, handoff, place, fail, unload, stop };
  std::int64_t t = 0;
  Type type = load;
  RobotId robot = 0;        ///< load, handoff, unload, stop
  std::optional<int> team;  ///< place, fail
  std::optional<geometry::Cell>
      cell;  ///< place, fail, unload; for a delivery's handoff, the cell it was brought next to
  /// True for the events of a team (place, fail), false for those of a robot.
  bool is_team_event() const { return type == place || type == fail; }
};

/// A plan for a scenario.
struct Plan {
  std::string scenario;
  std::int64_t makespan = 0;
  BaseRectangle base;
  /// The depots (at least one; plan JSON also writes the first as "depot").
  std::vector<BaseCell> depots;
  Timings timings;
  /// True when the scenario's voxels stand from the start (the stand-alone delivery mode); else the
  /// structure grows by the place events.
  bool prebuilt = false;
  std::vector<RobotTrajectory> robots;
  std::vector<PlanEvent> events;
};

std::string_view to_string(PlanEvent::Type type);
std::optional<PlanEvent::Type> event_type_named(std::string_view name);

/// Ends a plan every planner builds the same way: the makespan is the longest trajectory, every
/// trajectory is padded to it with its last pose (the robot waits at its endpoint), and the events
/// are sorted by step (stable: events of one step keep the order they were recorded in).
/// O(robots · makespan + events log events).
void finish_plan(Plan& plan);

}  // namespace voxplan::planning
