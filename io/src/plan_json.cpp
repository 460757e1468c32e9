#include "voxplan/io/plan_json.hpp"

#include <array>
#include <fstream>
#include <functional>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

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

constexpr std::array<std::pair<PoseEncoding, std::string_view>, 3> kPoseEncodingNames{
    {{PoseEncoding::automatic, "auto"},
     {PoseEncoding::every_step, "steps"},
     {PoseEncoding::runs, "runs"}}};

}  // namespace

PoseEncoding resolve(PoseEncoding encoding, const planning::Plan& plan) {
  if (encoding != PoseEncoding::automatic) return encoding;
  const std::size_t steps = plan.robots.size() * static_cast<std::size_t>(plan.makespan + 1);
  return steps > kPoseStepsWrittenEveryStep ? PoseEncoding::runs : PoseEncoding::every_step;
}

std::string_view to_string(PoseEncoding encoding) {
  for (const auto& [value, name] : kPoseEncodingNames)
    if (value == encoding) return name;
  return kPoseEncodingNames.front().second;
}

std::optional<PoseEncoding> pose_encoding_named(std::string_view name) {
  for (const auto& [value, n] : kPoseEncodingNames)
    if (n == name) return value;
  return std::nullopt;
}

// Written as it goes, not built as a document first: a plan is one pose per robot and step, and a
// JSON tree of it took ten times the file's size (145 MB for a 1,000-voxel build, 463 MB for
// 2,890). The bytes are what nlohmann::json's dump() gives for the same document: no spaces, the
// keys of every object in sorted order.
void write_plan_json(std::ostream& out, const planning::Plan& plan, PoseEncoding encoding) {
  const bool runs = resolve(encoding, plan) == PoseEncoding::runs;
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
    // Keys in sorted order: "cell" and "feet" before "t".
    auto stance = [&](const planning::Stance& s) {
      out << "\"feet\":[";
      face(s.a);
      out << ',';
      face(s.b);
      out << ']';
    };
    auto crawler = [&](const geometry::Cell& c) {
      out << "\"cell\":";
      cell(c);
    };
    auto write = [&](const auto& poses, const auto& pose) {
      bool first = true;
      if (runs) {
        for (const auto& run : poses.runs()) {
          out << (first ? "{" : ",{");
          pose(run.pose);
          out << ",\"t\":" << run.from << '}';
          first = false;
        }
      } else {
        for (const auto& p : poses) {
          out << (first ? "{" : ",{");
          pose(p);
          out << '}';
          first = false;
        }
      }
    };
    out << (runs ? ",\"pose_runs\":[" : ",\"poses\":[");
    if (r.kind == RobotKind::soll_e) {
      write(r.stances, stance);
    } else {
      write(r.cells, crawler);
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

namespace {

planning::PlanEvent event_of(const Json& j, const std::string& path, const std::string& source) {
  PlanEvent e;
  e.t = integer(detail::member(j, "t", path, source), path + ".t", source);
  const Json& type = detail::member(j, "type", path, source);
  const auto type_value =
      type.is_string() ? planning::event_type_named(type.get<std::string>()) : std::nullopt;
  if (!type_value)
    throw FormatError(source, path + ".type is not load, handoff, place, fail, unload or stop");
  e.type = *type_value;
  if (!e.is_team_event()) {
    e.robot = static_cast<planning::RobotId>(
        integer(detail::member(j, "robot", path, source), path + ".robot", source));
  } else if (const auto it = j.find("team"); it != j.end() && it->is_number_integer()) {
    e.team = it->get<int>();
  }
  if (const auto it = j.find("cell"); it != j.end())
    e.cell = detail::cell(*it, path + ".cell", source);
  return e;
}

/// Appends pose `j` (at `path`) to `r`, a robot of kind `r.kind`: the pose of the next step, or
/// for a run (`run`) the pose from its step "t" on, the one before held until then.
void add_pose(planning::RobotTrajectory& r, const Json& j, const std::string& path,
              const std::string& source, bool run) {
  if (run) {
    const std::int64_t t = integer(detail::member(j, "t", path, source), path + ".t", source);
    const auto steps = static_cast<std::int64_t>(r.steps());
    if (steps == 0 && t != 0) throw FormatError(source, path + ".t must be 0: the first run");
    if (steps > 0 && t < steps)
      throw FormatError(source, path + ".t is not after the run before it");
    if (t == std::numeric_limits<std::int64_t>::max())
      throw FormatError(source, path + ".t is past every makespan");
    r.resize(static_cast<std::size_t>(t));
  }
  if (r.kind == RobotKind::soll_e) {
    const Json& feet =
        detail::array(detail::member(j, "feet", path, source), path + ".feet", source);
    if (feet.size() != 2) throw FormatError(source, path + ".feet must hold two feet");
    r.stances.push_back(planning::Stance::of(face_of(feet[0], path + ".feet[0]", source),
                                             face_of(feet[1], path + ".feet[1]", source)));
  } else {
    r.cells.push_back(
        detail::cell(detail::member(j, "cell", path, source), path + ".cell", source));
  }
}

// Reads a plan as nlohmann's parser goes (a parser callback), so that no JSON tree of the whole
// plan is ever built: each pose, robot and event is converted when its closing bracket is read
// and then discarded from the tree. The tree of a plan took about 16 times the file's size (5.4 GB
// for a 345 MB plan); what stays is the plan itself. The checks and messages are the ones of a
// reader of the whole tree; robots and events are checked in file order, as they are read, and the
// other members when the document ends. A member given twice counts once, the last, as in
// nlohmann's tree.
class PlanReader {
 public:
  explicit PlanReader(const std::string& source) : source_(source) {}

  bool operator()(int depth, Json::parse_event_t event, Json& parsed) {
    using Event = Json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (depth == 2 && in_robots()) robot_ = {};
        open_.push_back({event == Event::object_start, {}, 0});
        return true;
      case Event::key:
        on_key(parsed.get_ref<const std::string&>());
        return true;
      case Event::value:
        return completed(depth, parsed);
      case Event::object_end:
      case Event::array_end:
        open_.pop_back();
        return completed(depth, parsed);
    }
    return true;
  }

  /// The plan, from `doc`: what is left of the document once robots and events were read.
  planning::Plan finish(const Json& doc) {
    if (!doc.is_object()) throw FormatError(source_, "a plan must be a JSON object");
    if (const auto it = doc.find("scenario"); it != doc.end() && it->is_string())
      plan_.scenario = it->get<std::string>();
    plan_.makespan =
        integer(detail::member(doc, "makespan", "the plan", source_), "makespan", source_);
    const Json& base = detail::member(doc, "base", "the plan", source_);
    const auto lo =
        detail::coordinates<2>(detail::member(base, "min", "base", source_), "base.min", source_);
    const auto hi =
        detail::coordinates<2>(detail::member(base, "max", "base", source_), "base.max", source_);
    plan_.base = {{lo[0], lo[1]}, {hi[0], hi[1]}};
    if (const auto it = doc.find("depots"); it != doc.end()) {
      detail::array(*it, "\"depots\"", source_);
      for (std::size_t i = 0; i < it->size(); ++i) {
        const auto d =
            detail::coordinates<2>((*it)[i], "depots[" + std::to_string(i) + "]", source_);
        plan_.depots.push_back({d[0], d[1]});
      }
    } else {
      const auto d = detail::coordinates<2>(detail::member(doc, "depot", "the plan", source_),
                                            "depot", source_);
      plan_.depots.push_back({d[0], d[1]});
    }
    if (plan_.depots.empty()) throw FormatError(source_, "the plan has no depot");
    if (const auto it = doc.find("timings"); it != doc.end()) {
      auto timing = [&](const char* key) {
        return static_cast<int>(integer(detail::member(*it, key, "timings", source_),
                                        std::string("timings.") + key, source_));
      };
      plan_.timings.move = timing("move");
      plan_.timings.load = timing("load");
      plan_.timings.handoff = timing("handoff");
      plan_.timings.bolt = timing("bolt");
    }
    if (const auto it = doc.find("prebuilt"); it != doc.end())
      plan_.prebuilt = it->is_boolean() && it->get<bool>();
    // Read already when they were arrays; these throw for what was not.
    detail::array(detail::member(doc, "robots", "the plan", source_), "\"robots\"", source_);
    detail::array(detail::member(doc, "events", "the plan", source_), "\"events\"", source_);
    // The last run of a robot holds to the makespan (one that is no step count is the verifier's
    // to refuse: the trajectories are left as read).
    const bool counts_steps =
        plan_.makespan >= 0 && plan_.makespan < std::numeric_limits<std::int64_t>::max();
    if (!counts_steps) robots_in_runs_.clear();
    for (const std::size_t i : robots_in_runs_) {
      planning::RobotTrajectory& r = plan_.robots[i];
      const auto steps = static_cast<std::int64_t>(r.steps());
      if (steps == 0) continue;
      if (steps > plan_.makespan + 1)
        throw FormatError(
            source_, "robots[" + std::to_string(i) + "].pose_runs has a run after the makespan");
      r.resize(static_cast<std::size_t>(plan_.makespan) + 1);
    }
    return std::move(plan_);
  }

 private:
  struct Open {
    bool is_object;
    std::string key;       ///< the last key read in it (objects)
    std::size_t elements;  ///< the elements completed in it (arrays)
  };
  struct Robot {
    bool runs = false;                    ///< its poses are "pose_runs"
    std::optional<RobotKind> kind;        ///< "kind", once read and valid
    planning::RobotTrajectory poses;      ///< poses read with `kind` known
    std::vector<Json> poses_before_kind;  ///< poses read before "kind" (unusual key order)
  };

  bool member_array(std::size_t depth, const char* key) const {
    return open_.size() > depth + 1 && open_[depth].is_object && open_[depth].key == key &&
           !open_[depth + 1].is_object;
  }
  bool in_robots() const { return open_.size() == 2 && member_array(0, "robots"); }
  bool in_events() const { return open_.size() == 2 && member_array(0, "events"); }
  bool in_poses() const {
    return open_.size() == 4 && member_array(0, "robots") &&
           (member_array(2, "poses") || member_array(2, "pose_runs"));
  }
  bool in_robot() const {
    return open_.size() == 3 && member_array(0, "robots") && open_[2].is_object;
  }

  void on_key(const std::string& key) {
    open_.back().key = key;
    if (open_.size() == 1 && key == "robots") plan_.robots.clear();
    if (open_.size() == 1 && key == "events") plan_.events.clear();
    if (in_robot() && (key == "poses" || key == "pose_runs")) {
      robot_.runs = key == "pose_runs";
      robot_.poses.stances.clear();
      robot_.poses.cells.clear();
      robot_.poses_before_kind.clear();
    }
  }

  /// A value at `depth` is complete; false discards it from the tree.
  bool completed(int depth, const Json& value) {
    if (open_.empty()) return true;
    if (depth == 2 && (in_robots() || in_events())) {
      const bool robot = in_robots();
      const std::string path = std::string(robot ? "robots[" : "events[") +
                               std::to_string(open_.back().elements++) + "]";
      if (robot) {
        plan_.robots.push_back(robot_of(value, path));
      } else {
        plan_.events.push_back(event_of(value, path, source_));
      }
      return false;
    }
    if (depth == 3 && in_robot() && open_.back().key == "kind" && value.is_string()) {
      // Poses already read keep the kind they were read with; robot_of refuses a later other one.
      if (robot_.poses.steps() == 0) {
        robot_.kind = planning::robot_kind_named(value.get_ref<const std::string&>());
        robot_.poses.kind = robot_.kind.value_or(RobotKind::soll_e);
      }
      return true;
    }
    if (depth == 4 && in_poses()) {
      const std::size_t t = open_.back().elements++;
      if (robot_.kind) {
        add_pose(robot_.poses, value, pose_path(t), source_, robot_.runs);
      } else {
        robot_.poses_before_kind.push_back(value);
      }
      return false;
    }
    return true;
  }

  std::string pose_path(std::size_t t) const {
    return "robots[" + std::to_string(open_[1].elements) + "]." + poses_key() + "[" +
           std::to_string(t) + "]";
  }

  const char* poses_key() const { return robot_.runs ? "pose_runs" : "poses"; }

  planning::RobotTrajectory robot_of(const Json& j, const std::string& path) {
    planning::RobotTrajectory r;
    r.id = static_cast<planning::RobotId>(
        integer(detail::member(j, "id", path, source_), path + ".id", source_));
    const Json& kind = detail::member(j, "kind", path, source_);
    const auto kind_value =
        kind.is_string() ? planning::robot_kind_named(kind.get<std::string>()) : std::nullopt;
    if (!kind_value)
      throw FormatError(source_, path + ".kind is neither \"soll-e\" nor \"mmic-i\"");
    r.kind = *kind_value;
    if (const auto it = j.find("role"); it != j.end() && it->is_string())
      r.role = planning::role_named(it->get<std::string>()).value_or(Role::free);
    if (const auto it = j.find("team"); it != j.end() && it->is_number_integer())
      r.team = it->get<int>();
    if (j.contains("poses") && j.contains("pose_runs"))
      throw FormatError(source_, path + " has both \"poses\" and \"pose_runs\"");
    const std::string key = j.contains("pose_runs") ? "pose_runs" : "poses";
    detail::array(detail::member(j, key.c_str(), path, source_), path + "." + key, source_);
    if (key == "pose_runs") robots_in_runs_.push_back(plan_.robots.size());
    if (!robot_.poses_before_kind.empty()) {
      for (std::size_t t = 0; t < robot_.poses_before_kind.size(); ++t)
        add_pose(r, robot_.poses_before_kind[t], path + "." + key + "[" + std::to_string(t) + "]",
                 source_, robot_.runs);
    } else if (robot_.poses.steps() > 0) {
      if (robot_.kind != r.kind) throw FormatError(source_, path + ".kind is given twice");
      r.stances = std::move(robot_.poses.stances);
      r.cells = std::move(robot_.poses.cells);
    }
    return r;
  }

  const std::string& source_;
  std::vector<Open> open_;
  Robot robot_;
  planning::Plan plan_;
  std::vector<std::size_t> robots_in_runs_;  ///< the robots whose poses were runs
};

template <typename Input>
planning::Plan read_plan_from(Input&& input, const std::string& source) {
  PlanReader reader(source);
  const Json doc = detail::parse_json(std::forward<Input>(input), std::ref(reader), source);
  return reader.finish(doc);
}

}  // namespace

planning::Plan parse_plan(const std::string& text, const std::string& source) {
  return read_plan_from(text, source);
}

planning::Plan read_plan(const std::string& path) {
  std::ifstream in = open_text_file(path);
  planning::Plan plan = read_plan_from(in, path);
  if (in.bad()) throw FormatError(path, "cannot read file");
  return plan;
}

}  // namespace voxplan::io
