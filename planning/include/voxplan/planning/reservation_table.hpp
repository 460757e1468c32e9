// Space-time reservations of cells (paper §II: "MLA* makes sure there are no collisions").
//
// Time is counted in ticks: tick 2t is the instant t, tick 2t + 1 the move between t and t + 1. A
// robot standing still holds its cells at both; a moving robot holds the union of its cells before
// and after during the move tick.
#pragma once

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "voxplan/geometry/lattice.hpp"

namespace voxplan::planning {

using geometry::Cell;
using RobotId = std::uint32_t;
/// The owner of reservations that belong to no robot (a cell receiving a voxel).
inline constexpr RobotId kStructureOwner = std::numeric_limits<RobotId>::max();
using Tick = std::int64_t;
inline constexpr Tick kForever = std::numeric_limits<Tick>::max();

/// Tick of instant t and of the move after it.
constexpr Tick instant(std::int64_t t) { return 2 * t; }
constexpr Tick move_after(std::int64_t t) { return 2 * t + 1; }

/// Reservations of cells at ticks, each by one owner; plus permanent reservations from a tick on.
class ReservationTable {
 public:
  /// Reserves `cell` at `tick` for `owner`. @returns false (and changes nothing) if another owner
  /// holds it. Expected O(1).
  bool reserve(const Cell& cell, Tick tick, RobotId owner);
  /// Reserves `cell` for `owner` at every tick from `from` on (a parked robot, a placed voxel).
  /// @returns false if another owner holds it at some tick >= from. Expected O(1).
  bool reserve_from(const Cell& cell, Tick from, RobotId owner);
  /// True if no owner other than `owner` holds `cell` at `tick`. Expected O(1).
  bool is_free(const Cell& cell, Tick tick, RobotId owner) const;
  /// True if no owner other than `owner` holds `cell` at any tick >= from. Expected O(1).
  bool is_free_from(const Cell& cell, Tick from, RobotId owner) const;
  /// Drops every reservation of `owner` at ticks >= from (a path being replanned). O(its
  /// reservations).
  void release_from(RobotId owner, Tick from);

 private:
  struct Key {
    std::uint64_t cell;
    Tick tick;
    friend bool operator==(const Key&, const Key&) = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      std::uint64_t h = k.cell * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(k.tick);
      return static_cast<std::size_t>(h ^ (h >> 31));
    }
  };
  struct CellSummary {
    Tick last_tick = -1;                   // latest tick reserved at this cell (any owner)
    RobotId last_owner = kStructureOwner;  // valid when every reservation is by one owner
    bool several_owners = false;
    Tick permanent_from = kForever;
    RobotId permanent_owner = kStructureOwner;
    Cell cell;
  };
  std::unordered_map<Key, RobotId, KeyHash> at_;
  std::unordered_map<std::uint64_t, CellSummary> cells_;
  std::unordered_map<RobotId, std::vector<Key>> by_owner_;
  std::unordered_map<RobotId, std::vector<std::uint64_t>> permanent_by_owner_;
};

}  // namespace voxplan::planning
