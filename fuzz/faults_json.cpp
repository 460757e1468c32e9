// Fuzz harness: the faults file reader (docs/robot-model.md, "Faults").
#include "voxplan/io/faults_json.hpp"

#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voxplan::fuzz::refuse_or_accept(
      [&] { voxplan::io::parse_fault_model(voxplan::fuzz::as_text(data, size), "fuzz.json"); });
}
