// Fuzz harness: the scenario JSON reader (docs/formats.md).
#include "voxplan/io/scenario_json.hpp"

#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voxplan::fuzz::refuse_or_accept(
      [&] { voxplan::io::parse_scenario(voxplan::fuzz::as_text(data, size), "fuzz.json"); });
}
