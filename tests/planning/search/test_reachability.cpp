// Reachability without time: can_leave finds dead ends, and whatever it calls a dead end MLA*
// cannot leave either.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

#include "support/configurations.hpp"
#include "voxplan/planning/search/multi_label_astar.hpp"
#include "voxplan/planning/search/reachability.hpp"
#include "voxplan/planning/search/robot_spaces.hpp"

namespace voxplan::planning {

using geometry::Cell;
namespace {

struct Site {
  Scenario scenario;
  Structure structure;
  explicit Site(const std::vector<Cell>& cells)
      : scenario(make_scenario("site", geometry::Configuration(cells))), structure(scenario) {
    for (const Cell& c : scenario.target.cells()) structure.place(c);
  }
};

constexpr RobotId kRobot = 0, kOther = 1;

TEST(CanLeave, AWalledInCellIsADeadEndAndALaterWallIsNot) {
  // An MMIC-I in a 5-cell row on the base: walls on both sides of the middle cell and under it
  // (the base is part of the structure) wall it in for good.
  const Site site(testing::box(0, 0, 1, 5, 1, 1));
  const CrawlerSpace space{site.structure};
  const Cell start{2, 0, 1}, home{0, 0, 1};
  ReservationTable table;
  EXPECT_TRUE(can_leave(space, start, 0, home, table, kRobot, 64));
  ASSERT_TRUE(table.reserve_from({1, 0, 1}, instant(0), kOther));
  ASSERT_TRUE(table.reserve_from({3, 0, 1}, instant(0), kOther));
  ASSERT_TRUE(table.reserve_from({2, 0, 0}, instant(0), kOther));
  EXPECT_FALSE(can_leave(space, start, 0, home, table, kRobot, 64));
  // From step 10 on: a robot there at step 0 gets through first.
  ReservationTable later;
  ASSERT_TRUE(later.reserve_from({1, 0, 1}, instant(10), kOther));
  ASSERT_TRUE(later.reserve_from({3, 0, 1}, instant(10), kOther));
  ASSERT_TRUE(later.reserve_from({2, 0, 0}, instant(10), kOther));
  EXPECT_TRUE(can_leave(space, start, 0, home, later, kRobot, 64));
  EXPECT_FALSE(can_leave(space, start, 10, home, later, kRobot, 64));
  // The limit: a region of at least `limit` poses counts as a way out.
  EXPECT_TRUE(can_leave(space, start, 0, Cell{9, 9, 9}, ReservationTable{}, kRobot, 3));
}

TEST(ReachableEventually, AGoalWhoseWayOnClosesBeforeTheRobotCanLeaveItIsUnreachable) {
  // An MMIC-I in a 5-cell row on the base goes to the far end and back home. The far end's two
  // neighbours (the row's cell beside it and the base under it) close for good at step 5 (voxels
  // are placed, robots park): the far end is reached at step 4 at the earliest, so it can be left
  // at step 5 at the earliest, too late -- though the far end and home each lie in the start's
  // part at the depth they are reached, all the check without order looked at.
  const Site site(testing::box(0, 0, 1, 5, 1, 1));
  const CrawlerSpace space{site.structure};
  const Cell home{0, 0, 1}, far{4, 0, 1};
  MultiLabelRequest<Cell> request{home, 0, {{{far}, 0}}, home};
  auto closing_at = [](std::int64_t step) {
    ReservationTable table;
    EXPECT_TRUE(table.reserve_from({3, 0, 1}, instant(step), kOther));
    EXPECT_TRUE(table.reserve_from({4, 0, 0}, instant(step), kOther));
    return table;
  };
  EXPECT_TRUE(reachable_eventually(space, request, ReservationTable{}, kRobot));
  const ReservationTable at5 = closing_at(5), at6 = closing_at(6);
  EXPECT_FALSE(reachable_eventually(space, request, at5, kRobot));
  EXPECT_FALSE(multi_label_astar(space, request, at5, kRobot).status);
  // Closing at step 6, there is time to leave (at step 5, into the row's cell beside it).
  EXPECT_TRUE(reachable_eventually(space, request, at6, kRobot));
  EXPECT_TRUE(multi_label_astar(space, request, at6, kRobot).status);
  // A dwell or a not_before at the far end delays the way on: a dwell of one step is too long.
  request.goals[0].dwell = 1;
  EXPECT_FALSE(reachable_eventually(space, request, at6, kRobot));
  EXPECT_FALSE(multi_label_astar(space, request, at6, kRobot).status);
  request.goals[0].dwell = 0;
  request.goals[0].not_before = 4;
  EXPECT_TRUE(reachable_eventually(space, request, at6, kRobot));
  request.goals[0].not_before = 5;
  EXPECT_FALSE(reachable_eventually(space, request, at6, kRobot));
  EXPECT_FALSE(multi_label_astar(space, request, at6, kRobot).status);
  // With a visit limit below what the proof needs, the check is undecided and says true (the
  // search decides); with one above it, the same answer as without.
  EXPECT_TRUE(reachable_eventually(space, request, at6, kRobot, 3));
  EXPECT_FALSE(reachable_eventually(space, request, at6, kRobot, 100000));
  // A goal without poses is never reached.
  request.goals.push_back({});
  EXPECT_FALSE(reachable_eventually(space, request, ReservationTable{}, kRobot));
}

// Seeded: random permanent walls on a 4x4x2 block; from every cell, a dead end by can_leave (any
// limit) has no path home for MLA* either, and with a limit above the block's size can_leave is
// exactly "MLA* finds a path".
TEST(CanLeave, AgreesWithTheSearchOnRandomWalls) {
  const Site site(testing::box(0, 0, 1, 4, 4, 2));
  const CrawlerSpace space{site.structure};
  const std::vector<Cell> cells(site.scenario.target.cells().begin(),
                                site.scenario.target.cells().end());
  std::mt19937 rng(11);
  int dead_ends = 0;
  for (int round = 0; round < 60; ++round) {
    ReservationTable table;
    const Cell home = cells[rng() % cells.size()];
    for (const Cell& c : cells) {
      if (c != home && rng() % 3 == 0) {
        ASSERT_TRUE(table.reserve_from(c, instant(0), kOther));
      }
    }
    for (const Cell& start : cells) {
      if (!table.is_free(start, instant(0), kRobot)) continue;
      MultiLabelRequest<Cell> request;
      request.start = start;
      request.endpoint = home;
      const bool path = static_cast<bool>(multi_label_astar(space, request, table, kRobot).status);
      EXPECT_EQ(can_leave(space, start, 0, home, table, kRobot, 1000), path);
      if (!can_leave(space, start, 0, home, table, kRobot, 4)) {
        ++dead_ends;
        EXPECT_FALSE(path);
      }
    }
  }
  EXPECT_GT(dead_ends, 0);  // the test saw some
}

// Seeded: cells of a 4x4x2 block closing for good at random steps (voxels placed, robots parking)
// and requests through one or two goals with dwells and not_before. With closures for good only,
// waiting never opens a way, so the check without time is exact: it refuses a request exactly when
// MLA* finds no path at any time.
TEST(ReachableEventually, IsExactWhenEveryReservationIsForGood) {
  const Site site(testing::box(0, 0, 1, 4, 4, 2));
  const CrawlerSpace space{site.structure};
  const std::vector<Cell> cells(site.scenario.target.cells().begin(),
                                site.scenario.target.cells().end());
  std::mt19937 rng(12);
  int no_path = 0;
  const int rounds = 400;
  for (int round = 0; round < rounds; ++round) {
    ReservationTable table;
    MultiLabelRequest<Cell> request;
    request.start = cells[rng() % cells.size()];
    request.endpoint = cells[rng() % cells.size()];
    for (const Cell& c : cells) {
      if (c != request.start && c != request.endpoint && rng() % 4 == 0) {
        ASSERT_TRUE(table.reserve_from(c, instant(static_cast<std::int64_t>(rng() % 10)), kOther));
      }
    }
    const auto goals = 1 + rng() % 2;
    for (std::size_t g = 0; g < goals; ++g) {
      MultiLabelRequest<Cell>::Goal goal;
      goal.poses.push_back(cells[rng() % cells.size()]);
      goal.dwell = static_cast<int>(rng() % 3);
      if (rng() % 2) goal.not_before = static_cast<std::int64_t>(rng() % 8);
      request.goals.push_back(goal);
    }
    const bool path = static_cast<bool>(multi_label_astar(space, request, table, kRobot).status);
    no_path += !path;
    EXPECT_EQ(reachable_eventually(space, request, table, kRobot), path) << "round " << round;
  }
  // Both answers occur often, so the agreement means something either way.
  EXPECT_GT(no_path, rounds / 10);
  EXPECT_GT(rounds - no_path, rounds / 10);
}

// The check by its definition, written as simply as it can be: a search in levels of time over
// (pose, goals done), each pair taken at its earliest step and checked open at that step (the
// breadth-first search reachable_eventually was before it became an A* search). O(pairs^2).
template <PoseSpace Space>
bool reachable_by_levels(const Space& space, const MultiLabelRequest<typename Space::Pose>& request,
                         const ReservationTable& table, RobotId robot) {
  using Pose = typename Space::Pose;
  std::vector<std::vector<Pose>> sets;
  for (const auto& goal : request.goals) sets.push_back(goal.poses);
  sets.push_back(request.park.empty() ? std::vector<Pose>{request.endpoint} : request.park);
  const std::size_t last = sets.size() - 1;
  auto in = [&](const Pose& p, std::size_t stage) {
    return std::find(sets[stage].begin(), sets[stage].end(), p) != sets[stage].end();
  };
  std::multimap<std::int64_t, std::pair<Pose, std::size_t>> by_step;
  std::vector<std::pair<Pose, std::size_t>> settled;
  std::vector<Cell> cells;
  std::vector<Pose> around;
  by_step.emplace(request.start_time, std::pair{request.start, std::size_t{0}});
  while (!by_step.empty()) {
    const auto [step, pair] = *by_step.begin();
    by_step.erase(by_step.begin());
    const auto& [p, stage] = pair;
    if (std::find(settled.begin(), settled.end(), pair) != settled.end()) continue;
    const bool start = stage == 0 && p == request.start;
    if (!start && !detail::open_at(space, table, robot, p, step, cells)) continue;
    settled.push_back(pair);
    const bool any_end = request.ends_at_last_goal && !request.goals.empty();
    if (stage == last && (any_end || in(p, last))) return true;
    if (stage < last && in(p, stage)) {
      const auto& goal = request.goals[stage];
      by_step.emplace(std::max(step, goal.not_before) + goal.dwell, std::pair{p, stage + 1});
    }
    around.clear();
    space.neighbours(p, around);
    for (const Pose& q : around) by_step.emplace(step + 1, std::pair{q, stage});
  }
  return false;
}

// Seeded: cells of a block closing for good at random steps, other cells held for a while, and
// requests through up to two goals of up to three poses with dwells and not_before, some ending at
// their last goal, for SOLL-E stances and MMIC-I cells. The A* search answers as the search by
// levels of time does.
template <PoseSpace Space>
void expect_the_answer_of_the_search_by_levels(const Space& space,
                                               const std::vector<typename Space::Pose>& poses,
                                               const std::vector<Cell>& cells, unsigned seed) {
  std::mt19937 rng(seed);
  int yes = 0;
  const int rounds = 300;
  for (int round = 0; round < rounds; ++round) {
    ReservationTable table;
    MultiLabelRequest<typename Space::Pose> request;
    request.start = poses[rng() % poses.size()];
    request.start_time = static_cast<std::int64_t>(rng() % 3);
    request.endpoint = poses[rng() % poses.size()];
    for (const Cell& c : cells) {
      if (rng() % 4 == 0) {
        (void)table.reserve_from(c, instant(static_cast<std::int64_t>(rng() % 7)), kOther);
      } else if (rng() % 4 == 0) {
        (void)table.reserve(c, instant(static_cast<std::int64_t>(rng() % 12)), kOther);
      }
    }
    const auto goals = rng() % 3;
    for (std::size_t g = 0; g < goals; ++g) {
      typename MultiLabelRequest<typename Space::Pose>::Goal goal;
      for (auto k = 1 + rng() % 3; k-- > 0;) goal.poses.push_back(poses[rng() % poses.size()]);
      goal.dwell = static_cast<int>(rng() % 3);
      if (rng() % 2) goal.not_before = static_cast<std::int64_t>(rng() % 10);
      request.goals.push_back(goal);
    }
    request.ends_at_last_goal = rng() % 4 == 0;
    const bool expected = reachable_by_levels(space, request, table, kRobot);
    yes += expected;
    EXPECT_EQ(reachable_eventually(space, request, table, kRobot), expected) << "round " << round;
  }
  EXPECT_GT(yes, rounds / 10);
  EXPECT_GT(rounds - yes, rounds / 10);
}

TEST(ReachableEventually, AnswersAsTheSearchByLevelsOfTime) {
  const Site site(testing::box(0, 0, 1, 3, 3, 2));
  std::vector<Cell> cells(site.scenario.target.cells().begin(), site.scenario.target.cells().end());
  expect_the_answer_of_the_search_by_levels(CrawlerSpace{site.structure}, cells, cells, 21);
  const Site row(testing::box(0, 0, 1, 8, 2, 1));
  std::vector<Cell> row_cells(row.scenario.target.cells().begin(),
                              row.scenario.target.cells().end());
  expect_the_answer_of_the_search_by_levels(CrawlerSpace{row.structure}, row_cells, row_cells, 23);
  // The SOLL-E's poses stand on the outside: the cells around the block and the base near it.
  std::vector<Cell> outside;
  for (int x = -1; x <= 3; ++x)
    for (int y = -1; y <= 3; ++y)
      for (int z = 1; z <= 3; ++z)
        if (!site.structure.is_occupied({x, y, z})) outside.push_back({x, y, z});
  const SolleSpace solle{site.structure, {}};
  std::vector<Stance> stances = all_stances(site.structure, {});
  std::erase_if(stances, [&](const Stance& s) {
    return std::find(outside.begin(), outside.end(), s.a.outside()) == outside.end();
  });
  ASSERT_GT(stances.size(), 50u);
  expect_the_answer_of_the_search_by_levels(solle, stances, outside, 22);
}

}  // namespace
}  // namespace voxplan::planning
