// An independent verifier of multi-robot plans: it re-derives the structure, footholds, stances and
// conflicts from the definitions of docs/robot-model.md, without the planner's code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "voxplan/planning/model/plan.hpp"
#include "voxplan/verdict.hpp"

namespace voxplan::planning {

/// What a plan gets wrong: the rule of docs/robot-model.md ("The plan verifier") it breaks.
enum class PlanFault : std::uint8_t {
  none,
  contract,  ///< the plan disagrees with what the caller expects: its mode, timings, base, depots,
             ///< robots and teams (PlanExpectations), which the verifier never takes from the plan
  malformed,  ///< a trajectory's length disagrees with the makespan
  pose,  ///< a SOLL-E off two distinct edge-adjacent footholds, an MMIC-I outside the structure
  move,  ///< a change of pose the model does not allow (a teleport)
  collision,  ///< two robots in one cell at a step or during a move, or two MMIC-Is swapping
  endpoint,   ///< a robot that does not end where it started
  event,      ///< an event outside the plan's steps or without the cell it needs
  load,     ///< a load away from the depot, while moving, into a full backpack, or not by a SOLL-E
  handoff,  ///< a hand-off without a load, while moving, away from its cell or its crane
  placement,  ///< a placement without its hand-off, crane or bolter, or before the bolting is done
  order,      ///< the placements do not form a valid order (graphs::verify_order)
};

/// "collision", ...
std::string to_string(PlanFault fault);

/// The first fault of a plan, or none (converts to true when the plan is valid): the shape of every
/// verifier's verdict (graphs::OrderVerdict is the same, with a step and a cell for "where").
struct PlanVerdict : Verdict<PlanFault> {
  std::int64_t t = 0;           ///< the step of the fault
  std::vector<RobotId> robots;  ///< the robots at fault
};

/// Which planner's plan the caller expects: a construction (teams build the target from nothing) or
/// a delivery run (every voxel prebuilt, robots carry voxels to cells).
enum class PlanMode : std::uint8_t { construction, deliveries };

/// What the caller expects of a plan, from outside it: a verifier that took the model or the mode
/// from the file it checks would accept whatever the file claims (a bolt taking −1 steps, a
/// "prebuilt" build with no robots).
struct PlanExpectations {
  RobotModel model;  ///< the plan's timings must be these; SOLL-E stances of these kinds
  PlanMode mode = PlanMode::construction;
};

/// Checks a plan against its scenario and what the caller expects: first the contract — the
/// plan's timings equal the model's; `prebuilt` as the mode says; the base the scenario's if it
/// gives one, else one holding the default base; the depots the scenario's if it lists them, else
/// at least one, each a cell of the base; robot ids unique; in a construction, every robot a
/// member of a team of one cargo SOLL-E, one crane SOLL-E and one bolter MMIC-I, every placement by
/// such a team, and exactly the target's voxels placed — then: every pose valid on the structure of its step (a SOLL-E on
/// two distinct, edge-adjacent footholds; an MMIC-I in an occupied cell); every change of pose a
/// move the model allows (one foot kept, one crawl); no two SOLL-E bodies sharing a cell at a step
/// or during a move; no two MMIC-Is sharing a cell or swapping; every handoff preceded by a load at
/// the depot of its own; loads and handoffs held for their durations; a delivery's hand-off stance
/// beside its cell; placements forming a valid order (graphs::verify_order); every robot ending
/// where it started (its endpoint). Complexity: O(robots · makespan · log) plus the order check.
PlanVerdict verify_plan(const Scenario& scenario, const Plan& plan,
                        const PlanExpectations& expected = {});

}  // namespace voxplan::planning
