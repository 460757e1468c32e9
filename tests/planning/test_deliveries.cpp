// The delivery mode end to end, and the plan verifier fed broken plans.
#include <gtest/gtest.h>

#include "support/configurations.hpp"
#include "voxplan/planning/construction.hpp"
#include "voxplan/planning/deliveries.hpp"
#include "voxplan/planning/plan_verifier.hpp"

namespace voxplan::planning {
namespace {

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
    const PlanVerdict verdict = verify_plan(s, plan);
    ASSERT_TRUE(verdict) << "seed " << seed << ": " << verdict.message;
    EXPECT_EQ(plan.events.size(), 2 * plan.robots.size() * 3);
    EXPECT_GT(plan.makespan, 0);
  }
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
  EXPECT_TRUE(verify_plan(block(), many));
  const Scenario given =
      make_scenario("given", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)),
                    BaseRectangle{{-4, -4}, {9, 9}});
  EXPECT_THROW(plan_deliveries(given, {200, 1, 1, {}, {}}), IllFormedScenario);
}

TEST(Deliveries, UsesTheEndpointsTheScenarioLists) {
  const std::vector<BaseCell> listed{{-4, -4}, {9, -4}, {9, 9}};
  const Scenario s = make_scenario("block", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)),
                                   std::nullopt, std::nullopt, listed);
  const Plan plan = plan_deliveries(s, {3, 2, 1, {}, {}});
  ASSERT_TRUE(verify_plan(s, plan));
  for (std::size_t r = 0; r < 3; ++r) {
    const auto cells = stance_cells(plan.robots[r].stances.front());
    EXPECT_NE(std::find(cells.begin(), cells.end(), Cell{listed[r].x, listed[r].y, 1}),
              cells.end());
  }
  EXPECT_THROW(plan_deliveries(s, {4, 1, 1, {}, {}}), IllFormedScenario);
  // A listed cell boxed in by the depot and other listed cells has nowhere for a second foot.
  const Scenario boxed =
      make_scenario("boxed", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)), std::nullopt,
                    BaseCell{-4, -3}, {{-4, -4}, {-3, -4}});
  EXPECT_THROW(plan_deliveries(boxed, {1, 1, 1, {}, {}}), IllFormedScenario);
}

// Each broken plan must be refused with the right fault.
class BrokenPlans : public ::testing::Test {
 protected:
  Scenario scenario = block();
  Plan plan = small_plan(3);
  void expect_refused(const Plan& broken, const std::string& fault) {
    const PlanVerdict v = verify_plan(scenario, broken);
    EXPECT_FALSE(v);
    EXPECT_NE(v.message.find(fault), std::string::npos) << v.message;
  }
};

TEST_F(BrokenPlans, ValidAsPlanned) { EXPECT_TRUE(verify_plan(scenario, plan)); }

TEST_F(BrokenPlans, Collision) {
  Plan broken = plan;
  broken.robots[1].stances = broken.robots[0].stances;  // legal moves, but in robot 0's body
  expect_refused(broken, "SOLL-E bodies collide");
}

TEST_F(BrokenPlans, Teleport) {
  Plan broken = plan;
  auto& stances = broken.robots[0].stances;
  std::size_t t = 1;
  while (t < stances.size() && stances[t] == stances[0]) ++t;  // the first step it moves
  ASSERT_LT(t, stances.size());
  stances[t] = Stance::of({{-4, 5, 0}, Direction::plus_z}, {{-4, 6, 0}, Direction::plus_z});
  expect_refused(broken, "teleport");
}

TEST_F(BrokenPlans, FootOnACoveredFace) {
  Plan broken = plan;
  broken.robots[0].stances[0] = Stance::of({{0, 0, 0}, Direction::plus_z},
                                           {{1, 0, 0}, Direction::plus_z});  // under the block
  expect_refused(broken, "not on a foothold");
}

TEST_F(BrokenPlans, MissingLoad) {
  Plan broken = plan;
  for (auto it = broken.events.begin(); it != broken.events.end(); ++it) {
    if (it->type == PlanEvent::load) {
      broken.events.erase(it);
      break;
    }
  }
  expect_refused(broken, "never loaded");
}

TEST_F(BrokenPlans, RobotThatNeverReturns) {
  Plan broken = plan;
  // Cut the plan short in the middle of robot 0's first trip.
  std::int64_t t = 1;
  while (broken.robots[0].stances[static_cast<std::size_t>(t)] == broken.robots[0].stances[0]) ++t;
  broken.makespan = t;
  for (auto& r : broken.robots) r.stances.resize(static_cast<std::size_t>(t) + 1);
  broken.events.erase(std::remove_if(broken.events.begin(), broken.events.end(),
                                     [&](const PlanEvent& e) { return e.t > t; }),
                      broken.events.end());
  expect_refused(broken, "does not end at its endpoint");
}

TEST_F(BrokenPlans, VoxelPushedIntoAGap) {
  // A construction plan without robots whose placements close a unit-wide gap.
  const Scenario row =
      make_scenario("row", geometry::Configuration({{0, 0, 1}, {1, 0, 1}, {2, 0, 1}}));
  Plan broken;
  broken.base = row.base;
  broken.depot = row.depot;
  broken.makespan = 3;
  broken.events = {{0, PlanEvent::place, 0, std::nullopt, Cell{0, 0, 1}},
                   {1, PlanEvent::place, 0, std::nullopt, Cell{2, 0, 1}},
                   {2, PlanEvent::place, 0, std::nullopt, Cell{1, 0, 1}}};
  const PlanVerdict v = verify_plan(row, broken);
  EXPECT_FALSE(v);
  EXPECT_NE(v.message.find("unit-wide gap"), std::string::npos) << v.message;
}

TEST(PlanVerifier, APlacementNeedsItsTeamsHandOffCraneAndBolter) {
  // One voxel placed at (3, 3, 1) by team 0: a crane standing beside it and a bolter in the base
  // below — but no cargo robot ever handed the voxel over.
  const Scenario one = make_scenario("one", geometry::Configuration({{3, 3, 1}}));
  Plan plan;
  plan.base = one.base;
  plan.depot = one.depot;
  plan.makespan = 1;
  RobotTrajectory crane{0, RobotKind::soll_e, Role::crane, 0, {}, {}};
  const Stance beside = Stance::of({{4, 3, 0}, Direction::plus_z}, {{5, 3, 0}, Direction::plus_z});
  crane.stances = {beside, beside};
  RobotTrajectory bolter{1, RobotKind::mmic_i, Role::bolter, 0, {}, {{3, 3, 0}, {3, 3, 0}}};
  plan.robots = {crane, bolter};
  plan.events = {{1, PlanEvent::place, 0, 0, Cell{3, 3, 1}}};
  const PlanVerdict no_handoff = verify_plan(one, plan);
  EXPECT_FALSE(no_handoff);
  EXPECT_NE(no_handoff.message.find("without a hand-off by its cargo robot"), std::string::npos)
      << no_handoff.message;

  // A real build of it, then its crane steps aside (one valid move out and back) at the placement.
  ConstructionOptions options;
  const ConstructionResult built = plan_construction(one, options);
  ASSERT_TRUE(verify_plan(built.site, built.plan)) << verify_plan(built.site, built.plan).message;
  const auto place = std::find_if(built.plan.events.begin(), built.plan.events.end(),
                                  [](const PlanEvent& e) { return e.type == PlanEvent::place; });
  const auto t = static_cast<std::size_t>(place->t);
  Structure structure(built.site);
  structure.place({3, 3, 1});
  Plan wiggle = built.plan;
  RobotTrajectory& k = wiggle.robots[1];
  ASSERT_EQ(k.role, Role::crane);
  const std::vector<Cell> cargo_cells = stance_cells(wiggle.robots[0].stances[t]);
  bool moved = false;
  for (const Stance& aside : stance_moves(structure, k.stances[t], {})) {
    bool clear = true;
    for (const Cell& c : stance_cells(aside))
      clear = clear && std::find(cargo_cells.begin(), cargo_cells.end(), c) == cargo_cells.end();
    if (!clear) continue;
    k.stances[t] = aside;
    moved = true;
    break;
  }
  ASSERT_TRUE(moved);
  const PlanVerdict v = verify_plan(built.site, wiggle);
  EXPECT_FALSE(v);
  EXPECT_NE(v.message.find("without its crane holding still"), std::string::npos) << v.message;
}

}  // namespace
}  // namespace voxplan::planning
