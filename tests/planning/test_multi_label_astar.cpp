#include <gtest/gtest.h>

#include <deque>
#include <random>
#include <unordered_map>

#include "support/configurations.hpp"
#include "voxplan/planning/multi_label_astar.hpp"
#include "voxplan/planning/robot_spaces.hpp"

namespace voxplan::planning {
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

TEST(MultiLabelAStar, SingleRobotPathsAreShortest) {
  BlockSite site;
  const SolleSpace space{site.structure, {}};
  const ReservationTable empty;
  const std::vector<Stance> stances = all_stances(site.structure, {});
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const Stance from = stances[rng() % stances.size()], to = stances[rng() % stances.size()];
    const auto distances = bfs(site.structure, from);
    const auto path =
        multi_label_astar(space, MultiLabelRequest<Stance>{from, 0, {}, to}, empty, 0);
    if (!distances.count(to)) {
      EXPECT_FALSE(path.status);
      continue;
    }
    ASSERT_TRUE(path.status) << path.status.to_string();
    EXPECT_EQ(static_cast<int>(path.poses.size()) - 1, distances.at(to)) << "trial " << trial;
    EXPECT_EQ(path.poses.front(), from);
    EXPECT_EQ(path.poses.back(), to);
    expect_feasible(space, path.poses);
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

TEST(ReservationTable, OwnersPermanentReservationsAndRelease) {
  ReservationTable t;
  EXPECT_TRUE(t.reserve({0, 0, 1}, 4, 1));
  EXPECT_FALSE(t.reserve({0, 0, 1}, 4, 2));
  EXPECT_TRUE(t.reserve({0, 0, 1}, 4, 1));  // the same owner again
  EXPECT_TRUE(t.is_free({0, 0, 1}, 5, 2));
  EXPECT_FALSE(t.is_free_from({0, 0, 1}, 2, 2));
  EXPECT_TRUE(t.is_free_from({0, 0, 1}, 5, 2));
  EXPECT_TRUE(t.reserve_from({3, 3, 1}, 10, kStructureOwner));
  EXPECT_TRUE(t.is_free({3, 3, 1}, 9, 2));
  EXPECT_FALSE(t.is_free({3, 3, 1}, 1000, 2));
  EXPECT_FALSE(t.reserve({3, 3, 1}, 12, 2));
  t.release_from(1, 0);
  EXPECT_TRUE(t.is_free({0, 0, 1}, 4, 2));
}

}  // namespace
}  // namespace voxplan::planning
