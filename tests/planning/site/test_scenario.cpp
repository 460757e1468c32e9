#include <gtest/gtest.h>

#include <set>

#include "support/configurations.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::planning {
namespace {

using geometry::Configuration;

TEST(Scenario, DefaultsGrowTheFootprintAndPutTheDepotOnTheRim) {
  const Scenario s = make_scenario("s", Configuration({{0, 0, 1}, {5, 2, 1}, {5, 2, 2}}));
  EXPECT_EQ(s.base.min, (BaseCell{-kDefaultBaseMargin, -kDefaultBaseMargin}));
  EXPECT_EQ(s.base.max, (BaseCell{5 + kDefaultBaseMargin, 2 + kDefaultBaseMargin}));
  EXPECT_EQ(s.depots.front(), (BaseCell{-kDefaultBaseMargin, 1}));
  EXPECT_TRUE(s.endpoints.empty());
  EXPECT_EQ(default_depot({{0, -3}, {4, 0}}), (BaseCell{0, -2}));  // floor of -1.5
}

TEST(Scenario, RejectsInconsistentSites) {
  const Configuration c({{0, 0, 1}, {1, 0, 1}});
  EXPECT_THROW(make_scenario("s", c, BaseRectangle{{1, 0}, {0, 0}}), InvalidScenario);
  EXPECT_THROW(make_scenario("s", c, BaseRectangle{{1, 0}, {3, 3}}),
               InvalidScenario);  // (0,0,1) off the base
  EXPECT_THROW(make_scenario("s", c, std::nullopt, {{0, 0}}),
               InvalidScenario);  // depot covered
  EXPECT_THROW(make_scenario("s", c, std::nullopt, {{99, 0}}),
               InvalidScenario);  // depot off the base
  EXPECT_THROW(make_scenario("s", c, std::nullopt, {{3, 3}}, {{2, 2}, {2, 2}}), InvalidScenario);
  EXPECT_THROW(make_scenario("s", c, std::nullopt, {{3, 3}}, {{3, 3}}), InvalidScenario);
  EXPECT_NO_THROW(make_scenario("s", c, std::nullopt, {{3, 3}}, {{2, 2}, {-1, -1}}));
  // The largest base (2048 x 2048) is accepted, one column more is refused before anything is
  // allocated for it (a base of 2·10^6 x 2·10^6 cells from a file ran out of memory).
  EXPECT_NO_THROW(make_scenario("s", c, BaseRectangle{{-1024, -1024}, {1023, 1023}}));
  EXPECT_THROW(make_scenario("s", c, BaseRectangle{{-1024, -1024}, {1024, 1023}}), InvalidScenario);
  EXPECT_THROW(make_scenario("s", c, BaseRectangle{{-1000000, -1000000}, {1000000, 1000000}}),
               InvalidScenario);
}

// Several default depots stand near the target, one free cell off its bounding box, one per side
// (four) or on opposite sides (two), however far the base reaches; one is the paper's, on the rim.
TEST(Scenario, DefaultDepotsSpreadAroundTheTargetOneFreeCellOffIt) {
  const Configuration block(testing::box(0, 0, 1, 6, 6, 2));  // x, y in [0, 5]
  for (const BaseRectangle base :
       {BaseRectangle{{-4, -4}, {9, 9}}, BaseRectangle{{-20, -20}, {25, 25}}}) {
    EXPECT_EQ(default_depots(base, block, 1), (std::vector<BaseCell>{default_depot(base)}));
    const auto two = default_depots(base, block, 2);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0], (BaseCell{-2, 2}));  // on the default depot's side of the target
    EXPECT_EQ(two[1].x, 7);                // across it
    const auto four = default_depots(base, block, 4);
    ASSERT_EQ(four.size(), 4u);
    std::set<std::pair<int, int>> sides;
    for (const BaseCell& d : four) {
      EXPECT_TRUE(d.x == -2 || d.x == 7 || d.y == -2 || d.y == 7) << d.x << ", " << d.y;
      EXPECT_FALSE(d.x >= 0 && d.x <= 5 && d.y >= 0 && d.y <= 5) << "under the target";
      sides.insert({d.x, d.y});
    }
    EXPECT_EQ(sides.size(), 4u);
  }
  // A base too tight for that ring: the depots stand one cell inside its rim.
  const BaseRectangle tight{{-2, -2}, {7, 7}};
  for (const BaseCell& d : default_depots(tight, block, 4))
    EXPECT_TRUE(d.x == -1 || d.x == 6 || d.y == -1 || d.y == 6) << d.x << ", " << d.y;
  EXPECT_THROW(default_depots({{0, 0}, {1, 0}}, Configuration{}, 5), InvalidScenario);
}

TEST(Scenario, DepotsAreListedOnceOffTheEndpointsAndDefaultsOnlyReplaceDefaults) {
  const Configuration c({{0, 0, 1}, {1, 0, 1}});
  EXPECT_THROW(make_scenario("s", c, std::nullopt, {{3, 3}, {3, 3}}), InvalidScenario);
  EXPECT_THROW(make_scenario("s", c, std::nullopt, {{3, 3}, {-2, 0}}, {{-2, 0}}), InvalidScenario);
  const Scenario listed = make_scenario("s", c, std::nullopt, {{3, 3}, {-2, 0}});
  EXPECT_TRUE(listed.depots_given);
  EXPECT_THROW(with_default_depots(listed, 2), InvalidScenario);
  const Scenario defaulted = with_default_depots(make_scenario("s", c), 3);
  EXPECT_EQ(defaulted.depots.size(), 3u);
  EXPECT_FALSE(defaulted.depots_given);
}

}  // namespace
}  // namespace voxplan::planning
