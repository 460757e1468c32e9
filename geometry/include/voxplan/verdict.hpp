// The one shape of every verifier's answer (graphs::verify_order, planning::verify_plan).
#pragma once

#include <string>

namespace voxplan {

/// The verdict of an independent verifier: valid, or the first fault it found. `Fault` is an enum
/// of the rules the verifier checks, with a `none` value; derived verdicts add where the fault is.
/// Converts to true when valid.
template <class Fault>
struct Verdict {
  Fault fault = Fault::none;
  /// One line naming the fault and where it is; empty when valid.
  std::string message;
  explicit operator bool() const { return fault == Fault::none; }
};

}  // namespace voxplan
