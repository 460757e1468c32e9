// Fuzz harness: the binvox reader (docs/formats.md).
#include "harness.hpp"
#include "voxplan/io/voxel_formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voxplan::fuzz::refuse_or_accept(
      [&] { voxplan::io::parse_binvox(voxplan::fuzz::as_text(data, size), "fuzz.binvox"); });
}
