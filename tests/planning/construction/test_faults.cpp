// The fault model (docs/robot-model.md, "Faults"): boltings that fail, voxels carried back to a
// depot and placed again; every plan checked by the independent plan verifier, which must also
// refuse plans whose faults are handled wrongly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "support/builds.hpp"
#include "support/configurations.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace voxplan::planning {
namespace {

using geometry::Cell;

Scenario paper_block() {
  return make_scenario("block", geometry::Configuration(testing::box(0, 0, 1, 6, 6, 6)));
}

ConstructionResult build(const Scenario& s, std::size_t teams, double rate, std::uint64_t seed,
                         OrderKind order = OrderKind::paper, std::vector<RobotStop> stops = {},
                         WayHome way_home = ConstructionOptions{}.way_home) {
  ConstructionOptions options;
  options.way_home = way_home;
  options.teams = teams;
  options.placement_failure_rate = rate;
  options.seed = seed;
  options.order = order;
  options.robot_stops = std::move(stops);
  return plan_construction(s, options);
}

std::size_t count(const Plan& plan, PlanEvent::Type type) {
  return static_cast<std::size_t>(std::count_if(
      plan.events.begin(), plan.events.end(), [&](const PlanEvent& e) { return e.type == type; }));
}

// Every robot waits `by` steps at step `at`, and every later event is `by` steps later: a plan
// that stays valid if it was (a time dilation, to make room for a bolt tried again).
Plan dilate(const Plan& plan, std::int64_t at, std::int64_t by) {
  Plan out = plan;
  const auto i = static_cast<std::size_t>(at);
  const auto n = static_cast<std::size_t>(by);
  auto wait = [&](auto& poses) {
    const auto rest = poses.suffix(i);
    poses.resize(i);
    poses.resize(i + n, rest.front());
    poses.append(rest);
  };
  for (RobotTrajectory& r : out.robots) {
    if (r.kind == RobotKind::soll_e)
      wait(r.stances);
    else
      wait(r.cells);
  }
  for (PlanEvent& e : out.events)
    if (e.t > at) e.t += by;
  out.makespan += by;
  return out;
}

TEST(Faults, ThePapersBlockBuildsWithFivePercentOfBoltsFailing) {
  const Scenario s = paper_block();
  const ConstructionResult r = build(s, 4, 0.05, 1);
  testing::expect_valid_build(s, r, "5 % failed bolts, 4 teams");
  EXPECT_GT(r.failed_placements, 0u);
  EXPECT_EQ(count(r.plan, PlanEvent::fail), r.failed_placements);
  EXPECT_EQ(count(r.plan, PlanEvent::unload), r.returned_voxels);
  // Every failed voxel was loaded again: one load per placement and per failure.
  EXPECT_EQ(count(r.plan, PlanEvent::load), s.target.size() + r.returned_voxels);
  const ConstructionResult fault_free = build(s, 4, 0, 1);
  EXPECT_EQ(fault_free.failed_placements, 0u);
  EXPECT_GT(r.build_time, fault_free.build_time) << "failures cost time";
}

TEST(Faults, ManySeedsRatesTeamsAndBothOrdersGiveValidPlans) {
  const Scenario small =
      make_scenario("small", geometry::Configuration(testing::box(0, 0, 1, 4, 4, 3)));
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (const double rate : {0.1, 0.3, 0.6}) {
      const std::size_t teams = 1 + seed % 4;
      const OrderKind order = seed % 2 ? OrderKind::paper : OrderKind::sorted;
      const ConstructionResult r = build(small, teams, rate, seed, order);
      const std::string what = "seed " + std::to_string(seed) + ", rate " + std::to_string(rate) +
                               ", " + std::to_string(teams) + " teams";
      testing::expect_valid_build(small, r, what);
      EXPECT_EQ(count(r.plan, PlanEvent::fail), r.failed_placements) << what;
    }
  }
}

TEST(Faults, TheSameSeedDrawsTheSameFaults) {
  const Scenario s =
      make_scenario("small", geometry::Configuration(testing::box(0, 0, 1, 4, 4, 2)));
  const ConstructionResult a = build(s, 2, 0.2, 7), b = build(s, 2, 0.2, 7);
  EXPECT_EQ(a.plan.makespan, b.plan.makespan);
  EXPECT_EQ(a.failed_placements, b.failed_placements);
  EXPECT_EQ(a.plan.events.size(), b.plan.events.size());
}

TEST(Faults, RatesOutsideTheModelAreRefused) {
  const Scenario s = make_scenario("one", geometry::Configuration(testing::box(0, 0, 1, 1, 1, 1)));
  for (const double rate : {-0.1, 0.95, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(build(s, 1, rate, 1), std::invalid_argument) << rate;
}

// The verifier on plans with faults: each handled wrongly in one way is refused.
TEST(Faults, TheVerifierRefusesAFailedVoxelThatVanishesOrIsUnloadedByTheWrongRobot) {
  const Scenario s =
      make_scenario("small", geometry::Configuration(testing::box(0, 0, 1, 3, 3, 2)));
  ConstructionResult r = build(s, 2, 0.3, 3);
  ASSERT_TRUE(verify_plan(r.site, r.plan));
  const auto unload = std::find_if(r.plan.events.begin(), r.plan.events.end(),
                                   [](const PlanEvent& e) { return e.type == PlanEvent::unload; });
  ASSERT_NE(unload, r.plan.events.end()) << "no voxel carried back with this seed";
  {
    // The crane never unloads it: refused at its next hand-off or, if it has none, at the end.
    Plan broken = r.plan;
    broken.events.erase(broken.events.begin() + (unload - r.plan.events.begin()));
    const PlanVerdict v = verify_plan(r.site, broken);
    EXPECT_TRUE(v.fault == PlanFault::handoff || v.fault == PlanFault::placement) << v.message;
    EXPECT_NE(v.message.find("bolt failed"), std::string::npos) << v.message;
  }
  {
    Plan broken = r.plan;  // the cargo robot, which does not hold it, unloads it
    auto& e = broken.events[static_cast<std::size_t>(unload - r.plan.events.begin())];
    e.robot -= 1;  // team k: cargo 3k, crane 3k + 1
    const PlanVerdict v = verify_plan(r.site, broken);
    EXPECT_EQ(v.fault, PlanFault::load) << v.message;
    EXPECT_NE(v.message.find("does not hold"), std::string::npos) << v.message;
  }
  {
    Plan broken = r.plan;  // unloaded on the spot, away from the depot
    auto& e = broken.events[static_cast<std::size_t>(unload - r.plan.events.begin())];
    const auto fail =
        std::find_if(r.plan.events.begin(), r.plan.events.end(), [&](const PlanEvent& f) {
          return f.type == PlanEvent::fail && f.cell == e.cell && f.t <= e.t;
        });
    ASSERT_NE(fail, r.plan.events.end());
    e.t = fail->t;
    EXPECT_FALSE(verify_plan(r.site, broken));
  }
}

// A bolt tried again in place: valid if the crane and the bolter hold still for another bolting,
// refused if the voxel is placed sooner.
TEST(Faults, ABoltTriedAgainInPlaceTakesAnotherBolting) {
  const Scenario s =
      make_scenario("small", geometry::Configuration(testing::box(0, 0, 1, 2, 2, 1)));
  const ConstructionResult r = build(s, 1, 0, 1);
  ASSERT_TRUE(verify_plan(r.site, r.plan));
  const auto place = std::find_if(r.plan.events.begin(), r.plan.events.end(),
                                  [](const PlanEvent& e) { return e.type == PlanEvent::place; });
  const std::int64_t t = place->t, bolt = r.plan.timings.bolt;
  Plan retried = dilate(r.plan, t, bolt);
  auto at = retried.events.begin() + (place - r.plan.events.begin());
  at->type = PlanEvent::fail;
  PlanEvent again = *at;
  again.type = PlanEvent::place;
  again.t = t + bolt;
  retried.events.insert(at + 1, again);
  const PlanVerdict valid = verify_plan(r.site, retried);
  EXPECT_TRUE(valid) << valid.message;

  Plan hurried = retried;
  for (PlanEvent& e : hurried.events)
    if (e.type == PlanEvent::place && e.t == t + bolt && e.cell == place->cell) e.t -= 1;
  const PlanVerdict v = verify_plan(r.site, hurried);
  EXPECT_EQ(v.fault, PlanFault::placement) << v.message;
  EXPECT_NE(v.message.find("before the hand-off and the bolting are done"), std::string::npos)
      << v.message;
}

// The test: the paper's block with a robot that stops for good and 5 % of the bolts
// failing. Its team places nothing it had not in hand; the other teams build the rest; the verifier
// checks that the stopped robot never moves again and every other robot gets home.
// The first step from `from` on at which SOLL-E `robot` of `plan` stands in no cell of the target
// and with no foot on a depot: a robot that stops there walls no voxel off (a stopped robot is not
// removed) and blocks no depot (on the paper's block, with its one depot, no voxel could be loaded
// again: the build stalls, rightly). An MMIC-I stands inside placed voxels: `from` itself.
std::int64_t off_the_target(const Scenario& s, const Plan& plan, RobotId robot, std::int64_t from) {
  const RobotTrajectory& r = plan.robots[robot];
  if (r.kind != RobotKind::soll_e) return from;
  // A cell of the target, or the cell above a depot (a foot on the depot).
  auto in_the_way = [&](const Cell& c) {
    return s.target.find(c) != geometry::kNoVoxel ||
           (c.z == 1 &&
            std::find(s.depots.begin(), s.depots.end(), BaseCell{c.x, c.y}) != s.depots.end());
  };
  for (std::int64_t t = from; t < static_cast<std::int64_t>(r.steps()); ++t) {
    const auto cells = stance_cells(r.stances[static_cast<std::size_t>(t)]);
    if (std::none_of(cells.begin(), cells.end(), in_the_way)) return t;
  }
  return from;
}

TEST(Faults, ThePapersBlockBuildsWithAStoppedRobotAndFivePercentOfBoltsFailing) {
  const Scenario s = paper_block();
  const Plan without_stops = build(s, 4, 0.05, 1).plan;
  for (RobotStop stop :
       {RobotStop{2, 300}, RobotStop{0, 200}, RobotStop{4, 100}, RobotStop{7, 600}}) {
    // The plan up to the stop is the one without it, so the robot is where that plan has it.
    stop.t = off_the_target(s, without_stops, stop.robot, stop.t);
    const std::string what =
        "robot " + std::to_string(stop.robot) + " stops at " + std::to_string(stop.t);
    const ConstructionResult r = build(s, 4, 0.05, 1, OrderKind::paper, {stop});
    testing::expect_valid_build(s, r, what);
    ASSERT_EQ(r.stops.size(), 1u) << what;
    const int team = static_cast<int>(stop.robot / 3);
    const std::int64_t in_hand = stop.t + r.plan.timings.handoff + r.plan.timings.bolt;
    for (const PlanEvent& e : r.plan.events) {
      if (e.is_team_event() && e.team == team) {
        EXPECT_LE(e.t, in_hand) << what;
      }
      if (!e.is_team_event() && e.robot / 3 == stop.robot / 3 && e.type != PlanEvent::unload &&
          e.type != PlanEvent::stop) {
        EXPECT_LE(e.t, stop.t) << what << ": its team loads or hands off no more";
      }
    }
    const RobotTrajectory& stopped = r.plan.robots[stop.robot];
    EXPECT_EQ(stopped.steps(), static_cast<std::size_t>(r.plan.makespan) + 1);
  }
}

// The same with ways home that give way (WayHome::yield): a stopped robot
// is never moved to make way (the verifier checks it holds its pose), and the builds are valid.
TEST(Faults, WaysHomeGiveWayAroundAStoppedRobotAndFailedBolts) {
  const Scenario s = paper_block();
  const ConstructionResult free_run = build(s, 4, 0.05, 1, OrderKind::paper, {}, WayHome::yield);
  testing::expect_valid_build(s, free_run, "yielding, no stop");
  EXPECT_GT(free_run.ways_home_yielded, 0u);
  for (RobotStop stop : {RobotStop{0, 200}, RobotStop{3, 350}, RobotStop{6, 500}}) {
    stop.t = off_the_target(s, free_run.plan, stop.robot, stop.t);
    const std::string what =
        "yielding, robot " + std::to_string(stop.robot) + " stops at " + std::to_string(stop.t);
    const ConstructionResult r = build(s, 4, 0.05, 1, OrderKind::paper, {stop}, WayHome::yield);
    testing::expect_valid_build(s, r, what);
    ASSERT_EQ(r.stops.size(), 1u) << what;
  }
}

// A crane that stops while it walks with a voxel to the stance it holds it from (a relay, on the
// top of a pedestal no cargo robot can reach): the voxel is lost with it and claimed again, and
// another team builds it.
TEST(Faults, ACraneThatStopsOnARelaysWalkLosesTheVoxelAndAnotherTeamBuildsIt) {
  const Scenario s = make_scenario("pedestal", geometry::Configuration(testing::pedestal()));
  const ConstructionResult r = build(s, 2, 0, 1);
  testing::expect_valid_build(s, r, "no stop");
  const Cell top{3, 3, 7};
  std::int64_t handed = -1, placed = -1;
  RobotId cargo = 0;
  for (const PlanEvent& e : r.plan.events) {
    if (!e.cell || !(*e.cell == top)) continue;
    if (e.type == PlanEvent::handoff) handed = e.t, cargo = e.robot;
    if (e.type == PlanEvent::place) placed = e.t;
  }
  ASSERT_GE(handed, 0);
  const RobotId crane = cargo + 1;
  const RobotTrajectory& walker = r.plan.robots[crane];
  std::int64_t walking = -1;  // a step the crane moves at, holding the voxel
  for (std::int64_t t = handed + r.plan.timings.handoff; t < placed && walking < 0; ++t)
    if (!(walker.stances[static_cast<std::size_t>(t)] ==
          walker.stances[static_cast<std::size_t>(t + 1)]))
      walking = t + 1;
  ASSERT_GT(walking, 0) << "the crane does not walk with the top";
  const ConstructionResult stopped = build(s, 2, 0, 1, OrderKind::paper, {{crane, walking}});
  testing::expect_valid_build(s, stopped, "the crane stopped on its walk");
  for (const PlanEvent& e : stopped.plan.events) {
    if (e.type == PlanEvent::place && e.cell && *e.cell == top) {
      EXPECT_NE(e.team, r.plan.robots[crane].team) << "placed by the stopped crane's team";
    }
  }
}

TEST(Faults, RobotStopsOfNoRobotOrTwiceAreRefused) {
  const Scenario s = make_scenario("one", geometry::Configuration(testing::box(0, 0, 1, 2, 2, 1)));
  EXPECT_THROW(build(s, 1, 0, 1, OrderKind::paper, {{3, 10}}), std::invalid_argument);
  EXPECT_THROW(build(s, 1, 0, 1, OrderKind::paper, {{1, 10}, {1, 20}}), std::invalid_argument);
  EXPECT_THROW(build(s, 1, 0, 1, OrderKind::paper, {{1, -1}}), std::invalid_argument);
  // A stop after the plan's end changes nothing.
  const ConstructionResult late = build(s, 1, 0, 1, OrderKind::paper, {{1, 1'000'000}});
  const ConstructionResult none = build(s, 1, 0, 1);
  EXPECT_TRUE(late.stops.empty());
  EXPECT_EQ(late.plan.makespan, none.plan.makespan);
}

TEST(Faults, EveryTeamStoppedLeavesTheBuildUnfinishedWithAClearError) {
  const Scenario s = paper_block();
  try {
    build(s, 1, 0, 1, OrderKind::paper, {{1, 100}});
    FAIL() << "one team, stopped: the block cannot be finished";
  } catch (const BuildStalled& e) {
    EXPECT_NE(std::string(e.what()).find("every team has a stopped robot"), std::string::npos)
        << e.what();
  }
}

// A crane that stops for good standing on the structure in cells still to be built walls them off
// for ever: the build cannot finish, and says which robot and cells, not only that it stalled.
TEST(Faults, ARobotStoppedInCellsStillToBeBuiltIsNamedAsWhatStopsTheBuild) {
  const Scenario s = paper_block();
  const ConstructionResult r = build(s, 2, 0, 1);
  std::map<Cell, std::int64_t> placed_at;
  for (const PlanEvent& e : r.plan.events)
    if (e.type == PlanEvent::place) placed_at[*e.cell] = e.t;
  const RobotTrajectory& crane = r.plan.robots[1];
  ASSERT_EQ(crane.role, Role::crane);
  std::int64_t at = -1;  // a step at which the crane stands in a cell whose voxel comes later
  for (std::size_t t = 0; t < crane.stances.size() && at < 0; ++t)
    for (const Cell& c : stance_cells(crane.stances[t]))
      if (placed_at.count(c) && placed_at[c] > static_cast<std::int64_t>(t) + 50)
        at = static_cast<std::int64_t>(t);
  ASSERT_GE(at, 0);
  try {
    build(s, 2, 0, 1, OrderKind::paper, {{1, at}});
    FAIL() << "robot 1 stopped in the target at " << at << ": the block cannot be finished";
  } catch (const BuildStalled& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("robot 1 stopped for good at step " + std::to_string(at)),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("cells of the target"), std::string::npos) << what;
  }
}

// A cargo robot that stops for good on the paper block's only depot blocks every load after it:
// the build cannot finish, and says which robot and depot, not only that it stalled.
TEST(Faults, ARobotStoppedOnTheOnlyDepotIsNamedAsWhatStopsTheBuild) {
  const Scenario s = paper_block();
  ASSERT_EQ(s.depots.size(), 1u);
  const ConstructionResult r = build(s, 4, 0, 1);
  const RobotTrajectory& cargo = r.plan.robots[3];
  ASSERT_EQ(cargo.role, Role::cargo);
  const Cell above{s.depots[0].x, s.depots[0].y, 1};
  std::int64_t at = -1;  // a step at which it stands on the depot, voxels still to be claimed
  for (std::size_t t = 100; t < cargo.stances.size() / 2 && at < 0; ++t) {
    const auto cells = stance_cells(cargo.stances[t]);
    if (std::find(cells.begin(), cells.end(), above) != cells.end())
      at = static_cast<std::int64_t>(t);
  }
  ASSERT_GE(at, 0);
  try {
    build(s, 4, 0, 1, OrderKind::paper, {{3, at}});
    FAIL() << "robot 3 stopped on the only depot at " << at << ": the block cannot be finished";
  } catch (const BuildStalled& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("robot 3 stopped for good at step " + std::to_string(at) +
                        " on the depot at [" + std::to_string(above.x) + ", " +
                        std::to_string(above.y) + "]: no voxel can be loaded again"),
              std::string::npos)
        << what;
  }
}

TEST(Faults, TheVerifierRefusesAStoppedRobotThatMovesOn) {
  const Scenario s = paper_block();
  const ConstructionResult r = build(s, 2, 0, 1, OrderKind::paper, {{0, 150}});
  ASSERT_TRUE(verify_plan(r.site, r.plan));
  Plan broken = r.plan;  // the stopped cargo robot goes home after all
  RobotTrajectory& stopped = broken.robots[0];
  stopped.stances.set(stopped.stances.size() - 1, stopped.stances.front());
  PlanVerdict v = verify_plan(r.site, broken);
  EXPECT_FALSE(v);
  Plan unstopped = r.plan;  // no stop event: the robot never gets home
  std::erase_if(unstopped.events, [](const PlanEvent& e) { return e.type == PlanEvent::stop; });
  v = verify_plan(r.site, unstopped);
  EXPECT_EQ(v.fault, PlanFault::endpoint) << v.message;
}

// The verifier's stop rules on the last placement of a one-team build: a bolter that stops before
// its bolting ends bolts nothing, a crane that stops before its hand-off ends takes nothing; either
// stopping once its work is done is valid.
TEST(Faults, AStoppedBolterBoltsNothingAndAStoppedCraneTakesNothing) {
  const Scenario s =
      make_scenario("small", geometry::Configuration(testing::box(0, 0, 1, 2, 2, 1)));
  const ConstructionResult r = build(s, 1, 0, 1);
  ASSERT_TRUE(verify_plan(r.site, r.plan));
  auto last = [&](PlanEvent::Type type) {
    return *std::find_if(r.plan.events.rbegin(), r.plan.events.rend(),
                         [&](const PlanEvent& e) { return e.type == type; });
  };
  // Robot `id` stops at step t: it holds its pose from then on.
  auto stopped = [&](RobotId id, std::int64_t t) {
    Plan plan = r.plan;
    RobotTrajectory& robot = plan.robots[id];
    const auto at = static_cast<std::size_t>(t);
    auto hold = [&](auto& poses) {
      const auto pose = poses[at];
      const std::size_t steps = poses.size();
      poses.resize(at);
      poses.resize(steps, pose);
    };
    if (robot.kind == RobotKind::soll_e)
      hold(robot.stances);
    else
      hold(robot.cells);
    plan.events.push_back({t, PlanEvent::stop, id, std::nullopt, std::nullopt});
    return plan;
  };
  const PlanEvent place = last(PlanEvent::place), handoff = last(PlanEvent::handoff);
  EXPECT_TRUE(verify_plan(r.site, stopped(2, place.t))) << "stopped once the bolt is in";
  PlanVerdict v = verify_plan(r.site, stopped(2, place.t - 1));
  EXPECT_EQ(v.fault, PlanFault::placement) << v.message;
  EXPECT_NE(v.message.find("without its bolter"), std::string::npos) << v.message;

  EXPECT_TRUE(verify_plan(r.site, stopped(1, handoff.t + r.plan.timings.handoff)))
      << "stopped once it holds the voxel (its grip holds it for the bolting)";
  v = verify_plan(r.site, stopped(1, handoff.t));
  EXPECT_EQ(v.fault, PlanFault::handoff) << v.message;
  EXPECT_NE(v.message.find("no crane of its team"), std::string::npos) << v.message;
}

}  // namespace
}  // namespace voxplan::planning
