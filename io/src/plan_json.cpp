#include "voxplan/io/plan_json.hpp"

#include "json_common.hpp"

namespace voxplan::io {

using detail::Json;
using planning::PlanEvent;
using planning::RobotKind;
using planning::Role;

namespace {

Json cell_json(const geometry::Cell& c) { return Json::array({c.x, c.y, c.z}); }
Json face_json(const geometry::Face& f) {
  const geometry::Cell n = geometry::offset(f.normal);
  return {{"cell", cell_json(f.cell)}, {"normal", cell_json(n)}};
}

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

void write_plan_json(std::ostream& out, const planning::Plan& plan) {
  Json doc;
  doc["scenario"] = plan.scenario;
  doc["makespan"] = plan.makespan;
  doc["base"] = {{"min", {plan.base.min.x, plan.base.min.y}},
                 {"max", {plan.base.max.x, plan.base.max.y}}};
  if (!plan.depots.empty()) doc["depot"] = {plan.depots.front().x, plan.depots.front().y};
  Json depots = Json::array();
  for (const planning::BaseCell& d : plan.depots) depots.push_back({d.x, d.y});
  doc["depots"] = std::move(depots);
  doc["timings"] = {{"move", plan.timings.move},
                    {"load", plan.timings.load},
                    {"handoff", plan.timings.handoff},
                    {"bolt", plan.timings.bolt}};
  doc["prebuilt"] = plan.prebuilt;
  Json robots = Json::array();
  for (const planning::RobotTrajectory& r : plan.robots) {
    Json poses = Json::array();
    if (r.kind == RobotKind::soll_e) {
      for (const planning::Stance& s : r.stances)
        poses.push_back({{"feet", Json::array({face_json(s.a), face_json(s.b)})}});
    } else {
      for (const geometry::Cell& c : r.cells) poses.push_back({{"cell", cell_json(c)}});
    }
    robots.push_back({{"id", r.id},
                      {"kind", std::string(planning::to_string(r.kind))},
                      {"role", std::string(planning::to_string(r.role))},
                      {"team", r.team ? Json(*r.team) : Json(nullptr)},
                      {"poses", std::move(poses)}});
  }
  doc["robots"] = std::move(robots);
  Json events = Json::array();
  for (const PlanEvent& e : plan.events) {
    Json j = {{"t", e.t}, {"type", std::string(planning::to_string(e.type))}};
    if (e.type == PlanEvent::place) {
      j["team"] = e.team ? Json(*e.team) : Json(nullptr);
    } else {
      j["robot"] = e.robot;
    }
    if (e.cell) j["cell"] = cell_json(*e.cell);
    events.push_back(std::move(j));
  }
  doc["events"] = std::move(events);
  out << doc.dump() << "\n";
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
    if (!type_value) throw FormatError(source, path + ".type is not load, handoff or place");
    e.type = *type_value;
    if (e.type != PlanEvent::place) {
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
