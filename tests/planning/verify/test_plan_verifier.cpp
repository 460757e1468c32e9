// The plan verifier fed broken plans: delivery plans and construction plans with one fault each.
#include <gtest/gtest.h>

#include <limits>

#include "support/configurations.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/deliveries/deliveries.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
namespace {

const PlanExpectations kDeliveries{{}, PlanMode::deliveries};

Scenario block() {
  return make_scenario("block", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)));
}

Plan small_plan(std::uint64_t seed) { return plan_deliveries(block(), {4, 3, seed, {}, {}}); }

ConstructionResult build_block(const std::vector<Cell>& cells, std::size_t teams) {
  ConstructionOptions options;
  options.teams = teams;
  return plan_construction(make_scenario("block", geometry::Configuration(cells)), options);
}

// Each broken plan must be refused with the right fault.
class BrokenPlans : public ::testing::Test {
 protected:
  Scenario scenario = block();
  Plan plan = small_plan(3);
  void expect_refused(const Plan& broken, PlanFault rule, const std::string& fault) {
    const PlanVerdict v = verify_plan(scenario, broken, kDeliveries);
    EXPECT_FALSE(v);
    EXPECT_EQ(v.fault, rule) << to_string(v.fault) << ": " << v.message;
    EXPECT_NE(v.message.find(fault), std::string::npos) << v.message;
  }
};

TEST_F(BrokenPlans, ValidAsPlanned) { EXPECT_TRUE(verify_plan(scenario, plan, kDeliveries)); }

TEST_F(BrokenPlans, Collision) {
  Plan broken = plan;
  broken.robots[1].stances = broken.robots[0].stances;  // legal moves, but in robot 0's body
  expect_refused(broken, PlanFault::collision, "SOLL-E bodies collide");
}

// Poses held as runs let a plan claim 10^15 steps in a few bytes (a plan file of "pose_runs"):
// the verifier checks the steps where something changes, so it answers at once — valid for robots
// that wait at their endpoints all that time, and a teleport at step 10^14 refused at that step.
TEST_F(BrokenPlans, AHugeMakespanIsCheckedWhereSomethingChanges) {
  constexpr std::int64_t kSteps = 1'000'000'000'000'000;
  Plan longer = plan;
  longer.makespan = kSteps - 1;
  for (RobotTrajectory& r : longer.robots) r.stances.resize(static_cast<std::size_t>(kSteps));
  EXPECT_TRUE(verify_plan(scenario, longer, kDeliveries));
  Plan broken = longer;
  constexpr std::size_t kLate = 100'000'000'000'000;
  broken.robots[0].stances.set(
      kLate, Stance::of({{-4, 5, 0}, Direction::plus_z}, {{-4, 6, 0}, Direction::plus_z}));
  const PlanVerdict v = verify_plan(scenario, broken, kDeliveries);
  EXPECT_EQ(v.fault, PlanFault::move) << v.message;
  EXPECT_EQ(v.t, static_cast<std::int64_t>(kLate));
  // A robot that walks off at the end, its last step a step away from home.
  Plan away = longer;
  away.robots[1].stances.set(static_cast<std::size_t>(kSteps - 1), away.robots[1].stances[1]);
  EXPECT_FALSE(verify_plan(scenario, away, kDeliveries));
}

TEST_F(BrokenPlans, Teleport) {
  Plan broken = plan;
  auto& stances = broken.robots[0].stances;
  std::size_t t = 1;
  while (t < stances.size() && stances[t] == stances[0]) ++t;  // the first step it moves
  ASSERT_LT(t, stances.size());
  stances.set(t, Stance::of({{-4, 5, 0}, Direction::plus_z}, {{-4, 6, 0}, Direction::plus_z}));
  expect_refused(broken, PlanFault::move, "teleport");
}

TEST_F(BrokenPlans, FootOnACoveredFace) {
  Plan broken = plan;
  broken.robots[0].stances.set(0, Stance::of({{0, 0, 0}, Direction::plus_z},
                                             {{1, 0, 0}, Direction::plus_z}));  // under the block
  expect_refused(broken, PlanFault::pose, "not on a foothold");
}

TEST_F(BrokenPlans, LoadAwayFromEveryDepot) {
  Plan broken = plan;
  broken.depots = {{broken.base.max.x, broken.base.max.y}};  // a corner no robot loads at
  expect_refused(broken, PlanFault::load, "loads away from the depots");
}

TEST_F(BrokenPlans, MissingLoad) {
  Plan broken = plan;
  for (auto it = broken.events.begin(); it != broken.events.end(); ++it) {
    if (it->type == PlanEvent::load) {
      broken.events.erase(it);
      break;
    }
  }
  expect_refused(broken, PlanFault::handoff, "never loaded");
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
  expect_refused(broken, PlanFault::endpoint, "does not end at its endpoint");
}

TEST_F(BrokenPlans, PlacementsByNoTeamAreRefused) {
  // A construction plan without robots (whose placements would also close a unit-wide gap): no
  // placement without a team of the plan.
  const Scenario row =
      make_scenario("row", geometry::Configuration({{0, 0, 1}, {1, 0, 1}, {2, 0, 1}}));
  Plan broken;
  broken.base = row.base;
  broken.depots = row.depots;
  broken.makespan = 3;
  broken.events = {{0, PlanEvent::place, 0, std::nullopt, Cell{0, 0, 1}},
                   {1, PlanEvent::place, 0, std::nullopt, Cell{2, 0, 1}},
                   {2, PlanEvent::place, 0, std::nullopt, Cell{1, 0, 1}}};
  const PlanVerdict v = verify_plan(row, broken);
  EXPECT_FALSE(v);
  EXPECT_EQ(v.fault, PlanFault::contract);
  EXPECT_NE(v.message.find("names no team"), std::string::npos) << v.message;
}

TEST(PlanVerifier, APlacementNeedsItsTeamsHandOffCraneAndBolter) {
  // One voxel placed at (3, 3, 1) by team 0: a crane standing beside it and a bolter in the base
  // below — but no cargo robot ever handed the voxel over.
  const Scenario one = make_scenario("one", geometry::Configuration({{3, 3, 1}}));
  Plan plan;
  plan.base = one.base;
  plan.depots = one.depots;
  plan.makespan = 1;
  RobotTrajectory crane{0, RobotKind::soll_e, Role::crane, 0, {}, {}};
  const Stance beside = Stance::of({{4, 3, 0}, Direction::plus_z}, {{5, 3, 0}, Direction::plus_z});
  crane.stances = {beside, beside};
  RobotTrajectory bolter{1, RobotKind::mmic_i, Role::bolter, 0, {}, {{3, 3, 0}, {3, 3, 0}}};
  RobotTrajectory cargo{2, RobotKind::soll_e, Role::cargo, 0, {}, {}};
  const Stance apart = Stance::of({{0, 3, 0}, Direction::plus_z}, {{1, 3, 0}, Direction::plus_z});
  cargo.stances = {apart, apart};
  plan.robots = {crane, bolter, cargo};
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
    k.stances.set(t, aside);
    moved = true;
    break;
  }
  ASSERT_TRUE(moved);
  const PlanVerdict v = verify_plan(built.site, wiggle);
  EXPECT_FALSE(v);
  EXPECT_NE(v.message.find("without the crane that took it holding it still"), std::string::npos)
      << v.message;
}

// A plan that only claims a long makespan is refused before its steps are walked (it hung), and
// INT64_MAX steps (makespan + 1 overflowed) are no step count.
TEST(PlanVerifier, AClaimedMakespanIsNotWalkedForNothing) {
  Plan empty;
  empty.base = block().base;
  empty.depots = block().depots;
  empty.prebuilt = true;
  empty.makespan = 1'000'000'000'000'000;
  PlanVerdict v = verify_plan(block(), empty, kDeliveries);
  EXPECT_EQ(v.fault, PlanFault::malformed) << v.message;
  EXPECT_NE(v.message.find("no robot and no event"), std::string::npos) << v.message;
  empty.makespan = std::numeric_limits<std::int64_t>::max();
  v = verify_plan(block(), empty, kDeliveries);
  EXPECT_EQ(v.fault, PlanFault::malformed) << v.message;
  EXPECT_NE(v.message.find("is not a step count"), std::string::npos) << v.message;
  empty.makespan = -3;
  EXPECT_EQ(verify_plan(block(), empty, kDeliveries).fault, PlanFault::malformed);
  empty.makespan = 0;  // nothing to do, nothing done: valid
  EXPECT_TRUE(verify_plan(block(), empty, kDeliveries));
}

TEST(PlanVerifier, RejectsBrokenBuilds) {
  const auto r = build_block(testing::box(0, 0, 1, 2, 2, 1), 1);
  ASSERT_TRUE(verify_plan(r.site, r.plan));
  auto first = [](Plan& plan, PlanEvent::Type type) {
    return std::find_if(plan.events.begin(), plan.events.end(),
                        [&](const PlanEvent& e) { return e.type == type; });
  };
  {
    Plan broken = r.plan;  // no hand-off before the placement
    broken.events.erase(first(broken, PlanEvent::handoff));
    const PlanVerdict v = verify_plan(r.site, broken);
    EXPECT_FALSE(v);
  }
  {
    Plan broken = r.plan;  // placed before the bolting is done
    first(broken, PlanEvent::place)->t -= 1;
    const PlanVerdict v = verify_plan(r.site, broken);
    ASSERT_FALSE(v);
    EXPECT_NE(v.message.find("before the hand-off and the bolting are done"), std::string::npos)
        << v.message;
  }
  {
    Plan broken = r.plan;  // the bolter wanders off while bolting
    const auto place = first(broken, PlanEvent::place);
    RobotTrajectory& bolter = broken.robots[2];
    ASSERT_EQ(bolter.role, Role::bolter);
    bolter.cells.set(static_cast<std::size_t>(place->t - 1), bolter.cells.front());
    EXPECT_FALSE(verify_plan(r.site, broken));
  }
}

// The contract: each rule broken alone in a valid construction plan, and a valid delivery plan
// checked as the wrong mode.
TEST(PlanVerifier, TakesTheModelAndTheModeFromTheCallerNotThePlan) {
  const auto r = build_block(testing::box(0, 0, 1, 2, 2, 1), 2);
  ASSERT_TRUE(verify_plan(r.site, r.plan));
  auto expect_contract = [&](const Plan& broken, const std::string& what,
                             const PlanExpectations& expected = {}) {
    const PlanVerdict v = verify_plan(r.site, broken, expected);
    EXPECT_EQ(v.fault, PlanFault::contract) << what << ": " << v.message;
    EXPECT_NE(v.message.find(what), std::string::npos) << v.message;
  };
  Plan broken = r.plan;
  broken.timings.bolt = -1;  // the plan's own timings say bolting takes no time at all
  expect_contract(broken, "not the robot model's");
  RobotModel slow;
  slow.timings.bolt = 4;  // the caller's robots bolt slower than the plan assumed
  expect_contract(r.plan, "not the robot model's", {slow, PlanMode::construction});
  broken = r.plan;
  broken.prebuilt = true;
  expect_contract(broken, "cannot start with the target prebuilt");
  expect_contract(r.plan, "a delivery plan starts with the target prebuilt", kDeliveries);
  broken = r.plan;
  broken.robots[4].id = broken.robots[1].id;
  expect_contract(broken, "share the id");
  broken = r.plan;
  broken.robots.pop_back();  // team 1 without its bolter
  expect_contract(broken, "team 1 is not one cargo robot, one crane and one bolter");
  broken = r.plan;
  broken.robots[2].kind = RobotKind::soll_e;  // a bolter that is a SOLL-E
  broken.robots[2].stances.assign(broken.robots[2].cells.size(), broken.robots[0].stances[0]);
  expect_contract(broken, "is not a team's cargo SOLL-E");
  broken = r.plan;
  for (PlanEvent& e : broken.events)
    if (e.type == PlanEvent::place) e.team = 7;
  expect_contract(broken, "names no team of the plan");
  broken = r.plan;
  broken.events.erase(std::find_if(broken.events.begin(), broken.events.end(),
                                   [](const PlanEvent& e) { return e.type == PlanEvent::place; }));
  expect_contract(broken, "places 3 voxels of a target of 4");
  broken = r.plan;
  broken.depots = {{broken.base.max.x + 3, 0}};
  expect_contract(broken, "is not a cell of the base");
  broken = r.plan;
  broken.base.max.x -= 2;  // smaller than the scenario's default base
  expect_contract(broken, "does not hold the scenario's default base");
  Scenario given = r.site;
  given.base_given = given.depots_given = true;
  broken = r.plan;
  broken.base.max.x += 1;
  const PlanVerdict other_base = verify_plan(given, broken);
  EXPECT_NE(other_base.message.find("not the scenario's"), std::string::npos) << other_base.message;
  broken = r.plan;
  broken.depots = {{broken.base.min.x, broken.base.min.y}};
  const PlanVerdict other_depot = verify_plan(given, broken);
  EXPECT_NE(other_depot.message.find("depots are not the scenario's"), std::string::npos)
      << other_depot.message;
  // And a delivery plan is no construction.
  const Plan deliveries = small_plan(3);
  EXPECT_TRUE(verify_plan(block(), deliveries, kDeliveries));
  EXPECT_EQ(verify_plan(block(), deliveries).fault, PlanFault::contract);
}

}  // namespace
}  // namespace voxplan::planning
