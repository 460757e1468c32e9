// The base of every error voxplan's libraries throw for their input (docs/formats.md, "Errors").
//
// It lives in geometry/, the library every other one links, so a caller — the CLI, a binding, a
// CAD plug-in — catches one type (`voxplan::Error`) for anything that is the input's fault or the
// planner's limit, and lets std::logic_error (a bug) through. Messages say what is wrong in the
// library's terms (voxels, cells, teams); they never name a command-line flag.
#pragma once

#include <stdexcept>
#include <string>

namespace voxplan {

/// Thrown by the libraries for input they refuse and for work they cannot finish; `what()` is one
/// line. Each kind of refusal has its own derived type (geometry::InvalidConfiguration,
/// graphs::UnbuildableConfiguration, planning::InvalidScenario, io::FormatError, ...).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown out of a long call (voxelising, planning) when its caller asked it to stop: a progress
/// callback of the call throws it (the Python module and the C API do when their caller's callback
/// says stop). The call leaves nothing half done behind: no output is written.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
  using Error::Error;
};

}  // namespace voxplan
