// What the delivery and construction stages share: reserving planned paths, pacing the depot.
#pragma once

#include <algorithm>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "voxplan/planning/reservation_table.hpp"
#include "voxplan/planning/robot_spaces.hpp"

namespace voxplan::planning::detail {

/// Steps a robot is assumed to need to clear the depot after loading, for pacing the next robot.
inline constexpr std::int64_t kStepsToLeaveDepot = 2;

/// A lower bound on the SOLL-E moves from any stance of `from` to any of `to` (the MLA*
/// heuristic). O(|from| · |to|).
inline std::int64_t fewest_moves(std::span<const Stance> from, std::span<const Stance> to) {
  int best = std::numeric_limits<int>::max();
  for (const Stance& a : from)
    for (const Stance& b : to) best = std::min(best, SolleSpace::heuristic(a, b));
  return best;
}

/// Reserves `poses` (the poses at start, start + 1, ...) for `robot`: each pose's cells at its
/// instant, and the union of two consecutive poses' cells during the move between them. A refusal
/// means the planner and the table disagree — a bug — and throws std::logic_error.
template <class Space>
void reserve_path(ReservationTable& table, const std::vector<typename Space::Pose>& poses,
                  std::int64_t start, RobotId robot) {
  std::vector<Cell> cells;
  auto reserve = [&](const typename Space::Pose& pose, Tick tick) {
    cells.clear();
    Space::cells(pose, cells);
    for (const Cell& c : cells) {
      if (!table.reserve(c, tick, robot)) {
        throw std::logic_error("robot " + std::to_string(robot) +
                               ": a planned path collides with a reservation at " +
                               geometry::to_string(c));
      }
    }
  };
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const std::int64_t t = start + static_cast<std::int64_t>(k);
    reserve(poses[k], instant(t));
    if (k + 1 < poses.size()) {
      reserve(poses[k], move_after(t));
      reserve(poses[k + 1], move_after(t));
    }
  }
}

}  // namespace voxplan::planning::detail
