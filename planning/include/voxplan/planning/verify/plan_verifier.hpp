// An independent verifier of multi-robot plans: it re-derives the structure, footholds, stances and
// conflicts from the definitions of docs/robot-model.md, without the planner's code.
#pragma once

#include <string>
#include <vector>

#include "voxplan/planning/model/plan.hpp"

namespace voxplan::planning {

/// The first fault of a plan, or none (converts to true when the plan is valid).
struct PlanVerdict {
  bool valid = true;
  std::int64_t t = 0;
  std::vector<RobotId> robots;
  std::string message;  ///< one line: the fault, its step and robots
  explicit operator bool() const { return valid; }
};

/// Checks a plan against its scenario: every pose valid on the structure of its step (a SOLL-E on
/// two distinct, edge-adjacent footholds; an MMIC-I in an occupied cell); every change of pose a
/// move the model allows (one foot kept, one crawl); no two SOLL-E bodies sharing a cell at a step
/// or during a move; no two MMIC-Is sharing a cell or swapping; every handoff preceded by a load at
/// the depot of its own; loads and handoffs held for their durations; a delivery's hand-off stance
/// beside its cell; placements forming a valid order (graphs::verify_order); every robot ending
/// where it started (its endpoint). Complexity: O(robots · makespan · log) plus the order check.
PlanVerdict verify_plan(const Scenario& scenario, const Plan& plan, const SolleModel& model = {});

}  // namespace voxplan::planning
