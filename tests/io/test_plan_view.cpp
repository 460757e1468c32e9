// The plan view: decoded independently here (runs expanded step by step), it gives back every
// robot's pose at every step, each voxel's place step and team, and G_C's nodes; it is far smaller
// than the plan JSON; the HTML page holds it where the viewer's marker was, unable to end its
// <script> element early.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/configurations.hpp"
#include "voxplan/io/format_error.hpp"
#include "voxplan/io/plan_json.hpp"
#include "voxplan/io/plan_view.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/deliveries/deliveries.hpp"

namespace voxplan::io {
namespace {

using nlohmann::json;

struct Built {
  planning::ConstructionResult result;
  graphs::BuildOrder order;
};

const Built& four_team_block() {
  static const Built built = [] {
    planning::ConstructionOptions options;
    options.teams = 4;
    options.seed = 3;
    const auto scenario = planning::make_scenario(
        "block", geometry::Configuration(voxplan::testing::box(0, 0, 1, 4, 4, 3)));
    auto result = planning::plan_construction(scenario, options);
    graphs::BuildOrder order = *result.build_order;
    return Built{std::move(result), std::move(order)};
  }();
  return built;
}

json view_of(const Built& b, const PlanViewFigures& figures = {}) {
  std::ostringstream out;
  write_plan_view_json(out, b.result.site, b.result.plan, &b.order, figures);
  return json::parse(out.str());
}

TEST(PlanView, RunsExpandToEveryPoseOfEveryRobot) {
  const Built& b = four_team_block();
  const json view = view_of(b);
  EXPECT_EQ(view["format"], "voxplan-plan-view");
  EXPECT_EQ(view["version"], 1);
  EXPECT_EQ(view["makespan"], b.result.plan.makespan);
  const json& directions = view["directions"];
  auto face = [&](const json& runs, std::size_t at) {
    const int d = runs[at + 3].get<int>();
    const geometry::Cell n{directions[d][0].get<int>(), directions[d][1].get<int>(),
                           directions[d][2].get<int>()};
    geometry::Direction direction = geometry::Direction::plus_z;
    for (const geometry::Direction candidate : geometry::kDirections)
      if (geometry::offset(candidate) == n) direction = candidate;
    return geometry::Face{{runs[at].get<int>(), runs[at + 1].get<int>(), runs[at + 2].get<int>()},
                          direction};
  };
  ASSERT_EQ(view["robots"].size(), b.result.plan.robots.size());
  std::size_t runs_written = 0, steps = 0;
  for (std::size_t i = 0; i < b.result.plan.robots.size(); ++i) {
    const planning::RobotTrajectory& robot = b.result.plan.robots[i];
    const json& r = view["robots"][i];
    EXPECT_EQ(r["id"], robot.id);
    EXPECT_EQ(r["kind"], std::string(planning::to_string(robot.kind)));
    const json& runs = r["poses"];
    const std::size_t stride = robot.kind == planning::RobotKind::soll_e ? 9 : 4;
    ASSERT_EQ(runs.size() % stride, 0u);
    runs_written += runs.size() / stride;
    steps += robot.steps();
    std::size_t k = 0;  // the run holding step t
    for (std::size_t t = 0; t < robot.steps(); ++t) {
      while (k + stride < runs.size() && runs[k + stride].get<std::size_t>() <= t) k += stride;
      ASSERT_LE(runs[k].get<std::size_t>(), t);
      if (robot.kind == planning::RobotKind::soll_e) {
        EXPECT_EQ(face(runs, k + 1), robot.stances[t].a) << "robot " << i << " step " << t;
        EXPECT_EQ(face(runs, k + 5), robot.stances[t].b) << "robot " << i << " step " << t;
      } else {
        const geometry::Cell c{runs[k + 1].get<int>(), runs[k + 2].get<int>(),
                               runs[k + 3].get<int>()};
        EXPECT_EQ(c, robot.cells[t]) << "robot " << i << " step " << t;
      }
    }
  }
  // Runs, not steps: robots stand still much of the time.
  EXPECT_LT(runs_written * 2, steps);
}

TEST(PlanView, VoxelsCarryTheirPlaceStepTeamAndNode) {
  const Built& b = four_team_block();
  const json view = view_of(b);
  std::map<std::array<int, 3>, std::pair<std::int64_t, int>> placed;
  for (const planning::PlanEvent& e : b.result.plan.events)
    if (e.type == planning::PlanEvent::place)
      placed[{e.cell->x, e.cell->y, e.cell->z}] = {e.t, *e.team};
  const json& v = view["voxels"];
  const std::size_t n = b.result.site.target.size();
  ASSERT_EQ(v["cells"].size(), 3 * n);
  ASSERT_EQ(v["placed_at"].size(), n);
  std::int64_t previous = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<int, 3> cell{v["cells"][3 * i].get<int>(), v["cells"][3 * i + 1].get<int>(),
                                  v["cells"][3 * i + 2].get<int>()};
    ASSERT_TRUE(placed.count(cell));
    EXPECT_EQ(v["placed_at"][i], placed[cell].first);
    EXPECT_EQ(v["team"][i], placed[cell].second);
    EXPECT_GE(v["placed_at"][i].get<std::int64_t>(), previous) << "sorted by place step";
    previous = v["placed_at"][i].get<std::int64_t>();
    const geometry::VoxelId id = b.result.site.target.find({cell[0], cell[1], cell[2]});
    const std::size_t node = v["node"][i].get<std::size_t>();
    const auto& voxels = b.order.graph[node].voxels;
    EXPECT_NE(std::find(voxels.begin(), voxels.end(), id), voxels.end()) << "voxel " << i;
    EXPECT_EQ(v["level"][i], b.order.graph[node].level);
  }
  EXPECT_EQ(view["figures"]["build_time"], b.result.build_time);
  EXPECT_TRUE(view["figures"]["baseline"].is_null());
}

TEST(PlanView, CarryingSpansTheTripsOfCargoAndCrane) {
  const Built& b = four_team_block();
  const json view = view_of(b);
  std::size_t cargo_trips = 0, crane_holds = 0;
  for (std::size_t i = 0; i < b.result.plan.robots.size(); ++i) {
    const json& carrying = view["robots"][i]["carrying"];
    ASSERT_EQ(carrying.size() % 2, 0u);
    for (std::size_t k = 0; k + 1 < carrying.size(); k += 2)
      EXPECT_LT(carrying[k].get<std::int64_t>(), carrying[k + 1].get<std::int64_t>());
    const auto role = b.result.plan.robots[i].role;
    if (role == planning::Role::cargo) cargo_trips += carrying.size() / 2;
    if (role == planning::Role::crane) crane_holds += carrying.size() / 2;
    if (role == planning::Role::bolter) {
      EXPECT_TRUE(carrying.empty());
    }
  }
  EXPECT_EQ(cargo_trips, b.result.site.target.size());
  EXPECT_EQ(crane_holds, b.result.site.target.size());
}

TEST(PlanView, IsSmallerThanThePlanJson) {
  const Built& b = four_team_block();
  std::ostringstream view, plan;
  write_plan_view_json(view, b.result.site, b.result.plan, &b.order, {});
  write_plan_json(plan, b.result.plan);
  EXPECT_LT(view.str().size() * 5, plan.str().size())
      << view.str().size() << " vs " << plan.str().size();
}

TEST(PlanView, FiguresAreWrittenWhenGiven) {
  const Built& b = four_team_block();
  const json view = view_of(b, {123.5, b.result.bounds, "paper"});
  EXPECT_DOUBLE_EQ(view["figures"]["baseline"].get<double>(), 123.5);
  EXPECT_EQ(view["figures"]["lower_bound"], b.result.bounds.lower());
  EXPECT_EQ(view["figures"]["order"], "paper");
  for (const char* role : {"cargo", "crane", "bolter"}) {
    const double busy = view["figures"]["roles"][role]["busy"].get<double>();
    EXPECT_GT(busy, 0.0) << role;
    EXPECT_LE(busy, 1.0) << role;
  }
}

TEST(PlanView, TheHtmlPageHoldsTheViewWhereTheMarkerWas) {
  Built b = four_team_block();
  b.result.site.name = "evil</script><script>alert(1)</script>";
  const std::string page = std::string("<html><script type=\"application/json\">") +
                           std::string(kViewerDataMarker) + "</script><script>viewer()</script>";
  std::ostringstream out;
  write_plan_view_html(out, page, "viewer.html", b.result.site, b.result.plan, &b.order, {});
  const std::string html = out.str();
  const std::size_t begin = html.find("application/json\">") + 18;
  const std::size_t end = html.find("</script>", begin);
  ASSERT_NE(end, std::string::npos);
  const json view = json::parse(html.substr(begin, end - begin));  // the name did not end it
  EXPECT_EQ(view["scenario"], "evil</script><script>alert(1)</script>");
  EXPECT_NE(html.find("<script>viewer()</script>"), std::string::npos);
  EXPECT_THROW(write_plan_view_html(out, "<html>no marker</html>", "viewer.html", b.result.site,
                                    b.result.plan, &b.order, {}),
               FormatError);
}

}  // namespace
}  // namespace voxplan::io

namespace voxplan::io {
namespace {

TEST(PlanView, ADeliveryRunHasNoBuildTimeAndEveryVoxelFromTheStart) {
  const auto scenario = planning::make_scenario(
      "block", geometry::Configuration(voxplan::testing::box(0, 0, 1, 3, 3, 2)));
  planning::DeliveryOptions options;
  options.robots = 3;
  options.tasks_per_robot = 2;
  const planning::Plan plan = planning::plan_deliveries(scenario, options);
  std::ostringstream out;
  write_plan_view_json(out, scenario, plan, nullptr, {});
  const json view = json::parse(out.str());
  EXPECT_TRUE(view["prebuilt"].get<bool>());
  EXPECT_TRUE(view["figures"]["build_time"].is_null());
  EXPECT_GT(view["figures"]["roles"]["cargo"]["busy"].get<double>(), 0.0);
  for (const auto& t : view["voxels"]["placed_at"]) EXPECT_EQ(t, 0);
  for (const auto& node : view["voxels"]["node"]) EXPECT_EQ(node, -1);
  std::size_t trips = 0;
  for (const auto& r : view["robots"]) trips += r["carrying"].size() / 2;
  EXPECT_EQ(trips, 6u);
}

}  // namespace
}  // namespace voxplan::io

namespace voxplan::io {
namespace {

TEST(PlanView, ALongPlanHasItsRobotsSampledToFitTheBudget) {
  planning::ConstructionOptions options;
  options.teams = 2;
  const auto scenario = planning::make_scenario(
      "block", geometry::Configuration(voxplan::testing::box(0, 0, 1, 3, 3, 2)));
  const auto built = planning::plan_construction(scenario, options);
  std::ostringstream out;
  write_plan_view_json(out, built.site, built.plan, nullptr, {}, 60);
  const json view = json::parse(out.str());
  const std::size_t stride = view["pose_stride"].get<std::size_t>();
  ASSERT_GT(stride, 1u);
  std::size_t runs = 0;
  for (std::size_t i = 0; i < built.plan.robots.size(); ++i) {
    const planning::RobotTrajectory& robot = built.plan.robots[i];
    const json& poses = view["robots"][i]["poses"];
    const std::size_t width = robot.kind == planning::RobotKind::soll_e ? 9 : 4;
    runs += poses.size() / width;
    for (std::size_t k = 0; k < poses.size(); k += width) {
      const std::size_t t = poses[k].get<std::size_t>();
      EXPECT_TRUE(t % stride == 0 || t + 1 == robot.steps()) << t;  // sampled steps, and the last
      if (robot.kind == planning::RobotKind::mmic_i) {
        const geometry::Cell c{poses[k + 1].get<int>(), poses[k + 2].get<int>(),
                               poses[k + 3].get<int>()};
        EXPECT_EQ(c, robot.cells[t]);
      } else {
        EXPECT_EQ(poses[k + 1].get<int>(), robot.stances[t].a.cell.x);
      }
    }
  }
  EXPECT_LE(runs, 60u);
  std::ostringstream full;
  write_plan_view_json(full, built.site, built.plan, nullptr, {});
  EXPECT_EQ(json::parse(full.str())["pose_stride"], 1);
}

}  // namespace
}  // namespace voxplan::io
