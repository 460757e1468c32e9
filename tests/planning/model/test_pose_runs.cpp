#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "voxplan/planning/model/pose_runs.hpp"

namespace voxplan::planning {
namespace {

// Poses are small integers here, so that random edits often repeat a neighbour's pose.
using Runs = PoseRuns<int>;

// The runs hold the same poses as `steps`, and in canonical form: they start at 0, grow strictly,
// and adjacent runs differ (so that == compares poses step by step).
void expect_holds(const Runs& runs, const std::vector<int>& steps) {
  ASSERT_EQ(runs.size(), steps.size());
  ASSERT_EQ(runs.empty(), steps.empty());
  for (std::size_t t = 0; t < steps.size(); ++t) ASSERT_EQ(runs[t], steps[t]) << "step " << t;
  EXPECT_EQ(std::vector<int>(runs.begin(), runs.end()), steps);
  const auto& r = runs.runs();
  if (steps.empty()) {
    EXPECT_TRUE(r.empty());
    return;
  }
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.front().from, 0);
  std::size_t changes = 0;
  for (std::size_t t = 1; t < steps.size(); ++t) changes += steps[t] != steps[t - 1];
  EXPECT_EQ(r.size(), changes + 1);
  for (std::size_t k = 1; k < r.size(); ++k) {
    EXPECT_LT(r[k - 1].from, r[k].from);
    EXPECT_NE(r[k - 1].pose, r[k].pose);
  }
  EXPECT_EQ(runs.front(), steps.front());
  EXPECT_EQ(runs.back(), steps.back());
}

TEST(PoseRuns, AWaitIsOneRun) {
  Runs runs{7, 7, 7, 8, 8, 7};
  expect_holds(runs, {7, 7, 7, 8, 8, 7});
  EXPECT_EQ(runs.runs().size(), 3u);
  EXPECT_EQ(runs.run_bounds(1), (std::pair<std::int64_t, std::int64_t>{0, 3}));
  EXPECT_EQ(runs.run_bounds(5), (std::pair<std::int64_t, std::int64_t>{5, 6}));
  runs.resize(1000);  // the robot waits at its last pose: still three runs
  EXPECT_EQ(runs.size(), 1000u);
  EXPECT_EQ(runs.runs().size(), 3u);
  EXPECT_EQ(runs[999], 7);
  EXPECT_THROW((void)runs.at(1000), std::out_of_range);
  runs.resize(4);
  expect_holds(runs, {7, 7, 7, 8});
  runs.set(3, 7);  // the runs around merge
  expect_holds(runs, {7, 7, 7, 7});
  EXPECT_EQ(runs.runs().size(), 1u);
  EXPECT_EQ(runs, Runs({7, 7, 7, 7}));
  EXPECT_FALSE(runs == Runs({7, 7, 7}));
  Runs none;
  EXPECT_THROW(none.resize(3), std::invalid_argument) << "no pose to hold on";
  none.resize(3, 5);
  expect_holds(none, {5, 5, 5});
}

// Random edits of every kind, each checked against a vector holding one pose per step.
TEST(PoseRuns, RandomEditsHoldWhatAVectorHolds) {
  std::mt19937 rng(20261222);
  for (int round = 0; round < 200; ++round) {
    Runs runs;
    std::vector<int> steps;
    for (int edit = 0; edit < 60; ++edit) {
      const int pose = static_cast<int>(rng() % 3);
      const std::size_t n = rng() % 12;
      switch (steps.empty() ? rng() % 2 : rng() % 7) {
        case 0:
          runs.push_back(pose);
          steps.push_back(pose);
          break;
        case 1:
          runs.assign(n, pose);
          steps.assign(n, pose);
          break;
        case 2: {  // cut, or hold the last pose on
          const std::size_t to = rng() % (steps.size() + 8);
          runs.resize(to);
          steps.resize(to, steps.back());
          break;
        }
        case 3: {
          const std::size_t to = rng() % (steps.size() + 8);
          runs.resize(to, pose);
          steps.resize(to, pose);
          break;
        }
        case 4: {
          const std::size_t t = rng() % steps.size();
          runs.set(t, pose);
          steps[t] = pose;
          break;
        }
        case 5: {  // a part of itself appended, as the builder restores a saved plan
          const std::size_t from = rng() % (steps.size() + 2);
          const Runs tail = runs.suffix(from);
          const std::vector<int> expected(
              steps.begin() + static_cast<std::ptrdiff_t>(std::min(from, steps.size())),
              steps.end());
          expect_holds(tail, expected);
          runs.append(tail);
          steps.insert(steps.end(), expected.begin(), expected.end());
          break;
        }
        default: {
          const std::vector<int> more(n, pose);
          runs.append(more.begin(), more.end());
          steps.insert(steps.end(), more.begin(), more.end());
          break;
        }
      }
      expect_holds(runs, steps);
      if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_EQ(runs, Runs(steps.begin(), steps.end()));
  }
}

}  // namespace
}  // namespace voxplan::planning
