// Space-time reservations of cells (paper §II: "MLA* makes sure there are no collisions").
//
// Time is counted in ticks: tick 2t is the instant t, tick 2t + 1 the move between t and t + 1. A
// robot standing still holds its cells at both; a moving robot holds the union of its cells before
// and after during the move tick.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "voxplan/geometry/lattice.hpp"
#include "voxplan/planning/model/robot_model.hpp"

namespace voxplan::planning {

/// The owner of reservations that belong to no robot (a cell receiving a voxel).
inline constexpr RobotId kStructureOwner = std::numeric_limits<RobotId>::max();
using Tick = std::int64_t;
inline constexpr Tick kForever = std::numeric_limits<Tick>::max();

/// Tick of instant t and of the move after it.
constexpr Tick instant(std::int64_t t) { return 2 * t; }
constexpr Tick move_after(std::int64_t t) { return 2 * t + 1; }

/// Reservations of cells at ticks, each by one owner; plus permanent reservations from a tick on.
/// Each cell keeps a timeline of runs — maximal stretches of consecutive ticks held by one owner,
/// sorted by tick — so a robot that stands or waits costs one entry, not one per tick; cells inside
/// an optional box are found by index, others by hashing. Complexities below count k, the runs of
/// the cell.
class ReservationTable {
 public:
  ReservationTable() = default;
  /// A table whose look-ups inside the box [lo, hi] need no hashing.
  ReservationTable(const geometry::Cell& lo, const geometry::Cell& hi);

  /// Reserves `cell` at `tick` for `owner`. @returns false (and changes nothing) if another owner
  /// holds it. O(log k) for k reservations of the cell (O(1) when ticks come in increasing order).
  bool reserve(const geometry::Cell& cell, Tick tick, RobotId owner);
  /// Reserves `cell` for `owner` at every tick from `from` on (a parked robot, a placed voxel).
  /// @returns false if another owner holds it at some tick >= from. O(k).
  bool reserve_from(const geometry::Cell& cell, Tick from, RobotId owner);
  /// Makes `cell` the dedicated endpoint of `owner` (Ma, Li, Kumar, Koenig 2017): closed to every
  /// other owner at every tick, for ever, and kept by `release_from`. @returns false if another
  /// owner holds the cell at some tick or it is already another owner's endpoint. O(k).
  bool reserve_endpoint(const geometry::Cell& cell, RobotId owner);
  /// True if no owner other than `owner` holds `cell` at `tick`. O(log k).
  bool is_free(const geometry::Cell& cell, Tick tick, RobotId owner) const;
  /// The first run of ticks from `from` on at which no owner other than `owner` holds `cell` (a
  /// safe interval, for a search with safe intervals): [first, end), end = kForever if the run
  /// never ends; first = kForever if there is none. O(log k + the runs scanned).
  struct FreeRun {
    Tick first = kForever;
    Tick end = kForever;
  };
  FreeRun free_run(const geometry::Cell& cell, Tick from, RobotId owner) const {
    // Inline, the common case first: a search asks this for every cell of every move it generates.
    if (const std::size_t i = dense_index(cell); i != kNotDense && from >= quiet_from_[i])
      return {from, kForever};
    return free_run_in_timeline(cell, from, owner);
  }
  /// True if no owner other than `owner` holds `cell` at any tick >= from. O(k).
  bool is_free_from(const geometry::Cell& cell, Tick from, RobotId owner) const;
  /// The first tick from which an owner other than `owner` holds `cell` for ever: its endpoint
  /// (from the beginning of time), a permanent reservation's start, or kForever. O(1).
  Tick held_for_ever_from(const geometry::Cell& cell, RobotId owner) const;
  /// Appends to `out`, for each run of `cell` held by an owner other than `owner` that ends at or
  /// after `from`, the run's owner and last tick (an owner may appear more than once). Permanent
  /// reservations and endpoints are not runs and are not listed. O(log k + the runs listed).
  void holders_from(const geometry::Cell& cell, Tick from, RobotId owner,
                    std::vector<std::pair<RobotId, Tick>>& out) const;
  /// Withdraws `owner`'s permanent reservation of `cell` (a claim given up). O(1).
  void cancel_permanent(const geometry::Cell& cell, RobotId owner);
  /// The first tick from which no one at all holds `cell`: one past its last reservation, 0 if it
  /// has none, kForever if it is held for ever (a permanent reservation or an endpoint). O(1).
  Tick free_for_ever_from(const geometry::Cell& cell) const;
  /// Drops every reservation of `owner` at ticks >= from (a path being replanned). O(its cells ·
  /// (log k + the entries from `from` on)).
  void release_from(RobotId owner, Tick from);
  /// Forgets every reservation that ends before `tick`: the past of every query to come (the
  /// construction planner calls it with the earliest tick any of its searches can still start
  /// at). Queries at ticks >= `tick` answer as before, and free_for_ever_from still counts what
  /// was forgotten; a query further back would see the cell free. Frees the memory of long builds:
  /// a timeline otherwise keeps every run of the whole build. O(cells + runs kept and forgotten).
  void forget_before(Tick tick);
  /// The runs held, over all cells (what forget_before frees). O(cells).
  std::size_t run_count() const;

 private:
  /// Ticks first..last (inclusive), all held by `owner`.
  struct Run {
    Tick first;
    Tick last;
    RobotId owner;
  };
  struct Timeline {
    std::vector<Run> runs;  // sorted by tick, disjoint; adjacent runs of one owner are merged
    Tick permanent_from = kForever;
    RobotId permanent_owner = kStructureOwner;
    RobotId endpoint_owner = kStructureOwner;  ///< kStructureOwner: no robot's endpoint
    Tick forgotten_end = 0;  ///< one past the last tick of the runs forget_before dropped
  };
  static constexpr std::size_t kNotDense = std::numeric_limits<std::size_t>::max();
  /// The index of `c` in dense_ and quiet_from_, or kNotDense outside the box.
  std::size_t dense_index(const geometry::Cell& c) const {
    return box_.contains(c) ? box_.index(c) : kNotDense;
  }
  FreeRun free_run_in_timeline(const geometry::Cell& cell, Tick from, RobotId owner) const;
  const Timeline* find(const geometry::Cell& c) const;
  Timeline& get(const geometry::Cell& c);
  /// The first tick from which no one holds the timeline's cell (free_for_ever_from).
  static Tick quiet_tick(const Timeline& line);
  /// Sets quiet_from_ of `cell` (if it is a dense cell) from its timeline, after any change to it.
  void requiet(const geometry::Cell& cell);

  geometry::CellBox box_;
  std::vector<Timeline> dense_;
  /// By dense cell, the tick from which no one holds it (quiet_tick, kept by every change: kForever
  /// for an endpoint or a permanent reservation): the queries' first look. A
  /// search asks about cells mostly free for the rest of the build, and this array of 8 bytes a
  /// cell stays in the cache where the timelines (48 bytes, and their runs elsewhere) did not.
  std::vector<Tick> quiet_from_;
  std::unordered_map<std::uint64_t, Timeline> sparse_;
  // Per owner: cells reserved since its last release (`active`), and cells that only hold its
  // reservations from before that release's tick (`settled`, looked at again only if a later
  // release goes back further). Robots replan forward in time, so releases cost what was reserved
  // since the last one, not everything the robot ever held.
  struct OwnerCells {
    std::vector<geometry::Cell> active, settled;
    std::size_t settled_distinct = 0;  // settled's size when last made duplicate-free
    Tick released_from = kForever;
  };
  std::unordered_map<RobotId, OwnerCells> cells_of_;
};

}  // namespace voxplan::planning
