// The faults file: the bundled example, and one clear error per kind of bad input.
#include <gtest/gtest.h>

#include "voxplan/io/faults_json.hpp"

namespace voxplan::io {
namespace {

TEST(FaultsJson, TheBundledExampleAndTheDefaults) {
  const FaultModel f = read_fault_model(VOXPLAN_SOURCE_DIR "/examples/faults.json");
  EXPECT_DOUBLE_EQ(f.placement_failure_rate, 0.05);
  ASSERT_EQ(f.robot_stops.size(), 1u);
  EXPECT_EQ(f.robot_stops[0].robot, 2u);
  EXPECT_EQ(f.robot_stops[0].t, 300);
  const FaultModel none = parse_fault_model("{}", "f.json");
  EXPECT_EQ(none.placement_failure_rate, 0);
  EXPECT_TRUE(none.robot_stops.empty());
}

TEST(FaultsJson, BadFieldsAreRefusedByName) {
  auto refused = [](const std::string& text, const std::string& names) {
    try {
      parse_fault_model(text, "f.json");
      ADD_FAILURE() << text << " was accepted";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
    }
  };
  refused(R"({"placement_failure_rate": 1.5})", "placement_failure_rate");
  refused(R"({"placement_failure_rate": "high"})", "placement_failure_rate");
  refused(R"({"placement_failure_rate": 1e400})", "f.json");
  refused(R"({"robot_stops": [{"robot": -1, "t": 3}]})", "robot_stops[0].robot");
  refused(R"({"robot_stops": [{"robot": 1, "t": 18446744073709551615}]})", "robot_stops[0].t");
  refused(R"({"robot_stops": [{"robot": 1}]})", "robot_stops[0]");
  refused(R"({"robot_stops": {"robot": 1, "t": 2}})", "robot_stops");
  refused(R"({"robot_stop": []})", "unknown field \"robot_stop\"");
  refused(R"({"robot_stops": [{"robot": 1, "t": 2, "why": "battery"}]})", "unknown field \"why\"");
}

}  // namespace
}  // namespace voxplan::io
