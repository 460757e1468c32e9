// Fuzz harness: the robot model JSON reader (docs/robot-model.md).
#include "voxplan/io/robot_model_json.hpp"

#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voxplan::fuzz::refuse_or_accept(
      [&] { voxplan::io::parse_robot_model(voxplan::fuzz::as_text(data, size), "fuzz.json"); });
}
