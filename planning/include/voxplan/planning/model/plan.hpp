// A multi-robot plan: every robot's pose at every step and the events (docs/robot-model.md, "Plan JSON").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "voxplan/planning/model/pose_graph.hpp"
#include "voxplan/planning/model/robot_model.hpp"

namespace voxplan::planning {

enum class RobotKind : std::uint8_t { soll_e, mmic_i };
enum class Role : std::uint8_t { cargo, crane, bolter, free };

/// One robot's trajectory: its pose at t = 0, 1, ..., makespan (stances for a SOLL-E, cells for an
/// MMIC-I). It starts and ends at its dedicated endpoint.
struct RobotTrajectory {
  RobotId id = 0;
  RobotKind kind = RobotKind::soll_e;
  Role role = Role::free;
  std::optional<int> team;
  std::vector<Stance> stances;  ///< SOLL-E poses, one per step
  std::vector<Cell> cells;      ///< MMIC-I poses, one per step
  std::size_t steps() const { return kind == RobotKind::soll_e ? stances.size() : cells.size(); }
};

/// Something that happens at a step: a SOLL-E loads a voxel at the depot (for `load` steps from t),
/// hands it off (for `handoff` steps from t), or a team's voxel becomes part of the structure at t.
struct PlanEvent {
  enum Type : std::uint8_t { load, handoff, place };
  std::int64_t t = 0;
  Type type = load;
  RobotId robot = 0;         ///< load, handoff
  std::optional<int> team;   ///< place
  std::optional<Cell> cell;  ///< place; for a delivery's handoff, the cell it was brought next to
};

/// A plan for a scenario.
struct Plan {
  std::string scenario;
  std::int64_t makespan = 0;
  BaseRectangle base;
  BaseCell depot;
  Timings timings;
  /// True when the scenario's voxels stand from the start (the stand-alone delivery mode); else the
  /// structure grows by the place events.
  bool prebuilt = false;
  std::vector<RobotTrajectory> robots;
  std::vector<PlanEvent> events;
};

}  // namespace voxplan::planning
