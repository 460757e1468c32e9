#include <gtest/gtest.h>

#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::planning {
namespace {

using geometry::Configuration;

TEST(Scenario, DefaultsGrowTheFootprintAndPutTheDepotOnTheRim) {
  const Scenario s = make_scenario("s", Configuration({{0, 0, 1}, {5, 2, 1}, {5, 2, 2}}));
  EXPECT_EQ(s.base.min, (BaseCell{-kDefaultBaseMargin, -kDefaultBaseMargin}));
  EXPECT_EQ(s.base.max, (BaseCell{5 + kDefaultBaseMargin, 2 + kDefaultBaseMargin}));
  EXPECT_EQ(s.depot, (BaseCell{-kDefaultBaseMargin, 1}));
  EXPECT_TRUE(s.endpoints.empty());
  EXPECT_EQ(default_depot({{0, -3}, {4, 0}}), (BaseCell{0, -2}));  // floor of -1.5
}

TEST(Scenario, RejectsInconsistentSites) {
  const Configuration c({{0, 0, 1}, {1, 0, 1}});
  EXPECT_THROW(make_scenario("s", c, BaseRectangle{{1, 0}, {0, 0}}), InvalidScenario);
  EXPECT_THROW(make_scenario("s", c, BaseRectangle{{1, 0}, {3, 3}}),
               InvalidScenario);  // (0,0,1) off the base
  EXPECT_THROW(make_scenario("s", c, std::nullopt, BaseCell{0, 0}),
               InvalidScenario);  // depot covered
  EXPECT_THROW(make_scenario("s", c, std::nullopt, BaseCell{99, 0}),
               InvalidScenario);  // depot off the base
  EXPECT_THROW(make_scenario("s", c, std::nullopt, BaseCell{3, 3}, {{2, 2}, {2, 2}}),
               InvalidScenario);
  EXPECT_THROW(make_scenario("s", c, std::nullopt, BaseCell{3, 3}, {{3, 3}}), InvalidScenario);
  EXPECT_NO_THROW(make_scenario("s", c, std::nullopt, BaseCell{3, 3}, {{2, 2}, {-1, -1}}));
}

}  // namespace
}  // namespace voxplan::planning
