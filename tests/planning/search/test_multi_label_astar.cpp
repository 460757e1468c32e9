#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <random>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "support/configurations.hpp"
#include "voxplan/planning/search/multi_label_astar.hpp"
#include "voxplan/planning/search/reachability.hpp"
#include "voxplan/planning/search/robot_spaces.hpp"

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;
namespace {

constexpr Direction kUp = Direction::plus_z;

struct BlockSite {
  Scenario scenario =
      make_scenario("block", geometry::Configuration(testing::box(0, 0, 1, 3, 3, 3)));
  Structure structure{scenario};
  BlockSite() {
    for (const Cell& c : scenario.target.cells()) structure.place(c);
  }
};

// BFS distances over the static stance graph from `from`.
std::unordered_map<Stance, int, StanceHash> bfs(const Structure& s, const Stance& from) {
  std::unordered_map<Stance, int, StanceHash> d{{from, 0}};
  std::deque<Stance> q{from};
  while (!q.empty()) {
    const Stance v = q.front();
    q.pop_front();
    for (const Stance& w : stance_moves(s, v, {})) {
      if (d.emplace(w, d[v] + 1).second) q.push_back(w);
    }
  }
  return d;
}

// Every consecutive pair of poses is a wait or a move of the robot model.
template <class Space>
void expect_feasible(const Space& space, const std::vector<typename Space::Pose>& poses) {
  std::vector<typename Space::Pose> next;
  for (std::size_t t = 1; t < poses.size(); ++t) {
    if (poses[t] == poses[t - 1]) continue;
    next.clear();
    space.neighbours(poses[t - 1], next);
    EXPECT_NE(std::find(next.begin(), next.end(), poses[t]), next.end()) << "step " << t;
  }
}

// Single-robot paths are shortest; a weighted search (weighted A*) is never shorter and at most w
// times as long (fewer expansions is what it is for, measured on whole builds in
// docs/robot-model.md, not a property of each search).
TEST(MultiLabelAStar, SingleRobotPathsAreShortestAndWeightedOnesWithinTheirFactor) {
  BlockSite site;
  const SolleSpace space{site.structure, {}};
  const ReservationTable empty;
  const std::vector<Stance> stances = all_stances(site.structure, {});
  SearchLimits weighted;
  weighted.heuristic_weight = 1.5;
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const Stance from = stances[rng() % stances.size()], to = stances[rng() % stances.size()];
    const auto distances = bfs(site.structure, from);
    const MultiLabelRequest<Stance> request{from, 0, {}, to};
    const auto path = multi_label_astar(space, request, empty, 0);
    const auto weighted_path = multi_label_astar(space, request, empty, 0, weighted);
    if (!distances.count(to)) {
      EXPECT_FALSE(path.status);
      EXPECT_FALSE(weighted_path.status);
      continue;
    }
    ASSERT_TRUE(path.status) << path.status.to_string();
    const int shortest = distances.at(to);
    EXPECT_EQ(static_cast<int>(path.poses.size()) - 1, shortest) << "trial " << trial;
    EXPECT_EQ(path.poses.front(), from);
    EXPECT_EQ(path.poses.back(), to);
    expect_feasible(space, path.poses);
    ASSERT_TRUE(weighted_path.status) << weighted_path.status.to_string();
    const int length = static_cast<int>(weighted_path.poses.size()) - 1;
    EXPECT_GE(length, shortest) << "trial " << trial;
    EXPECT_LE(length, 1.5 * shortest) << "trial " << trial;
    EXPECT_EQ(weighted_path.poses.back(), to);
    expect_feasible(space, weighted_path.poses);
  }
}

TEST(MultiLabelAStar, StanceHeuristicIsAdmissibleAndConsistent) {
  BlockSite site;
  const std::vector<Stance> stances = all_stances(site.structure, {});
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 30; ++trial) {
    const Stance goal = stances[rng() % stances.size()];
    const auto to_goal = bfs(site.structure, goal);  // moves are reversible: distances to the goal
    EXPECT_EQ(SolleSpace::heuristic(goal, goal), 0);
    for (const auto& [s, d] : to_goal) {
      ASSERT_LE(SolleSpace::heuristic(s, goal), d);
      for (const Stance& w : stance_moves(site.structure, s, {})) {
        ASSERT_LE(std::abs(SolleSpace::heuristic(s, goal) - SolleSpace::heuristic(w, goal)), 1);
      }
    }
  }
}

TEST(MultiLabelAStar, VisitsTheGoalsInOrderAndDwells) {
  BlockSite site;
  const SolleSpace space{site.structure, {}};
  const Stance start = Stance::of({{-3, 0, 0}, kUp}, {{-2, 0, 0}, kUp});
  const Stance depot = Stance::of({{5, 5, 0}, kUp}, {{5, 4, 0}, kUp});
  const Stance top = Stance::of({{1, 1, 3}, kUp}, {{2, 1, 3}, kUp});
  MultiLabelRequest<Stance> request{start, 10, {{{depot}, 2}, {{top}, 1}}, start};
  const auto path = multi_label_astar(space, request, ReservationTable{}, 0);
  ASSERT_TRUE(path.status);
  const auto d1 = bfs(site.structure, start), d2 = bfs(site.structure, depot),
             d3 = bfs(site.structure, top);
  EXPECT_EQ(static_cast<int>(path.poses.size()) - 1,
            d1.at(depot) + 2 + d2.at(top) + 1 + d3.at(start));
  ASSERT_EQ(path.goal_times.size(), 2u);
  EXPECT_EQ(path.poses[static_cast<std::size_t>(path.goal_times[0] - 10)], depot);
  EXPECT_EQ(path.poses[static_cast<std::size_t>(path.goal_times[0] - 10 + 2)],
            depot);  // dwell of 2
  EXPECT_LT(path.goal_times[0], path.goal_times[1]);
  EXPECT_EQ(path.poses[static_cast<std::size_t>(path.goal_times[1] - 10)], top);
}

// A request that ends at its last goal stops where that goal's dwell is over, as early as the full
// request's path gets there; planned on from there to the end, the two paths together are as long
// as the full request's.
TEST(MultiLabelAStar, ARequestEndingAtItsLastGoalStopsAfterItsDwell) {
  BlockSite site;
  const SolleSpace space{site.structure, {}};
  const Stance start = Stance::of({{-3, 0, 0}, kUp}, {{-2, 0, 0}, kUp});
  const Stance depot = Stance::of({{5, 5, 0}, kUp}, {{5, 4, 0}, kUp});
  const Stance top = Stance::of({{1, 1, 3}, kUp}, {{2, 1, 3}, kUp});
  MultiLabelRequest<Stance> full{start, 10, {{{depot}, 2}, {{top}, 1, 40}}, start};
  const auto whole = multi_label_astar(space, full, ReservationTable{}, 0);
  ASSERT_TRUE(whole.status);
  MultiLabelRequest<Stance> trip = full;
  trip.ends_at_last_goal = true;
  const auto to_top = multi_label_astar(space, trip, ReservationTable{}, 0);
  ASSERT_TRUE(to_top.status);
  ASSERT_EQ(to_top.goal_times.size(), 2u);
  EXPECT_EQ(to_top.goal_times, whole.goal_times);
  EXPECT_EQ(to_top.poses.back(), top);
  EXPECT_EQ(10 + static_cast<std::int64_t>(to_top.poses.size()) - 1, to_top.goal_times[1] + 1);
  const MultiLabelRequest<Stance> home{top, to_top.goal_times[1] + 1, {}, start};
  const auto back = multi_label_astar(space, home, ReservationTable{}, 0);
  ASSERT_TRUE(back.status);
  EXPECT_EQ(to_top.poses.size() + back.poses.size() - 1, whole.poses.size());
  // Without goals the flag changes nothing: the path still ends at the endpoint.
  MultiLabelRequest<Stance> no_goals{start, 0, {}, depot};
  no_goals.ends_at_last_goal = true;
  const auto plain = multi_label_astar(space, no_goals, ReservationTable{}, 0);
  ASSERT_TRUE(plain.status);
  EXPECT_EQ(plain.poses.back(), depot);
}

// A trip with two depots, the nearer one behind the robot and the other on its way to the hand-off:
// the heuristic is taken pose by pose (depot, then hand-off, then home), so the search goes
// straight to the second depot, expanding about what it does when that depot is the only one. A
// heuristic that added the moves to the nearest depot and the moves from the depot nearest the
// hand-off would take the detour's states for a shorter way and look at all of them first.
TEST(MultiLabelAStar, AmongSeveralDepotsTheHeuristicFollowsTheOneOnTheWay) {
  const Scenario strip = make_scenario("strip", geometry::Configuration({Cell{0, 0, 1}}),
                                       BaseRectangle{{-12, -2}, {12, 3}});
  const Structure base(strip);  // nothing built yet: the bare base
  const SolleSpace space{base, {}};
  const Stance start = Stance::of({{-4, 1, 0}, kUp}, {{-4, 2, 0}, kUp});
  const Stance behind = Stance::of({{-8, 1, 0}, kUp}, {{-8, 2, 0}, kUp});
  const Stance on_the_way = Stance::of({{4, 1, 0}, kUp}, {{4, 2, 0}, kUp});
  const Stance handoff = Stance::of({{7, 1, 0}, kUp}, {{7, 2, 0}, kUp});
  const auto trip = [&](std::vector<Stance> depots) {
    MultiLabelRequest<Stance> request{start, 0, {{std::move(depots), 2}, {{handoff}, 1}}, start};
    return multi_label_astar(space, request, ReservationTable{}, 0);
  };
  const auto both = trip({behind, on_the_way}), one = trip({on_the_way});
  ASSERT_TRUE(both.status);
  ASSERT_TRUE(one.status);
  const auto from_start = bfs(base, start), from_depot = bfs(base, on_the_way),
             from_handoff = bfs(base, handoff);
  ASSERT_LT(from_start.at(behind), from_start.at(on_the_way));  // the nearer depot is behind
  EXPECT_EQ(static_cast<int>(both.poses.size()) - 1,
            from_start.at(on_the_way) + 2 + from_depot.at(handoff) + 1 + from_handoff.at(start));
  EXPECT_EQ(both.poses[static_cast<std::size_t>(both.goal_times[0])], on_the_way);
  EXPECT_LE(both.expansions, one.expansions + 2) << "one depot: " << one.expansions;
}

TEST(MultiLabelAStar, AvoidsReservedCellsAndWaitsWhenItMust) {
  BlockSite site;
  const CrawlerSpace space{site.structure};
  ReservationTable table;
  // Robot 1 parks in (1, 1, 2) for ever; robot 2 must go around it through the block.
  ASSERT_TRUE(table.reserve_from({1, 1, 2}, instant(0), 1));
  const auto around =
      multi_label_astar(space, MultiLabelRequest<Cell>{{1, 1, 1}, 0, {}, {1, 1, 3}}, table, 2);
  ASSERT_TRUE(around.status);
  EXPECT_EQ(around.poses.size(), 5u);  // 4 moves instead of 2
  for (const Cell& c : around.poses) EXPECT_NE(c, (Cell{1, 1, 2}));
  // A cell reserved only until t = 3: waiting is shorter than any detour? Here the goal itself.
  ReservationTable busy;
  for (Tick tick = 0; tick <= instant(3); ++tick) ASSERT_TRUE(busy.reserve({1, 1, 2}, tick, 1));
  const auto waited =
      multi_label_astar(space, MultiLabelRequest<Cell>{{1, 1, 1}, 0, {}, {1, 1, 2}}, busy, 2);
  ASSERT_TRUE(waited.status);
  EXPECT_EQ(waited.poses.size(), 5u);  // arrives at t = 4, right after the reservation ends
  EXPECT_EQ(waited.poses.back(), (Cell{1, 1, 2}));
  // Unreachable: the endpoint is someone else's for ever.
  const auto blocked = multi_label_astar(
      space, MultiLabelRequest<Cell>{{1, 1, 1}, 0, {}, {1, 1, 2}}, table, 2, {20000});
  EXPECT_FALSE(blocked.status);
}

TEST(MultiLabelAStar, AGoalWithoutPosesHasNoPath) {
  BlockSite site;
  const CrawlerSpace space{site.structure};
  const auto path = multi_label_astar(
      space, MultiLabelRequest<Cell>{{1, 1, 1}, 0, {{{}, 1}}, {1, 1, 1}}, ReservationTable{}, 0);
  EXPECT_FALSE(path.status);
  EXPECT_EQ(path.expansions, 0u);
}

// The reference the safe-interval search is checked against: a plain breadth-first search over
// (pose, label) one step at a time (wait, move, or a goal's dwell), with the reservation rules
// written out tick by tick. Returns the earliest arrival at an end pose that stays free for ever,
// or -1 if there is none before `horizon`.
template <class Space>
std::int64_t earliest_arrival_step_by_step(const Space& space,
                                           const MultiLabelRequest<typename Space::Pose>& request,
                                           const ReservationTable& table, RobotId robot,
                                           std::int64_t horizon) {
  using Pose = typename Space::Pose;
  auto free_at = [&](const Pose& p, Tick tick) {
    std::vector<Cell> cells;
    space.cells(p, cells);
    for (const Cell& c : cells)
      if (!table.is_free(c, tick, robot)) return false;
    return true;
  };
  auto free_for_ever = [&](const Pose& p, Tick tick) {
    std::vector<Cell> cells;
    space.cells(p, cells);
    for (const Cell& c : cells)
      if (!table.is_free_from(c, tick, robot)) return false;
    return true;
  };
  const std::vector<Pose> single{request.endpoint};
  const std::vector<Pose>& ends = request.park.empty() ? single : request.park;
  auto in = [](const std::vector<Pose>& set, const Pose& p) {
    return std::find(set.begin(), set.end(), p) != set.end();
  };
  const std::size_t goals = request.goals.size();
  // layer[t]: states (pose, label) reachable at instant t; seen[t][label]: their poses.
  const auto layers = static_cast<std::size_t>(horizon - request.start_time + 1);
  std::vector<std::vector<std::pair<Pose, std::size_t>>> layer(layers);
  std::vector<std::vector<std::unordered_set<Pose, typename Space::PoseHash>>> seen(
      layers, std::vector<std::unordered_set<Pose, typename Space::PoseHash>>(goals + 1));
  auto add = [&](std::int64_t t, const Pose& p, std::size_t label) {
    if (t > horizon) return;
    const auto i = static_cast<std::size_t>(t - request.start_time);
    if (seen[i][label].insert(p).second) layer[i].emplace_back(p, label);
  };
  if (!free_at(request.start, instant(request.start_time))) return -1;
  add(request.start_time, request.start, 0);
  for (std::int64_t t = request.start_time; t <= horizon; ++t) {
    // Dwells of length 0 add states to this very layer: go through it by index.
    auto& here = layer[static_cast<std::size_t>(t - request.start_time)];
    for (std::size_t i = 0; i < here.size(); ++i) {
      const auto [p, label] = here[i];
      if (label == goals && in(ends, p) && free_for_ever(p, instant(t))) return t;
      if (label < goals && in(request.goals[label].poses, p) &&
          t >= request.goals[label].not_before) {
        const int dwell = request.goals[label].dwell;
        bool clear = true;
        for (Tick k = instant(t); k <= instant(t + dwell); ++k) clear = clear && free_at(p, k);
        if (clear) add(t + dwell, p, label + 1);
      }
      if (!free_at(p, move_after(t))) continue;
      std::vector<Pose> next{p};
      space.neighbours(p, next);
      for (const Pose& q : next) {
        if (free_at(q, move_after(t)) && free_at(q, instant(t + 1))) add(t + 1, q, label);
      }
    }
  }
  return -1;
}

// Every instant and move of `path` is free for `robot`, each dwell is spent at its goal from its
// not_before on, and the path ends at an end pose free for ever.
template <class Space>
void expect_respects_reservations(const Space& space,
                                  const MultiLabelRequest<typename Space::Pose>& request,
                                  const MultiLabelPath<typename Space::Pose>& path,
                                  const ReservationTable& table, RobotId robot) {
  using Pose = typename Space::Pose;
  auto cells_of = [&](const Pose& p) {
    std::vector<Cell> cells;
    space.cells(p, cells);
    return cells;
  };
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const std::int64_t t = request.start_time + static_cast<std::int64_t>(i);
    for (const Cell& c : cells_of(path.poses[i])) {
      EXPECT_TRUE(table.is_free(c, instant(t), robot)) << "at t = " << t;
      if (i + 1 < path.poses.size()) {
        EXPECT_TRUE(table.is_free(c, move_after(t), robot));
      }
      if (i > 0) {
        EXPECT_TRUE(table.is_free(c, move_after(t - 1), robot));
      }
    }
  }
  ASSERT_EQ(path.goal_times.size(), request.goals.size());
  std::int64_t previous = request.start_time;
  for (std::size_t g = 0; g < request.goals.size(); ++g) {
    const auto& goal = request.goals[g];
    const std::int64_t at = path.goal_times[g];
    EXPECT_GE(at, previous);
    EXPECT_GE(at, goal.not_before);
    for (std::int64_t t = at; t <= at + goal.dwell; ++t) {
      const auto i = static_cast<std::size_t>(t - request.start_time);
      ASSERT_LT(i, path.poses.size());
      EXPECT_NE(std::find(goal.poses.begin(), goal.poses.end(), path.poses[i]), goal.poses.end());
    }
    previous = at + goal.dwell;
  }
  const Tick arrival =
      instant(request.start_time + static_cast<std::int64_t>(path.poses.size()) - 1);
  for (const Cell& c : cells_of(path.poses.back()))
    EXPECT_TRUE(table.is_free_from(c, arrival, robot));
}

// Random reservations of three other robots — passing ticks, permanent ones from a tick on, an
// endpoint — then random requests with goals, dwells, not_before and parking: the safe-interval
// search finds a path exactly when the step-by-step reference does, arriving as early, and its
// path respects every reservation.
template <class Space>
void check_against_step_by_step(const Space& space, const std::vector<typename Space::Pose>& poses,
                                std::uint64_t seed,
                                const LandmarkDistances<Space>* landmark = nullptr) {
  using Pose = typename Space::Pose;
  std::mt19937_64 rng(seed);
  std::vector<Cell> cells;
  for (const Pose& p : poses) space.cells(p, cells);
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  int solved = 0, unsolved = 0, resumed = 0;
  for (int trial = 0; trial < 60; ++trial) {
    ReservationTable table;
    for (int r = 0; r < 40; ++r) {
      const Cell& c = cells[rng() % cells.size()];
      const auto owner = static_cast<RobotId>(1 + rng() % 3);
      const Tick from = static_cast<Tick>(rng() % 80);
      const Tick length = static_cast<Tick>(1 + rng() % 12);
      for (Tick k = from; k < from + length; ++k) table.reserve(c, k, owner);
    }
    for (int r = 0; r < 2; ++r)
      table.reserve_from(cells[rng() % cells.size()], static_cast<Tick>(rng() % 120), 4);
    if (trial % 3 == 0) table.reserve_endpoint(cells[rng() % cells.size()], 5);
    // Our own reservations never block us.
    table.reserve(cells[rng() % cells.size()], static_cast<Tick>(rng() % 60), 0);

    MultiLabelRequest<Pose> request;
    request.start = poses[rng() % poses.size()];
    request.start_time = static_cast<std::int64_t>(rng() % 10);
    request.endpoint = poses[rng() % poses.size()];
    const auto goal_count = rng() % 3;
    for (std::size_t g = 0; g < goal_count; ++g) {
      typename MultiLabelRequest<Pose>::Goal goal;
      for (int k = 0; k < 2; ++k) goal.poses.push_back(poses[rng() % poses.size()]);
      goal.dwell = static_cast<int>(rng() % 3);
      if (rng() % 2) goal.not_before = request.start_time + static_cast<std::int64_t>(rng() % 30);
      request.goals.push_back(goal);
    }
    if (rng() % 3 == 0)
      for (int k = 0; k < 3; ++k) request.park.push_back(poses[rng() % poses.size()]);

    const auto path = multi_label_astar(space, request, table, 0, {}, landmark);
    const std::int64_t expected = earliest_arrival_step_by_step(space, request, table, 0, 200);
    ASSERT_NE(path.status.code, PlannerStatus::expansion_limit) << "trial " << trial;
    ASSERT_EQ(static_cast<bool>(path.status), expected >= 0) << "trial " << trial;
    // Stopped early and resumed, the search is the one it would have been: the same outcome,
    // path and expansions.
    SearchMemory<Pose> memory;
    MultiLabelAStar<Space> astar(space, table, 0, memory, landmark);
    const std::size_t early = 1 + rng() % 40;
    if (astar.solve(request, {early}).status.code == PlannerStatus::expansion_limit) {
      ++resumed;
      const auto rest = astar.resume(SearchLimits{}.max_expansions);
      EXPECT_EQ(rest.status.code, path.status.code) << "trial " << trial;
      EXPECT_EQ(rest.poses, path.poses) << "trial " << trial;
      EXPECT_EQ(rest.goal_times, path.goal_times) << "trial " << trial;
      EXPECT_EQ(rest.expansions, path.expansions) << "trial " << trial;
    }
    // The check without time never turns down a request that has a path.
    if (!reachable_eventually(space, request, table, 0)) {
      EXPECT_LT(expected, 0) << "trial " << trial;
    }
    if (!path.status) {
      ++unsolved;
      continue;
    }
    ++solved;
    EXPECT_EQ(request.start_time + static_cast<std::int64_t>(path.poses.size()) - 1, expected)
        << "trial " << trial;
    EXPECT_EQ(path.poses.front(), request.start);
    expect_feasible(space, path.poses);
    expect_respects_reservations(space, request, path, table, 0);
  }
  // Both outcomes occur, so the comparison means something either way.
  EXPECT_GT(solved, 10);
  EXPECT_GT(unsolved, 0);
  EXPECT_GT(resumed, 10);
}

TEST(MultiLabelAStar, SafeIntervalsArriveAsEarlyAsAStepByStepSearchCrawler) {
  BlockSite site;
  const CrawlerSpace space{site.structure};
  std::vector<Cell> cells;
  for (const Cell& c : testing::box(0, 0, 1, 3, 3, 3)) cells.push_back(c);
  check_against_step_by_step(space, cells, 21);
}

// Stances on and around the block (the base is large): those near it.
std::vector<Stance> stances_near_the_block(const BlockSite& site) {
  std::vector<Stance> stances = all_stances(site.structure, {});
  std::erase_if(stances, [](const Stance& s) {
    auto far = [](const Face& f) {
      return f.cell.x < -1 || f.cell.y < -1 || f.cell.x > 3 || f.cell.y > 3;
    };
    return far(s.a) || far(s.b);
  });
  return stances;
}

TEST(MultiLabelAStar, SafeIntervalsArriveAsEarlyAsAStepByStepSearchSolle) {
  BlockSite site;
  const SolleSpace space{site.structure, {}};
  check_against_step_by_step(space, stances_near_the_block(site), 22);
}

// Landmark distances are the breadth-first distances from the landmark set, and their bound never
// exceeds the moves between two stances.
TEST(LandmarkDistances, AreBreadthFirstDistancesAndBoundTheMovesBetweenAnyTwoStances) {
  BlockSite site;
  const SolleSpace space{site.structure, {}};
  const std::vector<Stance> stances = all_stances(site.structure, {});
  std::mt19937_64 rng(41);
  const Stance landmark = stances[rng() % stances.size()];
  const LandmarkDistances<SolleSpace> from(space, std::span<const Stance>(&landmark, 1));
  const auto reference = bfs(site.structure, landmark);
  EXPECT_EQ(from.size(), reference.size());
  for (const auto& [s, d] : reference) ASSERT_EQ(from.to(s), d);
  int exact = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Stance a = stances[rng() % stances.size()], b = stances[rng() % stances.size()];
    const auto between = bfs(site.structure, a);
    if (!between.count(b)) continue;
    const int bound = std::abs(from.to(a) - from.to(b));  // as MultiLabelAStar takes it
    ASSERT_LE(bound, between.at(b)) << "trial " << trial;
    exact += bound == between.at(b);
  }
  EXPECT_GT(exact, 0);  // it is exact along shortest paths from the landmark
  // A pose the search did not reach has no distance (and MultiLabelAStar then takes no bound).
  EXPECT_EQ(from.to(Stance::of({{100, 100, 0}, kUp}, {{101, 100, 0}, kUp})), -1);
}

// Checks the landmark table against a breadth-first search of the current graph: every stance
// connected to the landmarks has a distance, none above the search's (a lower bound; a stance cut
// off from them may keep any), and no move changes it by more than one (so |d(p) - d(q)| bounds
// the moves between any two stances). Returns the first property broken, or "".
std::string landmark_bound_broken(const Structure& structure,
                                  const LandmarkDistances<SolleSpace>& table,
                                  std::span<const Stance> landmarks) {
  const SolleSpace space{structure, {}};
  const LandmarkDistances<SolleSpace> exact(space, landmarks);
  std::vector<Stance> around;
  for (const Stance& s : all_stances(structure, {})) {
    const int d = table.to(s), e = exact.to(s);
    if (e >= 0 && d < 0) return "a connected stance has no distance";
    if (e >= 0 && d > e) return "a distance above the breadth-first search's";
    around.clear();
    space.neighbours(s, around);
    for (const Stance& q : around)
      if (d >= 0 && table.to(q) >= 0 && std::abs(d - table.to(q)) > 1)
        return "a move that changes the distance by more than one";
  }
  return "";
}

// LandmarkDistances::lower keeps the table a consistent lower bound as a structure grows, given
// the stances on each new voxel (append_stances_on, as the construction planner calls it), where
// the table of the first graph alone does not stay one. Voxels placed in random orders, fixed
// seeds; every placement checked against a fresh breadth-first search.
TEST(LandmarkDistances, LoweredAfterEachPlacementTheyStayAConsistentLowerBound) {
  const Scenario scenario =
      make_scenario("block", geometry::Configuration(testing::box(0, 0, 1, 4, 4, 3)));
  // Landmarks on the base beyond the target, which no voxel covers.
  const std::vector<Stance> landmarks{Stance::of({{-1, -1, 0}, kUp}, {{0, -1, 0}, kUp}),
                                      Stance::of({{4, 4, 0}, kUp}, {{4, 3, 0}, kUp})};
  int unlowered_broken = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Structure structure{scenario};
    const SolleSpace space{structure, {}};
    LandmarkDistances<SolleSpace> table(space, landmarks);
    const LandmarkDistances<SolleSpace> stale = table;  // of the bare base, never lowered
    std::vector<Cell> cells(scenario.target.cells().begin(), scenario.target.cells().end());
    std::mt19937_64 rng(seed);
    std::shuffle(cells.begin(), cells.end(), rng);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      structure.place(cells[i]);
      std::vector<Stance> fresh;
      append_stances_on(structure, cells[i], {}, fresh);  // as the construction planner does
      table.lower(space, fresh);
      ASSERT_EQ(landmark_bound_broken(structure, table, landmarks), "")
          << "seed " << seed << ", placement " << i;
      unlowered_broken += !landmark_bound_broken(structure, stale, landmarks).empty();
    }
  }
  EXPECT_GT(unlowered_broken, 0);  // the check can fail: the first graph's table breaks it
}

// With landmark distances in the heuristic, the search still arrives exactly when the step-by-step
// reference does.
TEST(MultiLabelAStar, WithALandmarkSafeIntervalsStillArriveAsEarlyAsAStepByStepSearch) {
  BlockSite site;
  const SolleSpace space{site.structure, {}};
  const std::vector<Stance> stances = stances_near_the_block(site);
  const std::vector<Stance> landmarks(stances.begin(), stances.begin() + 3);
  const LandmarkDistances<SolleSpace> landmark(space, landmarks);
  check_against_step_by_step(space, stances, 23, &landmark);
}

// SolleSpace numbers its stances (NumberedPoses, the landmark table's keys): every stance of the
// structure, with every stance kind allowed, gets its own key, and a pose off the structure's box
// none.
TEST(SolleSpace, NumbersEveryStanceApart) {
  BlockSite site;
  const SolleSpace space{site.structure, {}};
  const auto keys = space.pose_keys();
  std::unordered_map<std::uint64_t, Stance> seen;
  const std::vector<Stance> stances = all_stances(site.structure, {});
  for (const Stance& s : stances) {
    const std::uint64_t key = keys(s);
    ASSERT_NE(key, kNoPoseKey);
    const auto [it, fresh] = seen.emplace(key, s);
    ASSERT_TRUE(fresh || it->second == s) << "two stances share key " << key;
  }
  EXPECT_EQ(seen.size(), stances.size());
  EXPECT_GT(stances.size(), 100u);
  EXPECT_EQ(keys(Stance::of({{100, 100, 0}, kUp}, {{101, 100, 0}, kUp})), kNoPoseKey);
}

}  // namespace
}  // namespace voxplan::planning
