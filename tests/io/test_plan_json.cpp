// Plan JSON: a plan written and read back is the same plan, and the verifier still accepts it;
// malformed plan files are refused with the JSON path of the problem.
#include <gtest/gtest.h>

#include <sstream>

#include "support/configurations.hpp"
#include "voxplan/io/format_error.hpp"
#include "voxplan/io/plan_json.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/deliveries/deliveries.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace voxplan::io {
namespace {

using planning::Plan;

void expect_same(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.makespan, b.makespan);
  EXPECT_EQ(a.base.min, b.base.min);
  EXPECT_EQ(a.base.max, b.base.max);
  EXPECT_EQ(a.depots, b.depots);
  EXPECT_EQ(a.prebuilt, b.prebuilt);
  EXPECT_EQ(a.timings.load, b.timings.load);
  EXPECT_EQ(a.timings.handoff, b.timings.handoff);
  EXPECT_EQ(a.timings.bolt, b.timings.bolt);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t r = 0; r < a.robots.size(); ++r) {
    EXPECT_EQ(a.robots[r].id, b.robots[r].id);
    EXPECT_EQ(a.robots[r].kind, b.robots[r].kind);
    EXPECT_EQ(a.robots[r].role, b.robots[r].role);
    EXPECT_EQ(a.robots[r].team, b.robots[r].team);
    EXPECT_EQ(a.robots[r].stances, b.robots[r].stances);
    EXPECT_EQ(a.robots[r].cells, b.robots[r].cells);
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t e = 0; e < a.events.size(); ++e) {
    EXPECT_EQ(a.events[e].t, b.events[e].t);
    EXPECT_EQ(a.events[e].type, b.events[e].type);
    EXPECT_EQ(a.events[e].robot, b.events[e].robot);
    EXPECT_EQ(a.events[e].team, b.events[e].team);
    EXPECT_EQ(a.events[e].cell, b.events[e].cell);
  }
}

Plan round_trip(const Plan& plan) {
  std::ostringstream out;
  write_plan_json(out, plan);
  return parse_plan(out.str(), "plan.json");
}

TEST(PlanJson, AConstructionPlanRoundTrips) {
  planning::ConstructionOptions options;
  options.teams = 2;
  const auto scenario = planning::make_scenario(
      "block", geometry::Configuration(voxplan::testing::box(0, 0, 1, 3, 3, 2)));
  const auto built = planning::plan_construction(scenario, options);
  const Plan read = round_trip(built.plan);
  expect_same(built.plan, read);
  EXPECT_TRUE(planning::verify_plan(built.site, read));
}

TEST(PlanJson, ADeliveryPlanRoundTrips) {
  const auto scenario = planning::make_scenario(
      "block", geometry::Configuration(voxplan::testing::box(0, 0, 1, 3, 3, 3)));
  const Plan plan = planning::plan_deliveries(scenario, {3, 2, 5, {}, {}});
  const Plan read = round_trip(plan);
  expect_same(plan, read);
  EXPECT_TRUE(planning::verify_plan(scenario, read,
                                    planning::PlanExpectations{{}, planning::PlanMode::deliveries}));
}

TEST(PlanJson, MalformedPlansNameTheProblem) {
  auto problem = [](const std::string& text) {
    try {
      parse_plan(text, "p.json");
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(problem("{").find("malformed JSON"), std::string::npos);
  EXPECT_NE(problem(R"({"makespan": 1})").find("missing \"base\""), std::string::npos);
  EXPECT_NE(problem(R"({"makespan": 1.5, "base": {"min": [0, 0], "max": [1, 1]}})")
                .find("not an integer"),
            std::string::npos);
}

}  // namespace
}  // namespace voxplan::io
