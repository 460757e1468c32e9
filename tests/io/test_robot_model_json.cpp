// The robot-model file: defaults, round trip, and one clear error per kind of bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "voxplan/io/robot_model_json.hpp"

namespace voxplan::io {
namespace {

TEST(RobotModelJson, EmptyObjectGivesTheDefaults) {
  const planning::RobotModel m = parse_robot_model("{}", "m.json");
  EXPECT_EQ(m.timings.move, 1);
  EXPECT_EQ(m.timings.load, 2);
  EXPECT_EQ(m.timings.handoff, 1);
  EXPECT_EQ(m.timings.bolt, 2);
  EXPECT_TRUE(m.soll_e.flat && m.soll_e.convex && m.soll_e.concave);
}

TEST(RobotModelJson, RoundTripAndTheBundledFile) {
  planning::RobotModel m;
  m.timings.load = 5;
  m.timings.bolt = 0;
  m.soll_e.concave = false;
  std::ostringstream out;
  write_robot_model_json(out, m);
  const planning::RobotModel back = parse_robot_model(out.str(), "m.json");
  EXPECT_EQ(back.timings.load, 5);
  EXPECT_EQ(back.timings.bolt, 0);
  EXPECT_FALSE(back.soll_e.concave);
  EXPECT_TRUE(back.soll_e.flat);
  const planning::RobotModel bundled =
      read_robot_model(std::string(VOXPLAN_SOURCE_DIR) + "/examples/robot_model.json");
  EXPECT_EQ(bundled.timings.load, planning::Timings{}.load);
  const planning::RobotModel instant =
      read_robot_model(std::string(VOXPLAN_SOURCE_DIR) + "/examples/robot_model_instant_load.json");
  EXPECT_EQ(instant.timings.load, 0);  // docs/results.md, "A faster depot, measured"
}

TEST(RobotModelJson, BadInputIsNamed) {
  auto message = [](const std::string& text) {
    try {
      parse_robot_model(text, "m.json");
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{").find("malformed JSON"), std::string::npos);
  EXPECT_NE(message(R"({"timing": {}})").find("unknown field \"timing\""), std::string::npos);
  EXPECT_NE(message(R"({"timings": {"lod": 2}})").find("unknown field \"lod\""),
            std::string::npos);
  EXPECT_NE(message(R"({"timings": {"load": -1}})").find("timings.load must be an integer"),
            std::string::npos);
  EXPECT_NE(message(R"({"timings": {"move": 2}})").find("timings.move must be 1"),
            std::string::npos);
  EXPECT_NE(message(R"({"soll_e": {"flat": 1}})").find("soll_e.flat must be true or false"),
            std::string::npos);
  EXPECT_NE(message(R"({"soll_e": {"flat": false, "convex": false, "concave": false}})")
                .find("at least one stance kind"),
            std::string::npos);
  EXPECT_NE(message("[]").find("not an object"), std::string::npos);
}

}  // namespace
}  // namespace voxplan::io
