// Plan JSON: a plan written and read back is the same plan, and the verifier still accepts it;
// malformed plan files are refused with the JSON path of the problem.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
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

Plan two_team_plan() {
  planning::ConstructionOptions options;
  options.teams = 2;
  const auto scenario = planning::make_scenario(
      "block", geometry::Configuration(voxplan::testing::box(0, 0, 1, 3, 3, 2)));
  return planning::plan_construction(scenario, options).plan;
}

std::string text_of(const Plan& plan) {
  std::ostringstream out;
  write_plan_json(out, plan);
  return out.str();
}

// `j` with the members of every object in reverse order: the reader must not depend on the order
// the writer uses (a robot's "kind" then comes after its "poses", "robots" after "events").
nlohmann::ordered_json reversed(const nlohmann::json& j) {
  if (j.is_object()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    std::vector<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
    for (auto k = keys.rbegin(); k != keys.rend(); ++k) out[*k] = reversed(j.at(*k));
    return out;
  }
  if (j.is_array()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const auto& e : j) out.push_back(reversed(e));
    return out;
  }
  return nlohmann::ordered_json::parse(j.dump());
}

std::string problem_of(const std::string& text) {
  try {
    parse_plan(text, "p.json");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PlanJson, TheReaderTakesMembersInAnyOrderAndFromAFile) {
  const Plan plan = two_team_plan();
  const std::string text = text_of(plan);
  const std::string backwards = reversed(nlohmann::json::parse(text)).dump(1);
  ASSERT_LT(backwards.find("\"poses\""), backwards.find("\"kind\""));
  expect_same(plan, parse_plan(backwards, "backwards.json"));

  const std::string path = ::testing::TempDir() + "voxplan_plan_reader.json";
  std::ofstream(path, std::ios::binary) << backwards;
  expect_same(plan, read_plan(path));
  std::remove(path.c_str());
  try {
    read_plan(path);
    ADD_FAILURE() << "a missing file was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open file"), std::string::npos) << e.what();
  }
}

// The reader converts robots, poses and events as it reads them; its messages still name the JSON
// path of the problem, in the writer's member order and in the reverse one.
TEST(PlanJson, StreamedRobotsPosesAndEventsNameTheirPath) {
  const nlohmann::json good = nlohmann::json::parse(text_of(two_team_plan()));
  ASSERT_GE(good["robots"].size(), 2u);
  ASSERT_GE(good["robots"][1]["poses"].size(), 3u);
  ASSERT_GE(good["events"].size(), 4u);
  auto both_orders = [&](const nlohmann::json& doc, const std::string& expected) {
    for (const std::string& text : {doc.dump(), reversed(doc).dump()}) {
      const std::string message = problem_of(text);
      EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
  };
  nlohmann::json doc = good;
  doc["robots"][1]["poses"][2]["feet"].erase(1);
  both_orders(doc, "robots[1].poses[2].feet must hold two feet");
  doc = good;
  doc["robots"][1]["poses"][2] = 7;
  both_orders(doc, "robots[1].poses[2] is not an object");
  doc = good;
  doc["robots"][1]["kind"] = "rover";
  both_orders(doc, "robots[1].kind is neither");
  doc = good;
  doc["robots"][0] = nlohmann::json::array();
  both_orders(doc, "robots[0] is not an object");
  doc = good;
  doc["robots"] = nlohmann::json::object();
  both_orders(doc, "\"robots\" is not an array");
  doc = good;
  doc["events"][3]["type"] = "teleport";
  both_orders(doc, "events[3].type is not load");
  doc = good;
  doc["events"][2].erase("t");
  both_orders(doc, "missing \"t\" in events[2]");
  doc = good;
  doc.erase("events");
  both_orders(doc, "missing \"events\" in the plan");

  // A member given twice counts once, the last, as in a JSON tree; a robot whose "kind" changes
  // after its poses were read is refused.
  std::string twice = text_of(two_team_plan());
  const std::size_t first_kind = twice.find("\"kind\":\"soll-e\"");
  ASSERT_NE(first_kind, std::string::npos);
  const std::size_t after_poses = twice.find("],\"role\"", first_kind);
  twice.insert(after_poses + 1, ",\"kind\":\"mmic-i\"");
  EXPECT_NE(problem_of(twice).find("robots[0].kind is given twice"), std::string::npos)
      << problem_of(twice);
}

TEST(PlanJson, ADeliveryPlanRoundTrips) {
  const auto scenario = planning::make_scenario(
      "block", geometry::Configuration(voxplan::testing::box(0, 0, 1, 3, 3, 3)));
  const Plan plan = planning::plan_deliveries(scenario, {3, 2, 5, {}, {}});
  const Plan read = round_trip(plan);
  expect_same(plan, read);
  EXPECT_TRUE(planning::verify_plan(
      scenario, read, planning::PlanExpectations{{}, planning::PlanMode::deliveries}));
}

// Poses as runs: the same plan read back, in fewer bytes, from a file holding one pose per change
// ("pose_runs" in place of "poses"); the reader takes runs in any member order, and refuses runs
// that do not start at 0, go back, or outlast the makespan.
TEST(PlanJson, PosesWrittenAsRunsReadBackAsTheSamePlan) {
  const Plan plan = two_team_plan();
  std::ostringstream steps, runs;
  write_plan_json(steps, plan, PoseEncoding::every_step);
  write_plan_json(runs, plan, PoseEncoding::runs);
  EXPECT_EQ(steps.str(), text_of(plan)) << "a small plan is written a pose per step by default";
  const Plan read = parse_plan(runs.str(), "runs.json");
  expect_same(plan, read);
  const nlohmann::json doc = nlohmann::json::parse(runs.str());
  std::size_t changes = 0;
  for (const auto& r : plan.robots)
    changes +=
        r.kind == planning::RobotKind::soll_e ? r.stances.runs().size() : r.cells.runs().size();
  std::size_t written = 0;
  for (const auto& r : doc["robots"]) {
    EXPECT_FALSE(r.contains("poses"));
    written += r["pose_runs"].size();
  }
  EXPECT_EQ(written, changes);
  EXPECT_LT(written, plan.robots.size() * static_cast<std::size_t>(plan.makespan + 1) / 2);
  EXPECT_LT(runs.str().size(), steps.str().size());
  expect_same(plan, parse_plan(reversed(doc).dump(), "reversed.json"));

  auto with = [&](auto edit) {
    nlohmann::json broken = doc;
    edit(broken["robots"][1]["pose_runs"]);
    return problem_of(broken.dump());
  };
  EXPECT_NE(with([](auto& r) { r[0]["t"] = 1; }).find("robots[1].pose_runs[0].t must be 0"),
            std::string::npos);
  EXPECT_NE(with([](auto& r) {
              r[2]["t"] = r[1]["t"];
            }).find("robots[1].pose_runs[2].t is not after the run before it"),
            std::string::npos);
  EXPECT_NE(with([&](auto& r) {
              r.back()["t"] = plan.makespan + 1;
            }).find("robots[1].pose_runs has a run after the makespan"),
            std::string::npos);
  EXPECT_NE(with([](auto& r) { r[1].erase("t"); }).find("robots[1].pose_runs[1]"),
            std::string::npos);
  EXPECT_NE(with([](auto& r) {
              r.back()["t"] = std::numeric_limits<std::int64_t>::max();
            }).find("past every makespan"),
            std::string::npos);
  // A makespan that is no step count is read as it is, for the verifier to refuse.
  for (const std::int64_t makespan : {std::int64_t{-1}, std::numeric_limits<std::int64_t>::max()}) {
    nlohmann::json odd = doc;
    odd["makespan"] = makespan;
    const Plan read_odd = parse_plan(odd.dump(), "odd.json");
    EXPECT_EQ(read_odd.robots[0].stances.size(), plan.robots[0].stances.runs().back().from + 1);
    EXPECT_EQ(planning::verify_plan(
                  planning::make_scenario(
                      "block", geometry::Configuration(voxplan::testing::box(0, 0, 1, 3, 3, 2))),
                  read_odd)
                  .fault,
              planning::PlanFault::malformed);
  }
  nlohmann::json both = doc;
  both["robots"][0]["poses"] = both["robots"][0]["pose_runs"];
  EXPECT_NE(problem_of(both.dump()).find("robots[0] has both \"poses\" and \"pose_runs\""),
            std::string::npos);
  // The automatic choice: runs only for plans past kPoseStepsWrittenEveryStep robot steps.
  EXPECT_EQ(resolve(PoseEncoding::automatic, plan), PoseEncoding::every_step);
  Plan long_plan = plan;
  long_plan.makespan = static_cast<std::int64_t>(kPoseStepsWrittenEveryStep / plan.robots.size());
  EXPECT_EQ(resolve(PoseEncoding::automatic, long_plan), PoseEncoding::runs);
  EXPECT_EQ(resolve(PoseEncoding::every_step, long_plan), PoseEncoding::every_step);
  for (const PoseEncoding e : kPoseEncodings) EXPECT_EQ(pose_encoding_named(to_string(e)), e);
  EXPECT_EQ(pose_encoding_named("every"), std::nullopt);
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
