// Pacing the depots (docs/robot-model.md, "Pacing the depots"): a depot serves one cargo robot at
// a time, so a robot sets out for one only about when it frees up — earlier, it would wait at the
// depot in everyone's way, and its search would have to plan the wait.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "voxplan/planning/model/pose_graph.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::planning {

/// One depot's loading stances and when it is next free.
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

/// A site's depots, each paced on its own. A cargo robot may load at any of them: its search is
/// given all their loading stances and takes the one that serves it soonest, and the load is
/// recorded at the depot it used.
class DepotPacers {
 public:
  DepotPacers() = default;
  /// `loading[d]`: the loading stances of depot d (none empty).
  DepotPacers(const std::vector<std::vector<Stance>>& loading, std::int64_t lead) {
    for (const auto& stances : loading) {
      pacers_.emplace_back(stances, lead);
      all_.insert(all_.end(), stances.begin(), stances.end());
    }
  }

  /// Every loading stance of every depot (a cargo robot's first goal).
  const std::vector<Stance>& loading_stances() const { return all_; }

  /// The earliest step a robot standing at `from` should set out for the depot that can serve it
  /// first. O(loading stances).
  std::int64_t earliest_departure(const Stance& from) const {
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    for (const DepotPacer& d : pacers_) best = std::min(best, d.earliest_departure(from));
    return best;
  }

  /// Records a load from `stance` starting at `t`, at the depot the stance loads from.
  /// @throws std::logic_error if `stance` loads at none of them (a planner bug).
  void record_load(const Stance& stance, std::int64_t t, int load_steps) {
    for (DepotPacer& d : pacers_) {
      const auto& own = d.loading_stances();
      if (std::find(own.begin(), own.end(), stance) != own.end()) {
        d.record_load(t, load_steps);
        return;
      }
    }
    throw std::logic_error("a load recorded at a stance of no depot");
  }

 private:
  std::vector<DepotPacer> pacers_;
  std::vector<Stance> all_;
};

}  // namespace voxplan::planning
