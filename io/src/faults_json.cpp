#include "voxplan/io/faults_json.hpp"

#include <cmath>

#include "json_common.hpp"

namespace voxplan::io {

using detail::Json;

FaultModel parse_fault_model(const std::string& text, const std::string& source) {
  const Json doc = detail::parse_json(text, source);
  detail::only(doc, "the faults", {"placement_failure_rate", "robot_stops"}, source);
  FaultModel faults;
  if (const auto it = doc.find("placement_failure_rate"); it != doc.end()) {
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0 ||
        it->get<double>() > 0.9)
      throw FormatError(source, "placement_failure_rate must be a number in [0, 0.9], not " +
                                    detail::describe(*it));
    faults.placement_failure_rate = it->get<double>();
  }
  if (const auto it = doc.find("robot_stops"); it != doc.end()) {
    const Json& stops = detail::array(*it, "robot_stops", source);
    if (stops.size() > kMaxRobotStops)
      throw FormatError(source, "robot_stops lists " + std::to_string(stops.size()) +
                                    " stops, more than " + std::to_string(kMaxRobotStops));
    for (std::size_t i = 0; i < stops.size(); ++i) {
      const std::string path = "robot_stops[" + std::to_string(i) + "]";
      detail::only(stops[i], path, {"robot", "t"}, source);
      auto integer = [&](const char* key, std::int64_t max) {
        const Json& f = detail::member(stops[i], key, path, source);
        if (!f.is_number_integer() ||
            (f.is_number_unsigned() && f.get<std::uint64_t>() > 1ULL << 62) ||
            f.get<std::int64_t>() < 0 || f.get<std::int64_t>() > max)
          throw FormatError(source, path + "." + key + " must be an integer in [0, " +
                                        std::to_string(max) + "], not " + detail::describe(f));
        return f.get<std::int64_t>();
      };
      planning::RobotStop stop;
      stop.robot = static_cast<planning::RobotId>(integer("robot", (1LL << 31) - 1));
      stop.t = integer("t", 1'000'000'000'000LL);
      faults.robot_stops.push_back(stop);
    }
  }
  return faults;
}

FaultModel read_fault_model(const std::string& path) {
  return parse_fault_model(read_text_file(path), path);
}

}  // namespace voxplan::io
