#include "voxplan/io/plan_json.hpp"

#include <string_view>

#include "json_common.hpp"

namespace voxplan::io {

using detail::Json;
using planning::PlanEvent;
using planning::RobotKind;
using planning::Role;

namespace {

geometry::Face face_of(const Json& j, const std::string& path, const std::string& source) {
  const geometry::Cell cell =
      detail::cell(detail::member(j, "cell", path, source), path + ".cell", source);
  const geometry::Cell n =
      detail::cell(detail::member(j, "normal", path, source), path + ".normal", source);
  for (const geometry::Direction d : geometry::kDirections) {
    if (geometry::offset(d) == n) return {cell, d};
  }
  throw FormatError(source, path + ".normal is not a unit axis vector");
}

std::int64_t integer(const Json& j, const std::string& path, const std::string& source) {
  if (!j.is_number_integer()) throw FormatError(source, path + " is not an integer");
  return j.get<std::int64_t>();
}

}  // namespace

// Written as it goes, not built as a document first: a plan is one pose per robot and step, and a
// JSON tree of it took ten times the file's size (145 MB for a 1,000-voxel build, 463 MB for
// 2,890). The bytes are what nlohmann::json's dump() gives for the same document: no spaces, the
// keys of every object in sorted order.
void write_plan_json(std::ostream& out, const planning::Plan& plan) {
  auto cell = [&](const geometry::Cell& c) {
    out << '[' << c.x << ',' << c.y << ',' << c.z << ']';
  };
  auto face = [&](const geometry::Face& f) {
    out << "{\"cell\":";
    cell(f.cell);
    out << ",\"normal\":";
    cell(geometry::offset(f.normal));
    out << '}';
  };
  auto text = [&](std::string_view s) { out << Json(std::string(s)).dump(); };
  auto team = [&](const std::optional<int>& k) {
    out << ",\"team\":";
    if (k) {
      out << *k;
    } else {
      out << "null";
    }
  };
  out << "{\"base\":{\"max\":[" << plan.base.max.x << ',' << plan.base.max.y << "],\"min\":["
      << plan.base.min.x << ',' << plan.base.min.y << "]}";
  if (!plan.depots.empty())
    out << ",\"depot\":[" << plan.depots.front().x << ',' << plan.depots.front().y << ']';
  out << ",\"depots\":[";
  for (std::size_t i = 0; i < plan.depots.size(); ++i)
    out << (i ? "," : "") << '[' << plan.depots[i].x << ',' << plan.depots[i].y << ']';
  out << "],\"events\":[";
  for (std::size_t i = 0; i < plan.events.size(); ++i) {
    const PlanEvent& e = plan.events[i];
    out << (i ? ",{" : "{");
    if (e.cell) {
      out << "\"cell\":";
      cell(*e.cell);
      out << ',';
    }
    if (!e.is_team_event()) out << "\"robot\":" << e.robot << ',';
    out << "\"t\":" << e.t;
    if (e.is_team_event()) team(e.team);
    out << ",\"type\":";
    text(planning::to_string(e.type));
    out << '}';
  }
  out << "],\"makespan\":" << plan.makespan
      << ",\"prebuilt\":" << (plan.prebuilt ? "true" : "false") << ",\"robots\":[";
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    const planning::RobotTrajectory& r = plan.robots[i];
    out << (i ? ",{" : "{") << "\"id\":" << r.id << ",\"kind\":";
    text(planning::to_string(r.kind));
    out << ",\"poses\":[";
    if (r.kind == RobotKind::soll_e) {
      for (std::size_t k = 0; k < r.stances.size(); ++k) {
        out << (k ? ",{" : "{") << "\"feet\":[";
        face(r.stances[k].a);
        out << ',';
        face(r.stances[k].b);
        out << "]}";
      }
    } else {
      for (std::size_t k = 0; k < r.cells.size(); ++k) {
        out << (k ? ",{" : "{") << "\"cell\":";
        cell(r.cells[k]);
        out << '}';
      }
    }
    out << "],\"role\":";
    text(planning::to_string(r.role));
    team(r.team);
    out << '}';
  }
  out << "],\"scenario\":";
  text(plan.scenario);
  out << ",\"timings\":{\"bolt\":" << plan.timings.bolt << ",\"handoff\":" << plan.timings.handoff
      << ",\"load\":" << plan.timings.load << ",\"move\":" << plan.timings.move << "}}\n";
}

planning::Plan parse_plan(const std::string& text, const std::string& source) {
  const Json doc = detail::parse_json(text, source);
  if (!doc.is_object()) throw FormatError(source, "a plan must be a JSON object");
  planning::Plan plan;
  if (const auto it = doc.find("scenario"); it != doc.end() && it->is_string())
    plan.scenario = it->get<std::string>();
  plan.makespan = integer(detail::member(doc, "makespan", "the plan", source), "makespan", source);
  const Json& base = detail::member(doc, "base", "the plan", source);
  const auto lo =
      detail::coordinates<2>(detail::member(base, "min", "base", source), "base.min", source);
  const auto hi =
      detail::coordinates<2>(detail::member(base, "max", "base", source), "base.max", source);
  plan.base = {{lo[0], lo[1]}, {hi[0], hi[1]}};
  if (const auto it = doc.find("depots"); it != doc.end()) {
    detail::array(*it, "\"depots\"", source);
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto d = detail::coordinates<2>((*it)[i], "depots[" + std::to_string(i) + "]", source);
      plan.depots.push_back({d[0], d[1]});
    }
  } else {
    const auto d =
        detail::coordinates<2>(detail::member(doc, "depot", "the plan", source), "depot", source);
    plan.depots.push_back({d[0], d[1]});
  }
  if (plan.depots.empty()) throw FormatError(source, "the plan has no depot");
  if (const auto it = doc.find("timings"); it != doc.end()) {
    plan.timings.move = static_cast<int>(
        integer(detail::member(*it, "move", "timings", source), "timings.move", source));
    plan.timings.load = static_cast<int>(
        integer(detail::member(*it, "load", "timings", source), "timings.load", source));
    plan.timings.handoff = static_cast<int>(
        integer(detail::member(*it, "handoff", "timings", source), "timings.handoff", source));
    plan.timings.bolt = static_cast<int>(
        integer(detail::member(*it, "bolt", "timings", source), "timings.bolt", source));
  }
  if (const auto it = doc.find("prebuilt"); it != doc.end())
    plan.prebuilt = it->is_boolean() && it->get<bool>();
  const Json& robots =
      detail::array(detail::member(doc, "robots", "the plan", source), "\"robots\"", source);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string path = "robots[" + std::to_string(i) + "]";
    planning::RobotTrajectory r;
    r.id = static_cast<planning::RobotId>(
        integer(detail::member(robots[i], "id", path, source), path + ".id", source));
    const Json& kind = detail::member(robots[i], "kind", path, source);
    const auto kind_value =
        kind.is_string() ? planning::robot_kind_named(kind.get<std::string>()) : std::nullopt;
    if (!kind_value) throw FormatError(source, path + ".kind is neither \"soll-e\" nor \"mmic-i\"");
    r.kind = *kind_value;
    if (const auto it = robots[i].find("role"); it != robots[i].end() && it->is_string())
      r.role = planning::role_named(it->get<std::string>()).value_or(Role::free);
    if (const auto it = robots[i].find("team"); it != robots[i].end() && it->is_number_integer())
      r.team = it->get<int>();
    const Json& poses =
        detail::array(detail::member(robots[i], "poses", path, source), path + ".poses", source);
    for (std::size_t t = 0; t < poses.size(); ++t) {
      const std::string at = path + ".poses[" + std::to_string(t) + "]";
      if (r.kind == RobotKind::soll_e) {
        const Json& feet =
            detail::array(detail::member(poses[t], "feet", at, source), at + ".feet", source);
        if (feet.size() != 2) throw FormatError(source, at + ".feet must hold two feet");
        r.stances.push_back(planning::Stance::of(face_of(feet[0], at + ".feet[0]", source),
                                                 face_of(feet[1], at + ".feet[1]", source)));
      } else {
        r.cells.push_back(
            detail::cell(detail::member(poses[t], "cell", at, source), at + ".cell", source));
      }
    }
    plan.robots.push_back(std::move(r));
  }
  const Json& events =
      detail::array(detail::member(doc, "events", "the plan", source), "\"events\"", source);
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string path = "events[" + std::to_string(i) + "]";
    PlanEvent e;
    e.t = integer(detail::member(events[i], "t", path, source), path + ".t", source);
    const Json& type = detail::member(events[i], "type", path, source);
    const auto type_value =
        type.is_string() ? planning::event_type_named(type.get<std::string>()) : std::nullopt;
    if (!type_value)
      throw FormatError(source, path + ".type is not load, handoff, place, fail, unload or stop");
    e.type = *type_value;
    if (!e.is_team_event()) {
      e.robot = static_cast<planning::RobotId>(
          integer(detail::member(events[i], "robot", path, source), path + ".robot", source));
    } else if (const auto it = events[i].find("team");
               it != events[i].end() && it->is_number_integer()) {
      e.team = it->get<int>();
    }
    if (const auto it = events[i].find("cell"); it != events[i].end())
      e.cell = detail::cell(*it, path + ".cell", source);
    plan.events.push_back(e);
  }
  return plan;
}

planning::Plan read_plan(const std::string& path) { return parse_plan(read_text_file(path), path); }

}  // namespace voxplan::io
