#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <random>
#include <unordered_map>

#include "support/configurations.hpp"
#include "voxplan/planning/model/pose_graph.hpp"

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;
namespace {

using geometry::Configuration;

Scenario site(const std::vector<Cell>& target) { return make_scenario("t", Configuration(target)); }

const SolleModel kModel;
constexpr Direction kUp = Direction::plus_z;

bool has_adjacency(const Structure& s, const Face& f, const Face& g, Adjacency kind) {
  for (const auto& [h, k] : adjacent_footholds(s, f, kModel)) {
    if (h == g && k == kind) return true;
  }
  return false;
}

TEST(PoseGraph, FlatConvexAndConcaveStances) {
  Structure s(site({{0, 0, 1}}));
  s.place({0, 0, 1});
  const Face base_top{{1, 0, 0}, kUp}, next_base_top{{2, 0, 0}, kUp};
  const Face voxel_top{{0, 0, 1}, kUp}, voxel_side{{0, 0, 1}, Direction::plus_x};
  EXPECT_TRUE(has_adjacency(s, base_top, next_base_top, Adjacency::flat));
  EXPECT_TRUE(has_adjacency(s, voxel_top, voxel_side, Adjacency::convex));
  EXPECT_TRUE(has_adjacency(s, base_top, voxel_side, Adjacency::concave));
  EXPECT_TRUE(has_adjacency(s, voxel_side, base_top, Adjacency::concave));  // symmetric
  // A concave stance occupies one cell: both feet face (1, 0, 1).
  EXPECT_EQ(stance_cells(Stance::of(base_top, voxel_side)), (std::vector<Cell>{{1, 0, 1}}));
  EXPECT_EQ(stance_cells(Stance::of(voxel_top, voxel_side)).size(), 2u);
  // The base under the voxel is covered: no foothold there.
  EXPECT_FALSE(s.is_foothold({{0, 0, 0}, kUp}));
  EXPECT_FALSE(s.is_foothold({{0, 0, 1}, Direction::minus_z}));    // it faces the base
  EXPECT_FALSE(is_stance(s, base_top, {{3, 0, 0}, kUp}, kModel));  // not adjacent
}

TEST(PoseGraph, UndersideOfAnOverhangHasFootholds) {
  // A post carrying a beam at z = 3: the beam's underside faces z = 2, which is empty.
  Structure s(site({{0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {1, 0, 3}, {2, 0, 3}}));
  for (const Cell& c : std::vector<Cell>{{0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {1, 0, 3}, {2, 0, 3}})
    s.place(c);
  const Face under1{{1, 0, 3}, Direction::minus_z}, under2{{2, 0, 3}, Direction::minus_z};
  EXPECT_TRUE(s.is_foothold(under1));
  EXPECT_TRUE(is_stance(s, under1, under2, kModel));
  // Around the post's corner, the underside meets the post's side concavely.
  EXPECT_TRUE(has_adjacency(s, under1, {{0, 0, 2}, Direction::plus_x}, Adjacency::concave));
}

// Fewest moves from `from` to any stance satisfying `goal`, by BFS over the implicit graph.
template <class Goal>
int bfs_moves(const Structure& s, const Stance& from, Goal goal) {
  std::unordered_map<Stance, int, StanceHash> distance{{from, 0}};
  std::deque<Stance> queue{from};
  while (!queue.empty()) {
    const Stance v = queue.front();
    queue.pop_front();
    if (goal(v)) return distance[v];
    for (const Stance& w : stance_moves(s, v, kModel)) {
      if (distance.emplace(w, distance[v] + 1).second) queue.push_back(w);
    }
  }
  return -1;
}

TEST(PoseGraph, ASolleClimbsASixHighBlock) {
  const auto block = testing::box(0, 0, 1, 6, 6, 6);
  Structure s(site(block));
  for (const Cell& c : block) s.place(c);
  const Stance start = Stance::of({{-2, 0, 0}, kUp}, {{-3, 0, 0}, kUp});
  const int moves =
      bfs_moves(s, start, [](const Stance& v) { return v.a.cell.z == 6 && v.b.cell.z == 6; });
  EXPECT_GT(moves, 6);  // it has to walk up the side face by face
  EXPECT_LT(moves, 30);
  // Without concave transitions it cannot step from the base onto the wall.
  SolleModel no_concave;
  no_concave.concave = false;
  bool reached = false;
  std::unordered_map<Stance, int, StanceHash> seen{{start, 0}};
  std::deque<Stance> queue{start};
  while (!queue.empty() && !reached) {
    const Stance v = queue.front();
    queue.pop_front();
    reached = v.a.cell.z == 6;
    for (const Stance& w : stance_moves(s, v, no_concave)) {
      if (seen.emplace(w, 0).second) queue.push_back(w);
    }
  }
  EXPECT_FALSE(reached);
}

// Random grounded cells, and the same cells in a random order to place them in.
struct RandomTarget {
  std::vector<Cell> cells;
  std::vector<Cell> order;
};
RandomTarget random_target(std::mt19937_64& rng, std::size_t count, int height) {
  RandomTarget target{testing::random_grounded_cells(rng, count, height), {}};
  target.order = target.cells;
  std::shuffle(target.order.begin(), target.order.end(), rng);
  return target;
}

// Every face of the structure's box and of the cells around it.
std::vector<Face> faces_around(const Structure& s) {
  std::vector<Face> faces;
  const auto [lo, hi] = s.bounds();
  for (std::int32_t z = lo.z - 1; z <= hi.z + 1; ++z)
    for (std::int32_t y = lo.y - 1; y <= hi.y + 1; ++y)
      for (std::int32_t x = lo.x - 1; x <= hi.x + 1; ++x)
        for (const Direction d : geometry::kDirections) faces.push_back({{x, y, z}, d});
  return faces;
}

TEST(PoseGraph, IncrementalUpdateEqualsRebuild) {
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 20; ++trial) {
    // Any order: footholds depend on occupancy only.
    const auto [cells, order] = random_target(rng, 60, 6);
    Structure s(site(cells));
    for (const Cell& c : order) {
      s.place(c);
      ASSERT_EQ(s.footholds(), s.footholds_from_scratch()) << "trial " << trial;
    }
    // is_foothold (a bit per face, kept by place) says what the foothold set says, on every face
    // of the box and around it.
    for (const Face& f : faces_around(s))
      ASSERT_EQ(s.is_foothold(f), s.footholds().count(f) == 1)
          << "trial " << trial << ", face " << geometry::to_string(f.cell) << " "
          << static_cast<int>(f.normal);
    // Every stance's feet are footholds, and every move leads to a stance.
    for (const Stance& v : all_stances(s, kModel)) {
      ASSERT_TRUE(is_stance(s, v.a, v.b, kModel));
      for (const Stance& w : stance_moves(s, v, kModel))
        ASSERT_TRUE(is_stance(s, w.a, w.b, kModel));
    }
  }
}

// The footholds edge-adjacent to f as the robot model defines them (docs/robot-model.md): for each
// d perpendicular to f's normal n, (c + d, n) flat, (c, d) convex, (c + n + d, -d) concave.
std::vector<std::pair<Face, Adjacency>> adjacent_by_definition(const Structure& s, const Face& f) {
  std::vector<std::pair<Face, Adjacency>> out;
  for (const Direction d : geometry::kDirections) {
    if (geometry::axis_of(d) == geometry::axis_of(f.normal)) continue;
    const Face flat{f.cell + geometry::offset(d), f.normal};
    const Face convex{f.cell, d};
    const Face concave{f.cell + geometry::offset(f.normal) + geometry::offset(d),
                       geometry::opposite(d)};
    if (s.is_foothold(flat)) out.emplace_back(flat, Adjacency::flat);
    if (s.is_foothold(convex)) out.emplace_back(convex, Adjacency::convex);
    if (s.is_foothold(concave)) out.emplace_back(concave, Adjacency::concave);
  }
  return out;
}

// The adjacency masks place keeps (and the constructor builds from the footholds) give the
// footholds the definition gives, in its order, on every face of the box and around it, after
// every placement.
TEST(PoseGraph, AdjacentFootholdsFollowThePlacements) {
  std::mt19937_64 rng(43);
  for (int trial = 0; trial < 8; ++trial) {
    const auto [cells, order] = random_target(rng, 40, 5);
    Structure s(site(cells));
    for (std::size_t placed = 0; placed <= order.size(); ++placed) {
      if (placed > 0) s.place(order[placed - 1]);
      for (const Face& f : faces_around(s)) {
        std::vector<std::pair<Face, Adjacency>> seen;
        for_each_adjacent_foothold(s, f, kModel,
                                   [&](const Face& g, Adjacency k) { seen.emplace_back(g, k); });
        ASSERT_EQ(seen, adjacent_by_definition(s, f))
            << "trial " << trial << " after " << placed << " placements, face "
            << geometry::to_string(f.cell) << " " << static_cast<int>(f.normal);
      }
    }
  }
}

TEST(PoseGraph, CrawlersMoveThroughOccupiedCells) {
  Structure s(site({{0, 0, 1}, {0, 0, 2}}));
  s.place({0, 0, 1});
  const auto from_voxel = crawler_moves(s, {0, 0, 1});
  EXPECT_EQ(from_voxel,
            (std::vector<Cell>{{0, 0, 0}}));  // down into the base; (0,0,2) is not built yet
  s.place({0, 0, 2});
  EXPECT_EQ(crawler_moves(s, {0, 0, 1}).size(), 2u);
  EXPECT_EQ(crawler_moves(s, {1, 1, 0}).size(), 4u);  // through the base
  EXPECT_THROW(s.place({0, 0, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace voxplan::planning
