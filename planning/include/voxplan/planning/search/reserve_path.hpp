// Reserving a planned path in a reservation table: what every planner does after a search.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "voxplan/planning/search/pose_space.hpp"
#include "voxplan/planning/search/reservation_table.hpp"

namespace voxplan::planning {

/// Reserves `poses` (the poses at start, start + 1, ...) for `robot`: each pose's cells at its
/// instant, and the union of two consecutive poses' cells during the move between them. A refusal
/// means the planner and the table disagree — a bug — and throws std::logic_error.
/// O(poses · log k) for k reservations per cell.
template <PoseSpace Space>
void reserve_path(ReservationTable& table, const std::vector<typename Space::Pose>& poses,
                  std::int64_t start, RobotId robot) {
  std::vector<geometry::Cell> cells;
  auto reserve = [&](const typename Space::Pose& pose, Tick tick) {
    cells.clear();
    Space::cells(pose, cells);
    for (const geometry::Cell& c : cells) {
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

}  // namespace voxplan::planning
