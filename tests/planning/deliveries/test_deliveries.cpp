// The delivery mode end to end: every plan passes the verifier.
#include <gtest/gtest.h>

#include "support/configurations.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/deliveries/deliveries.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace voxplan::planning {

using geometry::Cell;
namespace {

const PlanExpectations kDeliveries{{}, PlanMode::deliveries};

Scenario block() {
  return make_scenario("block", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)));
}

Plan small_plan(std::uint64_t seed, std::size_t robots = 4, std::size_t tasks = 3) {
  return plan_deliveries(block(), {robots, tasks, seed, {}, {}});
}

TEST(Deliveries, PlansOnManySeedsPassTheVerifier) {
  const Scenario s = block();
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Plan plan = plan_deliveries(s, {3 + seed % 4, 3, seed, {}, {}});
    const PlanVerdict verdict = verify_plan(s, plan, kDeliveries);
    ASSERT_TRUE(verdict) << "seed " << seed << ": " << verdict.message;
    EXPECT_EQ(plan.events.size(), 2 * plan.robots.size() * 3);
    EXPECT_GT(plan.makespan, 0);
  }
}

// A closed box shuts a 3x3x3 cavity in: its inside faces are footholds with hand-off stances no
// robot can reach. Tasks go only where a robot can hand off (with one robot this once failed
// "robot 0, task 19: no path").
TEST(Deliveries, ASealedCavityGetsNoTasks) {
  const Scenario s = make_scenario(
      "hollow box", geometry::Configuration(testing::minus(testing::box(0, 0, 1, 5, 5, 5),
                                                           testing::box(1, 1, 2, 3, 3, 3))));
  for (const std::size_t robots : {1, 4}) {
    const Plan plan = plan_deliveries(s, {robots, 30, 1, {}, {}});
    const PlanVerdict verdict = verify_plan(s, plan, kDeliveries);
    ASSERT_TRUE(verdict) << robots << " robots: " << verdict.message;
    std::size_t handoffs = 0;
    for (const PlanEvent& e : plan.events) {
      if (e.type != PlanEvent::handoff) continue;
      ASSERT_TRUE(e.cell.has_value());
      ++handoffs;
      EXPECT_FALSE(e.cell->x >= 1 && e.cell->x <= 3 && e.cell->y >= 1 && e.cell->y <= 3 &&
                   e.cell->z >= 2 && e.cell->z <= 4)
          << "a task in the cavity";
    }
    EXPECT_EQ(handoffs, robots * 30);
  }
}

TEST(Deliveries, RefusesMoreDeliveriesThanTheLimitBeforeAnyWork) {
  EXPECT_THROW(plan_deliveries(block(), {3000, 100000, 1, {}, {}}), std::invalid_argument);
  EXPECT_THROW(plan_deliveries(block(), {2, kMaxDeliveries / 2 + 1, 1, {}, {}}),
               std::invalid_argument);
}

TEST(Deliveries, SameSeedSamePlan) {
  const Plan a = small_plan(7), b = small_plan(7);
  ASSERT_EQ(a.makespan, b.makespan);
  for (std::size_t r = 0; r < a.robots.size(); ++r)
    EXPECT_EQ(a.robots[r].stances, b.robots[r].stances);
}

TEST(Deliveries, ADefaultBaseGrowsForManyRobotsAGivenOneDoesNot) {
  const Scenario grown = site_for_robots(block(), 48);
  EXPECT_GT(grown.base.max.x - grown.base.min.x, 6 + 2 * kDefaultBaseMargin);
  const Plan many =
      plan_deliveries(block(), {20, 1, 5, {}, {}});  // more robots than the default rim holds
  EXPECT_EQ(many.robots.size(), 20u);
  EXPECT_GT(many.base.max.x, 9);
  EXPECT_TRUE(verify_plan(block(), many, kDeliveries));
  const Scenario given =
      make_scenario("given", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)),
                    BaseRectangle{{-4, -4}, {9, 9}});
  EXPECT_THROW(plan_deliveries(given, {200, 1, 1, {}, {}}), IllFormedScenario);
}

TEST(Deliveries, UsesTheEndpointsTheScenarioLists) {
  const std::vector<BaseCell> listed{{-4, -4}, {9, -4}, {9, 9}};
  const Scenario s = make_scenario("block", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)),
                                   std::nullopt, {}, listed);
  const Plan plan = plan_deliveries(s, {3, 2, 1, {}, {}});
  ASSERT_TRUE(verify_plan(s, plan, kDeliveries));
  for (std::size_t r = 0; r < 3; ++r) {
    const auto cells = stance_cells(plan.robots[r].stances.front());
    EXPECT_NE(std::find(cells.begin(), cells.end(), Cell{listed[r].x, listed[r].y, 1}),
              cells.end());
  }
  EXPECT_THROW(plan_deliveries(s, {4, 1, 1, {}, {}}), IllFormedScenario);
  // A listed cell boxed in by the depot and other listed cells has nowhere for a second foot.
  const Scenario boxed =
      make_scenario("boxed", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)), std::nullopt,
                    {{-4, -3}}, {{-4, -4}, {-3, -4}});
  EXPECT_THROW(plan_deliveries(boxed, {1, 1, 1, {}, {}}), IllFormedScenario);
}

}  // namespace
}  // namespace voxplan::planning
