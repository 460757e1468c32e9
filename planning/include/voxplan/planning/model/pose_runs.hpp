// A robot's poses at steps 0, 1, ..., held as runs: each pose once, with the step it starts at.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace voxplan::planning {

/// The poses of one robot at steps 0, 1, ..., size() - 1, stored as runs: a run is a pose and the
/// first step it holds from, up to the next run's step (the last run up to size() - 1). Adjacent
/// runs always hold different poses, so two PoseRuns are equal exactly when they hold the same pose
/// at every step. A robot waits most of a long build (cranes and bolters for their voxel, everyone
/// parked at the end): runs hold a build of 10^5 voxels in a fraction of the memory one pose per
/// step needs (docs/robot-model.md, "Plan JSON"). Reads by step are O(log runs); appends and
/// truncations at the end O(1) amortised (O(runs dropped)).
template <class Pose>
class PoseRuns {
 public:
  struct Run {
    std::int64_t from = 0;  ///< the first step of the run
    Pose pose{};
    friend bool operator==(const Run&, const Run&) = default;
  };

  /// The poses of consecutive steps, from step 0.
  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Pose;
    using difference_type = std::ptrdiff_t;
    using pointer = const Pose*;
    using reference = const Pose&;
    const_iterator() = default;
    reference operator*() const { return (*runs_)[run_].pose; }
    pointer operator->() const { return &(*runs_)[run_].pose; }
    const_iterator& operator++() {
      ++step_;
      if (run_ + 1 < runs_->size() && (*runs_)[run_ + 1].from == step_) ++run_;
      return *this;
    }
    const_iterator operator++(int) {
      const_iterator before = *this;
      ++*this;
      return before;
    }
    friend bool operator==(const const_iterator& a, const const_iterator& b) {
      return a.step_ == b.step_;
    }

   private:
    friend class PoseRuns;
    const_iterator(const std::vector<Run>* runs, std::int64_t step, std::size_t run)
        : runs_(runs), step_(step), run_(run) {}
    const std::vector<Run>* runs_ = nullptr;
    std::int64_t step_ = 0;
    std::size_t run_ = 0;
  };

  PoseRuns() = default;
  PoseRuns(std::initializer_list<Pose> poses) { append(poses.begin(), poses.end()); }
  template <std::input_iterator It>
  PoseRuns(It first, It last) {
    append(first, last);
  }

  /// The number of steps held (the last step + 1).
  std::size_t size() const { return static_cast<std::size_t>(steps_); }
  bool empty() const { return steps_ == 0; }
  /// The pose at step t. Precondition: t < size(). O(log runs).
  const Pose& operator[](std::size_t t) const { return run_at(static_cast<std::int64_t>(t)).pose; }
  /// The pose at step t, or std::out_of_range.
  const Pose& at(std::size_t t) const {
    if (t >= size()) throw std::out_of_range("PoseRuns::at: no pose at that step");
    return (*this)[t];
  }
  const Pose& front() const { return runs_.front().pose; }
  const Pose& back() const { return runs_.back().pose; }
  const_iterator begin() const { return {&runs_, 0, 0}; }
  const_iterator end() const { return {&runs_, steps_, runs_.empty() ? 0 : runs_.size() - 1}; }
  /// The runs, by step; runs().size() is the number of changes of pose plus one.
  const std::vector<Run>& runs() const { return runs_; }
  /// The first step of the run holding step t and the one after it (size() for the last run).
  /// Precondition: t < size(). O(log runs).
  std::pair<std::int64_t, std::int64_t> run_bounds(std::size_t t) const {
    const auto it = run_iterator(static_cast<std::int64_t>(t));
    const auto next = std::next(it);
    return {it->from, next == runs_.end() ? steps_ : next->from};
  }

  /// Appends the pose of the next step.
  void push_back(const Pose& pose) {
    if (runs_.empty() || !(runs_.back().pose == pose)) runs_.push_back({steps_, pose});
    ++steps_;
  }
  /// Appends the poses of the next steps.
  template <std::input_iterator It>
  void append(It first, It last) {
    for (; first != last; ++first) push_back(*first);
  }
  /// Appends another robot's poses (or a saved part of this one's) after the last step.
  void append(const PoseRuns& more) {
    for (std::size_t i = 0; i < more.runs_.size(); ++i) {
      const std::int64_t next = i + 1 < more.runs_.size() ? more.runs_[i + 1].from : more.steps_;
      extend(static_cast<std::size_t>(steps_ + next - more.runs_[i].from), more.runs_[i].pose);
    }
  }
  /// Keeps the first n steps (n <= size()), or holds the last pose on up to n steps (then it must
  /// have one: std::invalid_argument if empty()).
  void resize(std::size_t n) {
    if (n > size()) {
      if (runs_.empty()) throw std::invalid_argument("PoseRuns::resize: no pose to hold on");
      steps_ = static_cast<std::int64_t>(n);
      return;
    }
    const auto steps = static_cast<std::int64_t>(n);
    while (!runs_.empty() && runs_.back().from >= steps) runs_.pop_back();
    steps_ = steps;
  }
  /// Keeps the first n steps (n <= size()), or appends `pose` up to n steps.
  void resize(std::size_t n, const Pose& pose) {
    if (n <= size()) {
      resize(n);
    } else {
      extend(n, pose);
    }
  }
  /// Makes `pose` the pose at step t (a test breaking a plan, a reader). Precondition: t < size().
  /// O(runs).
  void set(std::size_t t, const Pose& pose) {
    const auto step = static_cast<std::int64_t>(t);
    const auto it = run_iterator(step);
    if (it->pose == pose) return;
    const auto index = static_cast<std::size_t>(it - runs_.begin());
    const std::int64_t end = index + 1 < runs_.size() ? runs_[index + 1].from : steps_;
    const Run old = runs_[index];
    std::vector<Run> parts;
    if (old.from < step) parts.push_back(old);
    parts.push_back({step, pose});
    if (step + 1 < end) parts.push_back({step + 1, old.pose});
    runs_.erase(runs_.begin() + static_cast<std::ptrdiff_t>(index));
    runs_.insert(runs_.begin() + static_cast<std::ptrdiff_t>(index), parts.begin(), parts.end());
    // Merge with the runs around, where they now hold the same pose.
    const std::size_t first = index == 0 ? 1 : index;
    const std::size_t last = std::min(runs_.size(), index + parts.size() + 1);
    std::size_t kept = first;
    for (std::size_t i = first; i < runs_.size(); ++i) {
      if (i < last && runs_[i].pose == runs_[kept - 1].pose) continue;
      runs_[kept++] = runs_[i];
    }
    runs_.resize(kept);
  }
  /// The poses from step `from` on (an empty list if from >= size()).
  PoseRuns suffix(std::size_t from) const {
    PoseRuns rest;
    const auto start = static_cast<std::int64_t>(from);
    if (start >= steps_) return rest;
    for (auto it = run_iterator(start); it != runs_.end(); ++it)
      rest.runs_.push_back({std::max(it->from, start) - start, it->pose});
    rest.steps_ = steps_ - start;
    return rest;
  }
  void clear() {
    runs_.clear();
    steps_ = 0;
  }
  /// `pose` at steps 0 .. n - 1.
  void assign(std::size_t n, const Pose& pose) {
    clear();
    extend(n, pose);
  }
  friend bool operator==(const PoseRuns& a, const PoseRuns& b) {
    return a.steps_ == b.steps_ && a.runs_ == b.runs_;
  }

 private:
  // Appends `pose` on the steps size() .. n - 1 (n > size()).
  void extend(std::size_t n, const Pose& pose) {
    if (static_cast<std::int64_t>(n) <= steps_) return;
    if (runs_.empty() || !(runs_.back().pose == pose)) runs_.push_back({steps_, pose});
    steps_ = static_cast<std::int64_t>(n);
  }
  typename std::vector<Run>::const_iterator run_iterator(std::int64_t t) const {
    return std::prev(
        std::upper_bound(runs_.begin(), runs_.end(), t,
                         [](std::int64_t step, const Run& r) { return step < r.from; }));
  }
  const Run& run_at(std::int64_t t) const { return *run_iterator(t); }

  std::vector<Run> runs_;
  std::int64_t steps_ = 0;
};

}  // namespace voxplan::planning
