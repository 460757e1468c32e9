// Sweeps: shards partition the runs, results do not depend on the threads, a stalled build is
// recorded and the others kept.
#include <gtest/gtest.h>

#include "support/configurations.hpp"
#include "voxplan/planning/construction/sweep.hpp"

namespace voxplan::planning {

using geometry::Cell;
namespace {

Scenario scenario_of(const std::string& name, const std::vector<Cell>& cells) {
  return make_scenario(name, geometry::Configuration(cells));
}

TEST(Sweep, ShardsPartitionTheRuns) {
  const std::vector<OrderKind> orders{OrderKind::paper, OrderKind::sorted};
  const auto all = sweep_runs(3, {.orders = orders, .teams_min = 1, .teams_max = 16});
  EXPECT_EQ(all.size(), 96u);
  std::multiset<std::tuple<std::size_t, int, std::size_t>> seen;
  for (std::size_t i = 0; i < 5; ++i) {
    for (const SweepRun& r :
         sweep_runs(3, {.orders = orders, .teams_min = 1, .teams_max = 16}, i, 5))
      seen.emplace(r.scenario, static_cast<int>(r.order), r.teams);
  }
  EXPECT_EQ(seen.size(), all.size());
  for (const SweepRun& r : all)
    EXPECT_EQ(seen.count({r.scenario, static_cast<int>(r.order), r.teams}), 1u);
  EXPECT_THROW(sweep_runs(3, {.orders = orders, .teams_min = 1, .teams_max = 16}, 5, 5),
               std::invalid_argument);
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfThreads) {
  const std::vector<Scenario> scenarios = {
      scenario_of("block", testing::box(0, 0, 1, 3, 3, 2)),
      scenario_of("overhang", {{1, 0, 1}, {1, 0, 2}, {0, 0, 2}})};
  const auto runs = sweep_runs(2, {.teams_min = 1, .teams_max = 3});
  const auto one = run_sweep(scenarios, runs, {}, 1), two = run_sweep(scenarios, runs, {}, 2);
  ASSERT_EQ(one.size(), runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(one[i].makespan, two[i].makespan);
    EXPECT_EQ(one[i].baseline, two[i].baseline);
    EXPECT_EQ(one[i].lower_bound, two[i].lower_bound);
  }
  // The baseline is the single-team sorted time over the teams; the overhang has none.
  const auto& block_sorted_1 = one[3];
  ASSERT_EQ(block_sorted_1.run.order, OrderKind::sorted);
  ASSERT_EQ(block_sorted_1.run.teams, 1u);
  EXPECT_DOUBLE_EQ(*one[1].baseline, static_cast<double>(*block_sorted_1.makespan) / 2);
  EXPECT_FALSE(one[6].baseline);
  EXPECT_FALSE(one[9].makespan);  // overhang, sorted order
  EXPECT_NE(one[9].error.find("overhang"), std::string::npos);
}

// A planner that can search nothing stalls (a fresh look multiplies the budget, and 1 expansion
// times it is enough for this block): the build says so with its own exception, and a sweep
// records the stalled runs (and goes on) instead of losing the rest.
TEST(Sweep, AStalledBuildIsRecordedNotThrown) {
  const Scenario s = scenario_of("block", testing::box(0, 0, 1, 2, 2, 2));
  ConstructionOptions starved;
  starved.limits.max_expansions = starved.trip_limits.max_expansions = 0;
  EXPECT_THROW(plan_construction(s, starved), BuildStalled);
  const auto results = run_sweep({s}, sweep_runs(1, {.teams_min = 1, .teams_max = 2}), starved, 2);
  ASSERT_EQ(results.size(), 4u);
  for (const SweepResult& r : results) {
    EXPECT_FALSE(r.makespan);
    EXPECT_TRUE(r.stalled);
    EXPECT_NE(r.error.find("stalled"), std::string::npos) << r.error;
  }
}

}  // namespace
}  // namespace voxplan::planning
