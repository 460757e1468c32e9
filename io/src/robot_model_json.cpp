#include "voxplan/io/robot_model_json.hpp"

#include "json_common.hpp"

namespace voxplan::io {

using detail::Json;
using detail::only;

void write_robot_model_json(std::ostream& out, const planning::RobotModel& model) {
  const Json doc = {{"timings",
                     {{"move", model.timings.move},
                      {"load", model.timings.load},
                      {"handoff", model.timings.handoff},
                      {"bolt", model.timings.bolt}}},
                    {"soll_e",
                     {{"flat", model.soll_e.flat},
                      {"convex", model.soll_e.convex},
                      {"concave", model.soll_e.concave}}}};
  out << doc.dump(2) << "\n";
}

planning::RobotModel parse_robot_model(const std::string& text, const std::string& source) {
  const Json doc = detail::parse_json(text, source);
  only(doc, "the robot model", {"timings", "soll_e"}, source);
  planning::RobotModel model;
  if (const auto it = doc.find("timings"); it != doc.end()) {
    only(*it, "timings", {"move", "load", "handoff", "bolt"}, source);
    for (auto [name, field] :
         {std::pair{"move", &model.timings.move}, std::pair{"load", &model.timings.load},
          std::pair{"handoff", &model.timings.handoff}, std::pair{"bolt", &model.timings.bolt}}) {
      const auto f = it->find(name);
      if (f == it->end()) continue;
      const std::string path = std::string("timings.") + name;
      if (!f->is_number_integer() || f->get<std::int64_t>() < 0 || f->get<std::int64_t>() > 1000)
        throw FormatError(source,
                          path + " must be an integer in [0, 1000], not " + detail::describe(*f));
      *field = f->get<int>();
    }
    if (model.timings.move != 1)
      throw FormatError(source, "timings.move must be 1: one move is the planner's time step");
  }
  if (const auto it = doc.find("soll_e"); it != doc.end()) {
    only(*it, "soll_e", {"flat", "convex", "concave"}, source);
    for (auto [name, field] :
         {std::pair{"flat", &model.soll_e.flat}, std::pair{"convex", &model.soll_e.convex},
          std::pair{"concave", &model.soll_e.concave}}) {
      const auto f = it->find(name);
      if (f == it->end()) continue;
      if (!f->is_boolean())
        throw FormatError(source, std::string("soll_e.") + name + " must be true or false, not " +
                                      detail::describe(*f));
      *field = f->get<bool>();
    }
    if (!model.soll_e.flat && !model.soll_e.convex && !model.soll_e.concave)
      throw FormatError(source, "soll_e: at least one stance kind must be on");
  }
  return model;
}

planning::RobotModel read_robot_model(const std::string& path) {
  return parse_robot_model(read_text_file(path), path);
}

}  // namespace voxplan::io
