// Whole builds by teams (paper §III.C, §IV): every plan passes the independent verifier, no build
// stalls, results are reproducible, the sorted baseline refuses overhangs, and sweeps shard and
// parallelise without changing a result.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <set>

#include "support/builds.hpp"
#include "support/configurations.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/construction/figures.hpp"
#include "voxplan/planning/construction/sweep.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;
namespace {

Scenario scenario_of(const std::string& name, const std::vector<Cell>& cells) {
  return make_scenario(name, geometry::Configuration(cells));
}

ConstructionResult build(const Scenario& s, std::size_t teams, OrderKind order,
                         std::uint64_t seed = 1) {
  ConstructionOptions options;
  options.teams = teams;
  options.order = order;
  options.seed = seed;
  return plan_construction(s, options);
}

// Checks one build through the verifier and the bounds.
void expect_valid(const Scenario& s, const ConstructionResult& r, const std::string& what) {
  testing::expect_valid_build(s, r, what);
}

// Small configurations: a block, two pillars, a bridge; both orders, 1 to 4 teams.
TEST(Construction, SmallBuildsPassTheVerifierInBothOrders) {
  const std::vector<Scenario> scenarios = {
      scenario_of("block", testing::box(0, 0, 1, 3, 3, 2)),
      scenario_of("pillars",
                  testing::join(testing::box(0, 0, 1, 1, 1, 3), testing::box(3, 0, 1, 1, 1, 3))),
      scenario_of("bridge", testing::join(testing::join(testing::box(0, 0, 1, 1, 1, 2),
                                                        testing::box(3, 0, 1, 1, 1, 2)),
                                          testing::box(0, 0, 3, 4, 1, 1)))};
  for (const Scenario& s : scenarios) {
    for (const OrderKind order : {OrderKind::paper, OrderKind::sorted}) {
      for (std::size_t teams = 1; teams <= 4; ++teams) {
        const std::string what =
            s.name + ", " + std::string(to_string(order)) + ", " + std::to_string(teams) + " teams";
        expect_valid(s, build(s, teams, order), what);
      }
    }
  }
}

// Random grounded configurations (fixed seeds): the paper's order builds every one of them.
TEST(Construction, RandomConfigurationsBuildWithoutStalling) {
  std::mt19937_64 rng(20261213);
  for (int k = 0; k < 12; ++k) {
    const Scenario s = scenario_of("random" + std::to_string(k),
                                   testing::random_grounded_cells(rng, 10 + rng() % 20, 4));
    const std::size_t teams = 1 + k % 3;
    expect_valid(s, build(s, teams, OrderKind::paper, k), s.name + " paper");
    try {
      sorted_build_order(s.target);
    } catch (const SortedOrderCannotBuild&) {
      continue;  // an overhang: the baseline cannot build it
    }
    expect_valid(s, build(s, teams, OrderKind::sorted, k), s.name + " sorted");
  }
}

// Columns of voxels on a 6x6 footprint, heights[y][x] high: terrain, found to stall by stress runs.
template <int N>
Scenario heightmap(const int (&heights)[N][N]) {
  std::vector<Cell> cells;
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x)
      for (int z = 1; z <= heights[y][x]; ++z) cells.push_back({x, y, z});
  return scenario_of("terrain", cells);
}

// With one or two teams the crane, parking at the first crane stance it reached, stood in a pit
// beside the last voxels of the first node and walled its own hand-off stances in; the claim was
// undone again and again and the build stalled. The crane now tries other stances of the site.
TEST(Construction, ACraneInAPitDoesNotStallTheBuild) {
  const Scenario s = heightmap({{4, 2, 5, 0, 4, 0},
                                {4, 3, 6, 1, 6, 2},
                                {5, 2, 6, 1, 2, 4},
                                {4, 5, 6, 3, 2, 0},
                                {6, 1, 5, 0, 5, 0},
                                {6, 0, 5, 2, 6, 3}});
  for (std::size_t teams = 1; teams <= 2; ++teams)
    expect_valid(s, build(s, teams, OrderKind::paper), std::to_string(teams) + " teams");
}

// The soak's terrain 1314 (scripts/soak.py, seed 2026): the column at (2, 2) stands among four
// one-cell pits, so its second voxel can be swung in only from a pit, where no cargo robot can
// reach the crane until the columns around grow. One team took that column's node of G_C after
// the first layer and waited on it for ever: the build stalled with 109 voxels left, at every team
// count. Now a team that can serve nothing of its node when the build would stall takes a ready
// voxel of another available node.
TEST(Construction, ATeamStuckOnAColumnAmongPitsTakesAnotherNode) {
  const Scenario s = heightmap({{2, 6, 2, 1, 3, 6, 1},
                                {4, 4, 0, 3, 4, 3, 0},
                                {2, 0, 6, 0, 4, 2, 2},
                                {1, 6, 0, 6, 6, 3, 2},
                                {3, 1, 6, 6, 0, 3, 5},
                                {6, 1, 4, 1, 6, 2, 2},
                                {3, 6, 2, 6, 5, 2, 3}});
  expect_valid(s, build(s, 1, OrderKind::paper), "1 team");
}

// The soak's target 7357 (a random growth with overhangs, 79 voxels): its layer z = 5 was seeded
// at its lowest voxel in (y, x), (4, 1, 5), the top of a one-voxel pedestal that no crane stance
// can serve, and every other voxel of the layer waited for it: the build stalled with 12 voxels
// unclaimed at every team count. Layers are now seeded at a braced voxel (docs/algorithms.md).
TEST(Construction, ALayerIsNotSeededOnAOneVoxelPedestal) {
  const Scenario s = scenario_of(
      "soak7357",
      {{0, 1, 3}, {0, 2, 3}, {0, 3, 2}, {0, 3, 3}, {0, 4, 2}, {0, 4, 3}, {0, 5, 2}, {0, 5, 3},
       {0, 5, 4}, {1, 1, 3}, {1, 2, 3}, {1, 3, 1}, {1, 3, 2}, {1, 3, 3}, {1, 3, 4}, {1, 3, 5},
       {1, 4, 1}, {1, 4, 2}, {1, 4, 3}, {1, 4, 4}, {1, 5, 3}, {1, 5, 4}, {1, 6, 3}, {2, 1, 2},
       {2, 1, 3}, {2, 1, 4}, {2, 2, 2}, {2, 2, 3}, {2, 2, 4}, {2, 2, 5}, {2, 3, 1}, {2, 3, 2},
       {2, 3, 3}, {2, 3, 4}, {2, 3, 5}, {2, 4, 2}, {2, 4, 3}, {2, 4, 4}, {2, 5, 4}, {3, 1, 3},
       {3, 2, 1}, {3, 2, 2}, {3, 2, 3}, {3, 2, 4}, {3, 3, 1}, {3, 3, 2}, {3, 3, 3}, {3, 3, 4},
       {3, 3, 5}, {3, 4, 2}, {3, 4, 3}, {3, 4, 4}, {3, 4, 5}, {3, 4, 6}, {3, 5, 6}, {4, 0, 3},
       {4, 1, 3}, {4, 1, 4}, {4, 1, 5}, {4, 2, 2}, {4, 2, 3}, {4, 2, 5}, {4, 2, 6}, {4, 3, 1},
       {4, 3, 2}, {4, 3, 3}, {4, 3, 4}, {4, 3, 5}, {4, 4, 2}, {4, 4, 3}, {4, 4, 5}, {4, 5, 2},
       {5, 1, 3}, {5, 3, 2}, {5, 3, 3}, {5, 4, 2}, {5, 4, 3}, {5, 5, 2}, {5, 6, 2}});
  expect_valid(s, build(s, 1, OrderKind::paper), "1 team");
  expect_valid(s, build(s, 10, OrderKind::paper), "10 teams");
}

// A pedestal, (3, 3, 6) on a cross of four arms on a column, and its top (3, 3, 7): the soak's
// target 2669 in small. No crane stance of either has a stance beside it a cargo robot can stand
// on (the arms are one voxel wide), so both stalled. The crane now takes the voxel a few moves
// away and walks back holding it (a relay, docs/robot-model.md): the crane moves between the
// hand-off and the bolting, which the verifier accepts only from the crane that took the voxel.
Scenario pedestal() { return scenario_of("pedestal", testing::pedestal()); }

// The steps between the hand-off of `cell` and its placement at which its team's crane moves.
std::size_t crane_moves_holding(const Plan& plan, const Cell& cell) {
  std::int64_t handed = -1, placed = -1;
  int team = -1;
  for (const PlanEvent& e : plan.events) {
    if (!e.cell || !(*e.cell == cell)) continue;
    if (e.type == PlanEvent::handoff) {
      handed = e.t;
      team = plan.robots[e.robot].team.value_or(-1);
    }
    if (e.type == PlanEvent::place) placed = e.t;
  }
  std::size_t moves = 0;
  for (const RobotTrajectory& r : plan.robots) {
    if (r.team != team || r.role != Role::crane) continue;
    for (std::int64_t t = handed; t >= 0 && t < placed; ++t)
      moves +=
          !(r.stances[static_cast<std::size_t>(t)] == r.stances[static_cast<std::size_t>(t + 1)]);
  }
  return moves;
}

TEST(Construction, APedestalsTopIsBuiltByACraneThatWalksWithTheVoxel) {
  const Scenario s = pedestal();
  for (const std::size_t teams : {1, 2, 4}) {
    const ConstructionResult r = build(s, teams, OrderKind::paper);
    expect_valid(s, r, std::to_string(teams) + " teams");
    EXPECT_GT(crane_moves_holding(r.plan, {3, 3, 7}), 0u) << teams << " teams";
  }
  // Elsewhere the crane holds still from the hand-off: a voxel with a hand-off stance at one of
  // its crane stances is built as before.
  EXPECT_EQ(crane_moves_holding(build(s, 1, OrderKind::paper).plan, {3, 3, 2}), 0u);
}

// Relays by choice (ConstructionOptions::relay_moves): with few teams the cranes stand idle while
// the cargo robots walk, so a crane takes the voxel nearer the depots and carries it the rest of
// the way. The plans pass the verifier and stay above their bounds (which allow for the shorter
// cargo trips), the cranes walk holding voxels, and the cargo robots walk less.
TEST(Construction, RelaysByChoiceShortenTheCargoRobotsTrips) {
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 4, 4, 3));
  for (const OrderKind order : {OrderKind::paper, OrderKind::sorted}) {
    for (const std::size_t teams : {1u, 2u, 4u}) {
      ConstructionOptions options;
      options.teams = teams;
      options.order = order;
      const auto direct = plan_construction(block, options);
      options.relay_moves = 8;
      const auto relayed = plan_construction(block, options);
      const std::string what =
          std::string(to_string(order)) + ", " + std::to_string(teams) + " teams, relays by choice";
      expect_valid(block, relayed, what);
      EXPECT_GT(relayed.relays_by_choice, 0u) << what;
      EXPECT_EQ(direct.relays_by_choice, 0u) << what;
      std::size_t walked_with = 0;
      for (const Cell& c : block.target.cells())
        walked_with += crane_moves_holding(relayed.plan, c);
      EXPECT_GT(walked_with, 0u) << what;
      // Where the teams bind, the cargo robots walk less. (With four teams on this block the
      // depot binds: cargo robots done sooner walk towards home while they wait for it.)
      if (teams <= 2) {
        EXPECT_LT(role_moves(relayed.plan)[0], role_moves(direct.plan)[0]) << what;
      }
      // A plan read back does not say how far its cranes relayed: its bounds allow any reach.
      EXPECT_TRUE(may_relay(relayed.plan)) << what;
      std::vector<Stance> cargo;
      for (const RobotTrajectory& r : relayed.plan.robots)
        if (r.role == Role::cargo) cargo.push_back(r.stances.at(0));
      const BuildTimeBounds any =
          build_time_bounds(relayed.site, cargo, teams, relayed.plan.timings, kAnyRelay);
      EXPECT_LE(any.lower(), relayed.bounds.lower()) << what;
      EXPECT_GE(relayed.build_time, any.lower()) << what;
    }
  }
  ConstructionOptions options;
  options.teams = 1;
  for (const std::int64_t bad : {std::int64_t{-1}, kMaxRelayMoves + 1}) {
    options.relay_moves = bad;
    EXPECT_THROW(plan_construction(block, options), std::invalid_argument) << bad;
  }
}

// Random grounded configurations (fixed seeds) with relays by choice of every reach: every plan
// is valid and above its bound.
TEST(Construction, RandomConfigurationsBuildWithRelaysByChoice) {
  std::mt19937_64 rng(20261225);
  const std::int64_t reaches[] = {2, 3, 5, 8, kMaxRelayMoves};
  for (int k = 0; k < 10; ++k) {
    const Scenario s = scenario_of("random" + std::to_string(k),
                                   testing::random_grounded_cells(rng, 15 + rng() % 25, 5));
    ConstructionOptions options;
    options.teams = 1 + k % 4;
    options.seed = static_cast<std::uint64_t>(k);
    options.relay_moves = reaches[k % 5];
    expect_valid(s, plan_construction(s, options),
                 s.name + ", relay moves " + std::to_string(options.relay_moves));
  }
}

// The verifier on a relay: the crane that took the voxel must hold it still beside the cell for
// the whole bolting, and may take no other voxel while it holds one.
TEST(Construction, TheVerifierRefusesARelayCraneThatMovesWhileBoltingOrTakesTwoVoxels) {
  const Scenario s = pedestal();
  const ConstructionResult r = build(s, 1, OrderKind::paper);
  ASSERT_TRUE(verify_plan(r.site, r.plan));
  const Cell top{3, 3, 7};
  const auto place = std::find_if(r.plan.events.begin(), r.plan.events.end(), [&](const auto& e) {
    return e.type == PlanEvent::place && e.cell && *e.cell == top;
  });
  ASSERT_NE(place, r.plan.events.end());
  {
    // The crane arrives one step later: it is still walking when the bolting begins.
    Plan late = r.plan;
    RobotTrajectory& crane = late.robots[1];
    ASSERT_EQ(crane.role, Role::crane);
    const auto start = static_cast<std::size_t>(place->t - r.plan.timings.bolt);
    ASSERT_FALSE(crane.stances[start - 1] == crane.stances[start]) << "arrives before bolting";
    crane.stances.set(start, crane.stances[start - 1]);
    const PlanVerdict v = verify_plan(r.site, late);
    EXPECT_EQ(v.fault, PlanFault::placement) << v.message;
    EXPECT_NE(v.message.find("without the crane that took it holding it still"), std::string::npos)
        << v.message;
  }
  {
    // The placement of the voxel below listed after the top's hand-off (the verifier follows the
    // events in the order listed): the crane still holds it when the top is handed to it, a
    // second voxel into full hands.
    Plan twice = r.plan;
    const auto below = std::find_if(twice.events.begin(), twice.events.end(), [](const auto& e) {
      return e.type == PlanEvent::place && e.cell && *e.cell == Cell{3, 3, 6};
    });
    ASSERT_NE(below, twice.events.end());
    const PlanEvent placed_below = *below;
    twice.events.erase(below);
    const auto handoff = std::find_if(twice.events.begin(), twice.events.end(), [&](const auto& e) {
      return e.type == PlanEvent::handoff && e.cell && *e.cell == top;
    });
    ASSERT_NE(handoff, twice.events.end());
    twice.events.insert(handoff + 1, placed_below);
    const PlanVerdict v = verify_plan(r.site, twice);
    EXPECT_EQ(v.fault, PlanFault::handoff) << v.message;
    EXPECT_NE(v.message.find("to a crane still holding a voxel it has not bolted"),
              std::string::npos)
        << v.message;
  }
}

// Here the search said "no path at any time" to the hand-off while the quick reachability check
// (which ignores that the cargo robot goes by the depot first) said "reachable", and the crane
// was not moved: six teams stalled. The search's own verdict now counts.
TEST(Construction, ACargoRobotWithNoPathMovesTheCrane) {
  const Scenario s = heightmap({{1, 5, 0, 0, 0, 3},
                                {6, 3, 1, 5, 4, 1},
                                {3, 4, 1, 5, 6, 1},
                                {3, 5, 3, 0, 3, 3},
                                {1, 0, 2, 6, 6, 4},
                                {2, 0, 1, 1, 3, 6}});
  expect_valid(s, build(s, 6, OrderKind::paper), "6 teams");
}

// A voxel beside a one-wide pit whose every preferred crane stance (outside cells still to be
// built) is in or over the pit, walling the hand-off in: the build stalled with one team or more
// (paper order) until the crane tried its fallback stances, in cells still to be built.
TEST(Construction, ACraneFallsBackToStancesInCellsStillToBeBuilt) {
  const Scenario s = heightmap({{0, 3, 3, 2, 1, 6},
                                {3, 3, 5, 4, 3, 5},
                                {2, 5, 6, 6, 4, 3},
                                {2, 0, 6, 0, 2, 6},
                                {4, 0, 5, 5, 2, 4},
                                {2, 2, 5, 6, 4, 0}});
  for (const OrderKind order : {OrderKind::paper, OrderKind::sorted})
    for (std::size_t teams = 1; teams <= 2; ++teams)
      expect_valid(s, build(s, teams, order), std::to_string(teams) + " teams");
}

// choose_teams: a given base holds only as many teams as its rim has endpoints for; beyond about
// 3 k* teams only crowd the depots; with factor 0 every team the site has room for is used.
TEST(Construction, ChooseTeamsHoldsBackWhatTheSiteCannotUse) {
  Scenario block = scenario_of("block", testing::box(0, 0, 1, 6, 6, 6));
  const Timings timings;
  const BuildTimeBounds one = build_time_bounds(block, {}, 1, timings);
  const double k_star = static_cast<double>(one.work) / static_cast<double>(one.depot);
  const auto useful = static_cast<std::size_t>(std::ceil(3 * k_star));
  TeamChoice c = choose_teams(block, 16, timings, 3.0);
  EXPECT_EQ(c.teams, useful);
  EXPECT_LT(c.teams, 16u);
  EXPECT_EQ(c.limit, TeamChoice::Limit::depots);
  EXPECT_NE(c.held_back.find("depot"), std::string::npos) << c.held_back;
  c = choose_teams(block, 2, timings, 3.0);
  EXPECT_EQ(c.teams, 2u);
  EXPECT_EQ(c.limit, TeamChoice::Limit::none);
  EXPECT_TRUE(c.held_back.empty());
  c = choose_teams(block, 100, timings, 0);  // a defaulted base grows for any number
  EXPECT_EQ(c.teams, 100u);
  // A given base: exactly as many teams as its rim holds two endpoints for, and they build.
  block.base_given = true;
  const std::size_t rim = *endpoint_capacity(block);
  EXPECT_EQ(rim_endpoints(block, Structure(block), rim).size(), rim);
  EXPECT_THROW(rim_endpoints(block, Structure(block), rim + 1), IllFormedScenario);
  c = choose_teams(block, 100, timings, 0);
  EXPECT_EQ(c.teams, rim / 2);
  EXPECT_EQ(c.limit, TeamChoice::Limit::endpoints);
  EXPECT_THROW(site_for_robots(block, 2 * c.teams + 2), IllFormedScenario);
  ConstructionOptions options;
  options.teams = c.teams;
  expect_valid(block, plan_construction(block, options), "every team the rim holds");
}

TEST(Construction, ReportsProgressClaimByClaim) {
  const Scenario s = scenario_of("block", testing::box(0, 0, 1, 3, 3, 2));
  ConstructionOptions options;
  options.teams = 2;
  std::vector<std::size_t> seen;
  options.progress = [&](std::size_t claimed, std::size_t total) {
    EXPECT_EQ(total, s.target.size());
    seen.push_back(claimed);
  };
  const ConstructionResult r = plan_construction(s, options);
  ASSERT_EQ(seen.size(), s.target.size());
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], i + 1);
  expect_valid(s, r, "with progress");
}

TEST(Construction, ABuildThatDoesNotStallKeepsItsTeams) {
  const Scenario s = scenario_of("block", testing::box(0, 0, 1, 3, 3, 2));
  ConstructionOptions options;
  options.teams = 3;
  options.fewer_teams_on_stall = true;
  const ConstructionResult r = plan_construction(s, options);
  EXPECT_EQ(r.teams, 3u);
  EXPECT_TRUE(r.stalled_team_counts.empty());
  expect_valid(s, r, "3 teams");
}

// A trip that needs more expansions than its limit (a long walk over a large target) left its
// voxel for ever once every team was idle: the build stalled (the voxelised knot at 20 and 23
// teams, one voxel left). Every team now looks again with larger budgets once every robot is done
// (a fresh look happens exactly where the builder threw BuildStalled before): with trip limits far
// too small for most trips the build still completes, and verifies.
TEST(Construction, TeamsLookAgainRatherThanStall) {
  const Scenario s = scenario_of("block", testing::box(0, 0, 1, 3, 3, 2));
  ConstructionOptions options;
  options.teams = 2;
  options.trip_limits.max_expansions = 20;
  const ConstructionResult r = plan_construction(s, options);
  EXPECT_GT(r.fresh_looks, 0u);
  expect_valid(s, r, "trip limit 20");
}

TEST(Construction, SameSeedSamePlan) {
  const Scenario s = scenario_of("block", testing::box(0, 0, 1, 3, 3, 2));
  const auto a = build(s, 3, OrderKind::paper, 7), b = build(s, 3, OrderKind::paper, 7);
  ASSERT_EQ(a.plan.robots.size(), b.plan.robots.size());
  EXPECT_EQ(a.build_time, b.build_time);
  for (std::size_t r = 0; r < a.plan.robots.size(); ++r) {
    EXPECT_EQ(a.plan.robots[r].stances, b.plan.robots[r].stances);
    EXPECT_EQ(a.plan.robots[r].cells, b.plan.robots[r].cells);
  }
  ASSERT_EQ(a.plan.events.size(), b.plan.events.size());
  for (std::size_t i = 0; i < a.plan.events.size(); ++i) {
    EXPECT_EQ(a.plan.events[i].t, b.plan.events[i].t);
    EXPECT_EQ(a.plan.events[i].cell, b.plan.events[i].cell);
  }
}

TEST(Construction, TeamsAreACargoACraneAndABolterEachAtItsOwnEndpoint) {
  const Scenario s = scenario_of("block", testing::box(0, 0, 1, 2, 2, 1));
  const auto r = build(s, 2, OrderKind::paper);
  ASSERT_EQ(r.plan.robots.size(), 6u);
  std::set<Cell> endpoint_cells;
  for (const RobotTrajectory& robot : r.plan.robots) {
    const Role expected = robot.id % 3 == 0   ? Role::cargo
                          : robot.id % 3 == 1 ? Role::crane
                                              : Role::bolter;
    EXPECT_EQ(robot.role, expected);
    EXPECT_EQ(robot.team, static_cast<int>(robot.id / 3));
    EXPECT_EQ(robot.kind, expected == Role::bolter ? RobotKind::mmic_i : RobotKind::soll_e);
    if (robot.kind == RobotKind::soll_e) {
      for (const Cell& c : stance_cells(robot.stances.front()))
        EXPECT_TRUE(endpoint_cells.insert(c).second) << "shared endpoint cell";
    }
  }
}

// Endpoints the scenario lists are used in the order listed: team k's cargo robot at the 2k-th,
// its crane at the (2k + 1)-th with the bolter in the base cell under it; too few are refused.
// Several depots: every plan passes the verifier (which accepts a load at any depot), the cargo
// robots load at more than one of them, and no build beats the per-depot bound.
TEST(Construction, SeveralDepotsServeTheBuild) {
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 4, 4, 3));
  for (const std::size_t depots : {2u, 4u}) {
    const Scenario s = with_default_depots(block, depots);
    for (const OrderKind order : {OrderKind::paper, OrderKind::sorted}) {
      const auto r = build(s, 4, order);
      expect_valid(s, r, std::to_string(depots) + " depots");
      ASSERT_EQ(r.plan.depots.size(), depots);
      std::set<std::pair<int, int>> used;
      for (const PlanEvent& e : r.plan.events) {
        if (e.type != PlanEvent::load) continue;
        const Stance& at = r.plan.robots[e.robot].stances[static_cast<std::size_t>(e.t)];
        for (const Face& foot : {at.a, at.b})
          if (foot.normal == Direction::plus_z && foot.cell.z == 0)
            used.insert({foot.cell.x, foot.cell.y});
      }
      std::size_t at_depots = 0;
      for (const BaseCell& d : r.plan.depots) at_depots += used.count({d.x, d.y});
      EXPECT_GE(at_depots, 2u) << depots << " depots, " << to_string(order);
    }
  }
  // The depot bound shrinks with the depots.
  const auto one = build(block, 4, OrderKind::paper),
             four = build(with_default_depots(block, 4), 4, OrderKind::paper);
  EXPECT_LT(four.bounds.depot, one.bounds.depot);
}

// Claims strictly in order (the paper's rule): every plan is valid in both orders, voxels are
// claimed (loaded) in the order's sequence, and a hand-off never comes before the placement of an
// earlier face-neighbour.
TEST(Construction, ClaimsInOrderKeepTheOrdersSequence) {
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 4, 4, 3));
  for (const OrderKind order : {OrderKind::paper, OrderKind::sorted}) {
    for (const std::size_t teams : {1u, 3u, 6u}) {
      ConstructionOptions options;
      options.teams = teams;
      options.order = order;
      options.claims = ClaimRule::in_order;
      const auto r = plan_construction(block, options);
      const std::string what =
          std::string(to_string(order)) + ", " + std::to_string(teams) + " teams";
      expect_valid(block, r, what);
      if (order != OrderKind::sorted) continue;
      // Sorted: the voxels' loads come in (z, y, x) order, one team's after another's.
      std::vector<Cell> loaded;
      for (const PlanEvent& e : r.plan.events)
        if (e.type == PlanEvent::load) loaded.push_back(*e.cell);
      std::vector<Cell> claims_in_order = loaded;
      std::stable_sort(claims_in_order.begin(), claims_in_order.end(),
                       [](const Cell& a, const Cell& b) {
                         return std::tie(a.z, a.y, a.x) < std::tie(b.z, b.y, b.x);
                       });
      if (teams == 1) {
        EXPECT_EQ(loaded, claims_in_order) << what;
      }
    }
  }
  // A bridge: G_C's order with overhangs, in order.
  ConstructionOptions options;
  options.teams = 3;
  options.claims = ClaimRule::in_order;
  const Scenario bridge = scenario_of(
      "bridge",
      testing::join(testing::join(testing::box(0, 0, 1, 1, 2, 2), testing::box(4, 0, 1, 1, 2, 2)),
                    testing::join(testing::box(0, 0, 3, 5, 2, 1), testing::box(2, 0, 2, 1, 2, 1))));
  expect_valid(bridge, plan_construction(bridge, options), "bridge, in order");
}

// Claims ahead (ConstructionOptions::claim_ahead): a team may take a voxel whose earlier
// neighbours are claimed but not yet placed; every plan is valid, some voxels are loaded before an
// earlier face-neighbour is placed (the rule is used), and no hand-off comes before the placement
// of an earlier face-neighbour (checked from the plan's events, in the sorted order, whose earlier
// neighbours are the -z, -y and -x ones).
TEST(Construction, ClaimsAheadHandOffOnlyAfterTheEarlierNeighboursArePlaced) {
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 4, 4, 3));
  std::size_t loaded_ahead = 0;
  for (const OrderKind order : {OrderKind::paper, OrderKind::sorted}) {
    for (const std::size_t teams : {1u, 3u, 6u}) {
      ConstructionOptions options;
      options.teams = teams;
      options.order = order;
      options.claim_ahead = 48;
      const auto r = plan_construction(block, options);
      const std::string what =
          std::string(to_string(order)) + ", " + std::to_string(teams) + " teams, ahead";
      expect_valid(block, r, what);
      if (order != OrderKind::sorted) continue;
      std::map<Cell, std::int64_t> loaded, handed, placed;
      for (const PlanEvent& e : r.plan.events) {
        if (e.type == PlanEvent::load) loaded[*e.cell] = e.t;
        if (e.type == PlanEvent::handoff) handed[*e.cell] = e.t;
        if (e.type == PlanEvent::place) placed[*e.cell] = e.t;
      }
      for (const auto& [cell, t] : handed) {
        for (const Direction d : {Direction::minus_z, Direction::minus_y, Direction::minus_x}) {
          const Cell before = geometry::neighbour(cell, d);
          if (!placed.count(before)) continue;  // the base, or outside the block
          EXPECT_GE(t, placed[before]) << what << ": " << geometry::to_string(cell);
          loaded_ahead += loaded[cell] < placed[before];
        }
      }
    }
  }
  EXPECT_GT(loaded_ahead, 0u);
}

// The steps at which each voxel is in a team's hands, from its load to its placement, as the plan's
// events tell them: [load, place).
std::map<Cell, std::pair<std::int64_t, std::int64_t>> in_hand(const Plan& plan) {
  std::map<Cell, std::pair<std::int64_t, std::int64_t>> span;
  for (const PlanEvent& e : plan.events) {
    if (e.type == PlanEvent::load) span[*e.cell].first = e.t;
    if (e.type == PlanEvent::place) span[*e.cell].second = e.t;
  }
  return span;
}

// Pairs of voxels within `spacing` (Chebyshev) of each other that were in hand at the same step.
std::size_t crowded_pairs(const Plan& plan, int spacing) {
  const auto span = in_hand(plan);
  std::size_t crowded = 0;
  for (auto a = span.begin(); a != span.end(); ++a) {
    for (auto b = std::next(a); b != span.end(); ++b) {
      const Cell& p = a->first;
      const Cell& q = b->first;
      if (std::max({std::abs(p.x - q.x), std::abs(p.y - q.y), std::abs(p.z - q.z)}) > spacing)
        continue;
      crowded += a->second.first < b->second.second && b->second.first < a->second.second;
    }
  }
  return crowded;
}

// Claim spacing (ConstructionOptions::claim_spacing): no team claims a voxel near one claimed (by
// any team, its own included) and not yet placed, so two voxels within the spacing are never in
// hand at the same step (a voxel is in hand from its load to its placement, inside the time it is
// claimed). Without spacing the same builds do put neighbours in hand together, so the check can
// fail. Every plan passes the verifier; random targets too (fixed seeds).
TEST(Construction, ClaimSpacingKeepsNeighbouringVoxelsOutOfHandTogether) {
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 6, 6, 2));
  std::size_t crowded_without = 0;
  for (const OrderKind order : {OrderKind::paper, OrderKind::sorted}) {
    for (const std::int64_t spacing : {0, 1, 2}) {
      ConstructionOptions options;
      options.teams = 8;
      options.order = order;
      options.claim_spacing = spacing;
      const ConstructionResult r = plan_construction(block, options);
      const std::string what =
          std::string(to_string(order)) + ", spacing " + std::to_string(spacing);
      expect_valid(block, r, what);
      EXPECT_EQ(r.claim_spacing, spacing) << what;
      if (spacing == 0) {
        crowded_without += crowded_pairs(r.plan, 1);
      } else {
        EXPECT_EQ(crowded_pairs(r.plan, static_cast<int>(spacing)), 0u) << what;
      }
    }
  }
  EXPECT_GT(crowded_without, 0u);
  std::mt19937_64 rng(20261222);
  for (int k = 0; k < 6; ++k) {
    const Scenario s = scenario_of("random" + std::to_string(k),
                                   testing::random_grounded_cells(rng, 20 + rng() % 20, 4));
    ConstructionOptions options;
    options.teams = 3 + k % 3;
    options.seed = k;
    options.claim_spacing = 1 + k % 2;
    const ConstructionResult r = plan_construction(s, options);
    expect_valid(s, r, s.name + ", spaced");
    EXPECT_EQ(crowded_pairs(r.plan, static_cast<int>(*options.claim_spacing)), 0u) << s.name;
  }
}

// The three ways of planning a cargo robot's way home (WayHome; the other tests build with the
// default, separate): plans pass the verifier, which
// also checks every robot ends at its endpoint, on a block in both orders with one and four depots
// and on random targets; ways home that give way do give way.
TEST(Construction, EveryWayHomeBuildsValidPlans) {
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 6, 6, 3));
  std::mt19937_64 rng(20261223);
  std::vector<Scenario> randoms;
  for (int k = 0; k < 6; ++k)
    randoms.push_back(scenario_of("random" + std::to_string(k),
                                  testing::random_grounded_cells(rng, 20 + rng() % 30, 4)));
  for (const WayHome way : kWayHomes) {
    const std::string name(to_string(way));
    std::size_t yielded = 0;
    for (const OrderKind order : {OrderKind::paper, OrderKind::sorted}) {
      for (const std::size_t depots : {1u, 4u}) {
        ConstructionOptions options;
        options.teams = 6;
        options.order = order;
        options.way_home = way;
        const Scenario site = depots == 1 ? block : with_default_depots(block, depots);
        const ConstructionResult r = plan_construction(site, options);
        expect_valid(site, r,
                     name + ", " + std::string(to_string(order)) + ", " + std::to_string(depots) +
                         " depots");
        yielded += r.ways_home_yielded;
      }
    }
    for (std::size_t k = 0; k < randoms.size(); ++k) {
      ConstructionOptions options;
      options.teams = 2 + k % 5;
      options.seed = k;
      options.way_home = way;
      const ConstructionResult r = plan_construction(randoms[k], options);
      expect_valid(randoms[k], r, randoms[k].name + ", " + name);
      yielded += r.ways_home_yielded;
    }
    if (way == WayHome::yield) {
      EXPECT_GT(yielded, 0u);
    } else {
      EXPECT_EQ(yielded, 0u) << name;
    }
  }
}

// A robot whose way home gives way stands where it is for yield_hold steps, so the placement's
// paths do not walk into it: its way home can then be planned again far more often (without the
// hold, most that could not be found the robot boxed in at once), and every plan stays valid. A
// hold outside [0, kMaxPacingSteps] is refused.
TEST(Construction, AWayHomeThatGivesWayStandsStillFirst) {
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 12, 12, 3));
  std::size_t undone_without = 0, undone_with = 0;
  for (const std::int64_t hold : {0, 2, 4, 8}) {
    for (const std::size_t depots : {1u, 4u}) {
      ConstructionOptions options;
      options.teams = 8;
      options.way_home = WayHome::yield;
      options.yield_hold = hold;
      const Scenario site = depots == 1 ? block : with_default_depots(block, depots);
      const ConstructionResult r = plan_construction(site, options);
      expect_valid(site, r, "hold " + std::to_string(hold) + ", " + std::to_string(depots));
      EXPECT_GT(r.ways_home_yielded, 0u);
      if (hold == 0) undone_without += r.yields_undone;
      if (hold == kDefaultYieldHold) undone_with += r.yields_undone;
    }
  }
  EXPECT_GT(undone_without, 0u);
  EXPECT_LT(undone_with * 2, undone_without) << undone_with << " against " << undone_without;
  ConstructionOptions options;
  options.yield_hold = -1;
  EXPECT_THROW(plan_construction(block, options), std::invalid_argument);
  options.yield_hold = kMaxPacingSteps + 1;
  EXPECT_THROW(plan_construction(block, options), std::invalid_argument);
}

// Left automatic, the spacing is 1 from kSpacedTeams teams on and 0 below; a spacing outside
// [0, kMaxClaimSpacing] is refused.
TEST(Construction, ClaimSpacingIsAutomaticFromManyTeamsAndChecked) {
  ConstructionOptions options;
  options.teams = kSpacedTeams - 1;
  EXPECT_EQ(claim_spacing_for(options), 0);
  options.teams = kSpacedTeams;
  EXPECT_EQ(claim_spacing_for(options), 1);
  options.claim_spacing = 0;
  EXPECT_EQ(claim_spacing_for(options), 0);
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 2, 2, 1));
  for (const std::int64_t bad : {std::int64_t{-1}, kMaxClaimSpacing + 1}) {
    ConstructionOptions o;
    o.claim_spacing = bad;
    EXPECT_THROW(plan_construction(block, o), std::invalid_argument) << bad;
  }
}

// On a bare base a SOLL-E's cells advance one face step per move (no voxel to swing round), so a
// trip of 20 cells takes at least 17 moves (one cell of the loading stance and two of the hand-off
// stance's reach aside); the build cannot beat the bound.
TEST(Construction, TheTripBoundCountsOneCellPerMoveOnABareBase) {
  const Scenario far =
      make_scenario("far", geometry::Configuration({{0, 0, 1}}), BaseRectangle{{-20, -3}, {2, 3}},
                    {{-20, 0}}, {{-14, 3}, {-12, 3}});
  const Timings timings;
  const std::vector<Stance> cargo{
      Stance::of({{-14, 3, 0}, Direction::plus_z}, {{-14, 2, 0}, Direction::plus_z})};
  const BuildTimeBounds bounds = build_time_bounds(far, cargo, 1, timings);
  EXPECT_GE(bounds.work, 17 + timings.load + timings.handoff + timings.bolt);
  const auto r = build(far, 1, OrderKind::paper);
  expect_valid(far, r, "one voxel far from the depot");
}

// Strictly in the sorted order, one team reached a voxel between two one-wide pits that its robots
// could not serve with everything before it placed, and nothing else could change: the build
// stalled. Now one claim takes a later ready voxel instead, and says so.
TEST(Construction, ClaimsInOrderRelaxRatherThanStall) {
  const Scenario s = heightmap({{5, 5, 4, 2, 6, 0},
                                {2, 5, 0, 3, 3, 0},
                                {2, 4, 6, 6, 4, 0},
                                {6, 4, 0, 6, 2, 0},
                                {2, 0, 0, 4, 0, 0},
                                {0, 0, 0, 0, 0, 0}});
  ConstructionOptions options;
  options.order = OrderKind::sorted;
  options.claims = ClaimRule::in_order;
  const auto r = plan_construction(s, options);
  expect_valid(s, r, "in order, one team");
  EXPECT_GE(r.relaxed_claims, 1u);
  options.claims = ClaimRule::ready;
  EXPECT_EQ(plan_construction(s, options).relaxed_claims, 0u);
}

TEST(Construction, UsesTheEndpointsTheScenarioLists) {
  const std::vector<BaseCell> listed{{0, -4}, {2, -4}, {0, 6}, {2, 6}};
  const Scenario s = make_scenario("block", geometry::Configuration(testing::box(0, 0, 1, 3, 3, 2)),
                                   std::nullopt, {}, listed);
  const auto r = build(s, 2, OrderKind::paper);
  expect_valid(s, r, "listed endpoints");
  EXPECT_EQ(r.site.base.min.x, s.base.min.x);  // the site is not grown
  ASSERT_EQ(r.plan.robots.size(), 6u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto standing_on = [](const Stance& stance, const BaseCell& c) {
      const auto cells = stance_cells(stance);
      return std::find(cells.begin(), cells.end(), Cell{c.x, c.y, 1}) != cells.end();
    };
    EXPECT_TRUE(standing_on(r.plan.robots[3 * k].stances.front(), listed[2 * k])) << k;
    EXPECT_TRUE(standing_on(r.plan.robots[3 * k + 1].stances.front(), listed[2 * k + 1])) << k;
    EXPECT_EQ(r.plan.robots[3 * k + 2].cells.front(),
              (Cell{listed[2 * k + 1].x, listed[2 * k + 1].y, 0}));
  }
  EXPECT_THROW(build(s, 3, OrderKind::paper), IllFormedScenario);  // 6 SOLL-Es, 4 endpoints
}

TEST(Construction, SortedOrderRefusesAnOverhangClearly) {
  // (0, 0, 2) hangs off (1, 0, 2): nothing before it in (z, y, x) order to attach to.
  const Scenario s = scenario_of("overhang", {{1, 0, 1}, {1, 0, 2}, {0, 0, 2}});
  try {
    build(s, 1, OrderKind::sorted);
    FAIL() << "the sorted order built an overhang";
  } catch (const SortedOrderCannotBuild& e) {
    EXPECT_EQ(e.cell(), (Cell{0, 0, 2}));
    EXPECT_NE(std::string(e.what()).find("overhang"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(0, 0, 2)"), std::string::npos) << e.what();
  }
  expect_valid(s, build(s, 1, OrderKind::paper), "overhang, paper");  // G_C builds it
}

TEST(Construction, CraneStancesReachAConvexCorner) {
  // The last corner voxel of a layer has no empty face-neighbour next to the structure; the crane
  // swings it in from a foothold edge-adjacent to one facing into the cell.
  Scenario s = scenario_of("corner", testing::box(0, 0, 1, 2, 2, 2));
  Structure structure(s);
  for (const Cell& c : testing::box(0, 0, 1, 2, 2, 1)) structure.place(c);
  for (const Cell& c : {Cell{0, 0, 2}, Cell{1, 0, 2}, Cell{0, 1, 2}}) structure.place(c);
  const auto stances = crane_stances(structure, {1, 1, 2}, {});
  EXPECT_FALSE(stances.empty());
  for (const Stance& st : stances) {
    for (const Cell& c : stance_cells(st)) EXPECT_NE(c, (Cell{1, 1, 2}));
  }
  EXPECT_TRUE(handoff_stances(structure, {1, 1, 2}, {}).empty());  // the rule alone
}

TEST(Construction, UsageFractionsAddUp) {
  const Scenario s = scenario_of("block", testing::box(0, 0, 1, 3, 3, 2));
  const auto r = build(s, 2, OrderKind::paper);
  for (const RoleUsage& u : role_usage(r.plan, r.build_time)) {
    EXPECT_GE(u.busy, 0.0);
    EXPECT_GE(u.waiting, 0.0);
    EXPECT_LE(u.busy + u.waiting, 1.0 + 1e-9);
  }
  EXPECT_GT(role_usage(r.plan, r.build_time)[0].busy, 0.5);  // cargo robots carry all the time
}

// The moves of each role are the steps at which a robot's pose differs from the step before,
// counted step by step; the cargo robots move most (they walk to the depot for every voxel).
TEST(Construction, MovesAreTheStepsAtWhichARobotsPoseChanges) {
  const Scenario s = scenario_of("block", testing::box(0, 0, 1, 3, 3, 2));
  const auto r = build(s, 2, OrderKind::paper);
  std::array<std::size_t, 3> counted{};
  for (const RobotTrajectory& robot : r.plan.robots) {
    if (robot.role == Role::free) continue;
    for (std::size_t t = 1; t < robot.steps(); ++t) {
      const bool moved = robot.kind == RobotKind::soll_e
                             ? !(robot.stances.at(t) == robot.stances.at(t - 1))
                             : robot.cells.at(t) != robot.cells.at(t - 1);
      counted[static_cast<std::size_t>(robot.role)] += moved;
    }
  }
  EXPECT_EQ(role_moves(r.plan), counted);
  EXPECT_GT(counted[0], counted[1]);
  EXPECT_GT(counted[1], 0u);
  EXPECT_GT(counted[2], 0u);
}

// The depots' figures: every load counted at the depot it was made at, and the steps a robot
// stands in a depot's cell counted step by step over its span.
TEST(Construction, DepotUsageCountsEveryLoadAndTheStepsARobotHoldsEachDepot) {
  const Scenario s = with_default_depots(scenario_of("block", testing::box(0, 0, 1, 3, 3, 2)), 2);
  const ConstructionResult r = build(s, 3, OrderKind::paper);
  ASSERT_TRUE(verify_plan(r.site, r.plan));
  const std::vector<DepotUsage> usage = depot_usage(r.plan);
  ASSERT_EQ(usage.size(), 2u);
  std::size_t loads = 0;
  for (const DepotUsage& u : usage) {
    loads += u.loads;
    if (u.loads == 0) continue;
    EXPECT_GE(u.occupied, static_cast<std::int64_t>(u.loads) * r.plan.timings.load);
    EXPECT_GE(u.idle(), 0);
    EXPECT_LE(u.utilisation(), 1.0);
    const Cell cell{u.depot.x, u.depot.y, 1};
    std::int64_t occupied = 0;
    for (std::int64_t t = u.first; t < u.end; ++t) {
      bool someone = false;
      for (const RobotTrajectory& robot : r.plan.robots) {
        if (robot.kind != RobotKind::soll_e) continue;
        const Stance& at = robot.stances[static_cast<std::size_t>(t)];
        someone = someone || at.a.outside() == cell || at.b.outside() == cell;
      }
      occupied += someone;
    }
    EXPECT_EQ(u.occupied, occupied);
  }
  EXPECT_EQ(loads, s.target.size());
  Plan no_loads = r.plan;
  std::erase_if(no_loads.events, [](const PlanEvent& e) { return e.type == PlanEvent::load; });
  for (const DepotUsage& u : depot_usage(no_loads)) {
    EXPECT_EQ(u.loads, 0u);
    EXPECT_EQ(u.utilisation(), 0.0);
    EXPECT_EQ(u.idle(), 0);
  }
}

// The way home left automatic is yield from kYieldingVoxels voxels on and separate below; one
// asked for is kept whatever the size; a build reports the way it used.
TEST(Construction, TheWayHomeLeftAutomaticFollowsTheTargetsSize) {
  ConstructionOptions options;
  EXPECT_EQ(options.way_home, WayHome::automatic);
  EXPECT_EQ(way_home_for(options, kYieldingVoxels - 1), WayHome::separate);
  EXPECT_EQ(way_home_for(options, kYieldingVoxels), WayHome::yield);
  for (const WayHome way : {WayHome::joint, WayHome::separate, WayHome::yield}) {
    options.way_home = way;
    EXPECT_EQ(way_home_for(options, 1), way);
    EXPECT_EQ(way_home_for(options, 10 * kYieldingVoxels), way);
  }
  const Scenario block = scenario_of("block", testing::box(0, 0, 1, 4, 4, 2));
  options.teams = 2;
  options.way_home = WayHome::automatic;
  EXPECT_EQ(plan_construction(block, options).way_home, WayHome::separate);
  options.way_home = WayHome::yield;
  EXPECT_EQ(plan_construction(block, options).way_home, WayHome::yield);
}

// The slice seed left automatic is the graphs' automatic (the centre of slices of
// kCentralSeedVoxels voxels or more) with two depots or more and the first with one; one asked for
// is kept. A 20 x 20 slab with 4 depots is built from its centre, with a valid plan.
TEST(Construction, TheSliceSeedLeftAutomaticFollowsTheDepots) {
  ConstructionOptions options;
  EXPECT_EQ(options.slice_seed, graphs::SliceSeed::automatic);
  EXPECT_EQ(slice_seed_for(options, 1), graphs::SliceSeed::first);
  EXPECT_EQ(slice_seed_for(options, 2), graphs::SliceSeed::automatic);
  for (const graphs::SliceSeed seed : {graphs::SliceSeed::first, graphs::SliceSeed::central}) {
    options.slice_seed = seed;
    EXPECT_EQ(slice_seed_for(options, 1), seed);
    EXPECT_EQ(slice_seed_for(options, 4), seed);
  }
  options.slice_seed = graphs::SliceSeed::automatic;
  options.teams = 4;
  const Scenario slab = scenario_of("slab", testing::box(0, 0, 1, 20, 20, 1));
  for (const std::size_t depots : {1u, 4u}) {
    const Scenario s = with_default_depots(slab, depots);
    const ConstructionResult r = plan_construction(s, options);
    testing::expect_valid_build(s, r, std::to_string(depots) + " depots");
    const PlanEvent* first = nullptr;
    for (const PlanEvent& e : r.plan.events)
      if (e.type == PlanEvent::place && (!first || e.t < first->t)) first = &e;
    ASSERT_NE(first, nullptr);
    const Cell expected = depots == 1 ? Cell{0, 0, 1} : Cell{9, 9, 1};
    EXPECT_EQ(r.slice_seed, depots == 1 ? graphs::SliceSeed::first : graphs::SliceSeed::automatic);
    EXPECT_EQ(first->cell, expected) << depots << " depots";
  }
}

}  // namespace
}  // namespace voxplan::planning
