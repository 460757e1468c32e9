// Pacing the depot (docs/robot-model.md, "Pacing the depot"): the single depot serves one cargo
// robot at a time, so a robot sets out for it only about when it frees up — earlier, it would
// wait at the depot in everyone's way, and its search would have to plan the wait.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "voxplan/planning/model/pose_graph.hpp"

namespace voxplan::planning {

/// The depot's loading stances and when it is next free. Deliveries and construction both pace
/// their cargo robots with it.
class DepotPacer {
 public:
  /// Steps a robot is assumed to need to clear the depot after loading, for pacing the next one.
  static constexpr std::int64_t kStepsToLeave = 2;

  /// `loading`: the stances a robot loads from (depot_stances); `lead`: how many steps before the
  /// depot frees up (less the robot's lower-bound travel time) a robot may set out — a small queue
  /// keeps the depot busy, a long one makes every search wait.
  DepotPacer(std::vector<Stance> loading, std::int64_t lead)
      : loading_(std::move(loading)), lead_(lead) {}

  const std::vector<Stance>& loading_stances() const { return loading_; }

  /// The first step after the last recorded load at which the depot is free again.
  std::int64_t free_from() const { return free_from_; }

  /// The earliest step a robot standing at `from` should set out: the depot frees up, less a lower
  /// bound on the moves to a loading stance (fewest_moves), less the lead. O(loading stances).
  std::int64_t earliest_departure(const Stance& from) const {
    return free_from_ - fewest_moves({&from, 1}, loading_) - lead_;
  }

  /// Records a load starting at step `t` and taking `load_steps`: the depot is free once its robot
  /// has left.
  void record_load(std::int64_t t, int load_steps) {
    free_from_ = std::max(free_from_, t + load_steps + kStepsToLeave);
  }

 private:
  std::vector<Stance> loading_;
  std::int64_t lead_ = 0;
  std::int64_t free_from_ = 0;
};

}  // namespace voxplan::planning
