// What every fuzz harness shares: the input as a string, and the rule that a reader may only fail
// with voxplan::Error (a one-line message naming the problem: exit 2 from the CLI). Anything else —
// another exception, a crash, a hang, a sanitizer report — is a finding: the exception escapes
// LLVMFuzzerTestOneInput and libFuzzer (or the replay driver) reports it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "voxplan/error.hpp"

namespace voxplan::fuzz {

/// The fuzzer's bytes as the readers take them.
inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `read` on the input; a voxplan::Error is the reader refusing it, which is fine.
template <class Read>
int refuse_or_accept(Read&& read) {
  try {
    read();
  } catch (const voxplan::Error&) {
  }
  return 0;
}

}  // namespace voxplan::fuzz
