#include "voxplan/io/plan_view.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "json_common.hpp"

namespace voxplan::io {

using planning::PlanEvent;
using planning::RobotKind;
using planning::Role;

namespace {

/// A JSON string that cannot end the <script> element it sits in: '<' is written as \u003c.
std::string script_safe_string(std::string_view s) {
  const std::string json = detail::Json(std::string(s)).dump();
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

template <class Range>
void write_integers(std::ostream& out, const Range& values) {
  out << '[';
  bool first = true;
  for (const auto v : values) {
    out << (first ? "" : ",") << static_cast<long long>(v);
    first = false;
  }
  out << ']';
}

/// The steps [begin, end) at which each robot carries a voxel: a cargo robot from the start of its
/// load to the end of its hand-off, its team's crane from the end of that hand-off to the place
/// event (the end of the bolting).
std::vector<std::vector<std::int64_t>> carrying_intervals(const planning::Plan& plan) {
  std::unordered_map<planning::RobotId, std::size_t> index_of;
  std::unordered_map<int, std::size_t> crane_of_team;
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    index_of.emplace(plan.robots[i].id, i);
    if (plan.robots[i].role == Role::crane && plan.robots[i].team)
      crane_of_team.emplace(*plan.robots[i].team, i);
  }
  std::vector<std::vector<std::int64_t>> carrying(plan.robots.size());
  std::vector<std::int64_t> load_start(plan.robots.size(), -1);
  std::unordered_map<int, std::int64_t> crane_since;  // team -> end of its last hand-off
  for (const PlanEvent& e : plan.events) {            // sorted by step (finish_plan)
    if (e.type == PlanEvent::fail) continue;  // the crane holds on: it bolts again or unloads
    if (e.type == PlanEvent::place) {
      if (!e.team) continue;
      const auto crane = crane_of_team.find(*e.team);
      const auto since = crane_since.find(*e.team);
      if (crane != crane_of_team.end() && since != crane_since.end()) {
        carrying[crane->second].insert(carrying[crane->second].end(), {since->second, e.t});
        crane_since.erase(since);
      }
      continue;
    }
    const auto robot = index_of.find(e.robot);
    if (robot == index_of.end()) continue;
    const std::size_t r = robot->second;
    if (e.type == PlanEvent::load) {
      load_start[r] = e.t;
    } else if (e.type == PlanEvent::unload) {  // a crane brings back a voxel whose bolt failed
      if (const auto team = plan.robots[r].team) {
        if (const auto since = crane_since.find(*team); since != crane_since.end()) {
          carrying[r].insert(carrying[r].end(), {since->second, e.t + plan.timings.load});
          crane_since.erase(since);
        }
      }
    } else if (e.type == PlanEvent::handoff) {
      const std::int64_t end = e.t + plan.timings.handoff;
      carrying[r].insert(carrying[r].end(), {load_start[r] >= 0 ? load_start[r] : e.t, end});
      load_start[r] = -1;
      if (const auto team = plan.robots[r].team) crane_since[*team] = end;
    }
  }
  return carrying;
}

/// Calls visit(t, pose) for the steps 0, stride, 2 stride, ... at which the robot's pose differs
/// from the one at the previous such step (always for t = 0), and at its last step if that
/// differs. O(runs + steps / stride).
template <class Poses, class Visit>
void for_each_run(const Poses& poses, std::size_t stride, Visit&& visit) {
  const std::size_t steps = poses.size();
  const auto& runs = poses.runs();
  std::size_t run = 0, previous_run = 0;
  auto run_at = [&](std::size_t t) {  // t never decreases
    while (run + 1 < runs.size() && runs[run + 1].from <= static_cast<std::int64_t>(t)) ++run;
    return run;
  };
  std::size_t previous = 0;
  for (std::size_t t = 0; t < steps; t += stride) {
    const std::size_t r = run_at(t);
    if (t == 0 || !(runs[r].pose == runs[previous_run].pose)) visit(t, runs[r].pose);
    previous = t;
    previous_run = r;
  }
  if (steps > 0 && previous != steps - 1) {
    const std::size_t r = run_at(steps - 1);
    if (!(runs[r].pose == runs[previous_run].pose)) visit(steps - 1, runs[r].pose);
  }
}
template <class Visit>
void for_each_run(const planning::RobotTrajectory& robot, std::size_t stride, Visit&& visit) {
  if (robot.kind == RobotKind::soll_e) {
    for_each_run(robot.stances, stride, visit);
  } else {
    for_each_run(robot.cells, stride, visit);
  }
}

std::size_t count_runs(const planning::Plan& plan, std::size_t stride) {
  std::size_t runs = 0;
  for (const auto& r : plan.robots)
    for_each_run(r, stride, [&](std::size_t, const auto&) { ++runs; });
  return runs;
}

void write_poses(std::ostream& out, const planning::RobotTrajectory& robot, std::size_t stride) {
  // Runs: a pose is written with the step it starts at, and only where it differs from the last.
  out << '[';
  bool first = true;
  auto face = [&](const geometry::Face& f) {
    out << ',' << f.cell.x << ',' << f.cell.y << ',' << f.cell.z << ','
        << geometry::index(f.normal);
  };
  for_each_run(robot, stride, [&](std::size_t t, const auto& pose) {
    out << (first ? "" : ",") << t;
    if constexpr (std::is_same_v<std::decay_t<decltype(pose)>, planning::Stance>) {
      face(pose.a);
      face(pose.b);
    } else {
      out << ',' << pose.x << ',' << pose.y << ',' << pose.z;
    }
    first = false;
  });
  out << ']';
}

}  // namespace

void write_plan_view_json(std::ostream& out, const planning::Scenario& target,
                          const planning::Plan& plan, const graphs::BuildOrder* build_order,
                          const PlanViewFigures& figures, std::size_t max_pose_runs) {
  const geometry::Configuration& voxels = target.target;
  const std::size_t n = voxels.size();
  constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

  // Each voxel's placement: the step and the team, from the place events.
  std::vector<std::int64_t> placed_at(n, plan.prebuilt ? 0 : kNever);
  std::vector<int> team_of(n, -1);
  std::int64_t build_time = 0;
  for (const PlanEvent& e : plan.events) {
    if (e.type != PlanEvent::place || !e.cell) continue;
    const geometry::VoxelId v = voxels.find(*e.cell);
    if (v == geometry::kNoVoxel || placed_at[v] != kNever) continue;
    placed_at[v] = e.t;
    team_of[v] = e.team.value_or(-1);
    build_time = std::max(build_time, e.t);
  }
  std::vector<std::int64_t> node_of(n, -1);
  if (build_order != nullptr) {
    const graphs::DependencyGraph& graph = build_order->graph;
    for (std::size_t node = 0; node < boost::num_vertices(graph); ++node)
      for (const geometry::VoxelId v : graph[node].voxels)
        if (v < n) node_of[v] = static_cast<std::int64_t>(node);
  }
  std::vector<geometry::VoxelId> by_step(n);
  std::iota(by_step.begin(), by_step.end(), geometry::VoxelId{0});
  std::stable_sort(by_step.begin(), by_step.end(), [&](geometry::VoxelId a, geometry::VoxelId b) {
    return placed_at[a] < placed_at[b];
  });
  auto column = [&](auto&& value) {
    std::vector<std::int64_t> values;
    values.reserve(n);
    for (const geometry::VoxelId v : by_step) values.push_back(value(v));
    write_integers(out, values);
  };

  out << "{\"format\":\"voxplan-plan-view\",\"version\":1,\"scenario\":"
      << script_safe_string(target.name.empty() ? plan.scenario : target.name);
  out << ",\"base\":{\"min\":[" << plan.base.min.x << ',' << plan.base.min.y << "],\"max\":["
      << plan.base.max.x << ',' << plan.base.max.y << "]},\"depots\":[";
  for (std::size_t i = 0; i < plan.depots.size(); ++i)
    out << (i ? "," : "") << '[' << plan.depots[i].x << ',' << plan.depots[i].y << ']';
  out << "],\"directions\":[";
  for (std::size_t i = 0; i < geometry::kDirections.size(); ++i) {
    const geometry::Cell d = geometry::offset(static_cast<geometry::Direction>(i));
    out << (i ? "," : "") << '[' << d.x << ',' << d.y << ',' << d.z << ']';
  }
  out << "],\"timings\":{\"move\":" << plan.timings.move << ",\"load\":" << plan.timings.load
      << ",\"handoff\":" << plan.timings.handoff << ",\"bolt\":" << plan.timings.bolt
      << "},\"makespan\":" << plan.makespan
      << ",\"prebuilt\":" << (plan.prebuilt ? "true" : "false");

  out << ",\"voxels\":{\"cells\":[";
  for (std::size_t i = 0; i < n; ++i) {
    const geometry::Cell& c = voxels.cell(by_step[i]);
    out << (i ? "," : "") << c.x << ',' << c.y << ',' << c.z;
  }
  out << "],\"placed_at\":";
  column([&](geometry::VoxelId v) { return placed_at[v] == kNever ? -1 : placed_at[v]; });
  out << ",\"team\":";
  column([&](geometry::VoxelId v) { return team_of[v]; });
  out << ",\"node\":";
  column([&](geometry::VoxelId v) { return node_of[v]; });
  out << ",\"level\":";
  column([&](geometry::VoxelId v) {
    return node_of[v] < 0 ? -1
                          : static_cast<std::int64_t>(
                                build_order->graph[static_cast<std::size_t>(node_of[v])].level);
  });
  out << '}';

  // The smallest stride whose runs fit (runs shrink about as 1 / stride: start from that guess).
  std::size_t stride = 1;
  if (const std::size_t runs = count_runs(plan, 1); runs > max_pose_runs && max_pose_runs > 0) {
    stride = (runs + max_pose_runs - 1) / max_pose_runs;
    while (count_runs(plan, stride) > max_pose_runs) stride += std::max<std::size_t>(1, stride / 8);
  }
  out << ",\"pose_stride\":" << stride;
  const auto carrying = carrying_intervals(plan);
  out << ",\"robots\":[";
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    const planning::RobotTrajectory& r = plan.robots[i];
    out << (i ? ",{" : "{") << "\"id\":" << r.id << ",\"kind\":\"" << planning::to_string(r.kind)
        << "\",\"role\":\"" << planning::to_string(r.role) << "\",\"team\":";
    if (r.team) {
      out << *r.team;
    } else {
      out << "null";
    }
    out << ",\"poses\":";
    write_poses(out, r, stride);
    out << ",\"carrying\":";
    write_integers(out, carrying[i]);
    out << '}';
  }

  // A delivery run has no build time: its robots are measured over the whole plan.
  const auto usage = planning::role_usage(plan, plan.prebuilt ? plan.makespan : build_time);
  out << "],\"figures\":{\"build_time\":";
  if (plan.prebuilt) {
    out << "null";
  } else {
    out << build_time;
  }
  out << ",\"makespan\":" << plan.makespan;
  out << ",\"baseline\":";
  if (figures.baseline) {
    std::ostringstream number;
    number.precision(6);
    number << *figures.baseline;
    out << number.str();
  } else {
    out << "null";
  }
  if (figures.bounds) {
    out << ",\"lower_bound\":" << figures.bounds->lower()
        << ",\"bound_depot\":" << figures.bounds->depot
        << ",\"bound_work\":" << figures.bounds->work;
  } else {
    out << ",\"lower_bound\":null,\"bound_depot\":null,\"bound_work\":null";
  }
  out << ",\"order\":" << script_safe_string(figures.order) << ",\"roles\":{";
  for (const Role role : {Role::cargo, Role::crane, Role::bolter}) {
    const auto& u = usage[static_cast<std::size_t>(role)];
    out << (role == Role::cargo ? "" : ",") << '"' << planning::to_string(role)
        << "\":{\"busy\":" << u.busy << ",\"waiting\":" << u.waiting << '}';
  }
  out << "}}}";
}

void write_plan_view_html(std::ostream& out, std::string_view viewer_page,
                          const std::string& viewer_source, const planning::Scenario& target,
                          const planning::Plan& plan, const graphs::BuildOrder* build_order,
                          const PlanViewFigures& figures, std::size_t max_pose_runs) {
  const std::size_t at = viewer_page.find(kViewerDataMarker);
  if (at == std::string_view::npos)
    throw FormatError(viewer_source, "not a voxplan viewer page (no plan view marker)");
  out << viewer_page.substr(0, at);
  write_plan_view_json(out, target, plan, build_order, figures, max_pose_runs);
  out << viewer_page.substr(at + kViewerDataMarker.size());
}

}  // namespace voxplan::io
