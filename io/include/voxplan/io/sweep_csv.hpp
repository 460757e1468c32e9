// The sweep CSV (docs/formats.md, "Sweep CSV"): one row per build of `voxplan sweep`.
#pragma once

#include <ostream>
#include <vector>

#include "voxplan/planning/construction/sweep.hpp"

namespace voxplan::io {

/// Writes the header `scenario,order,teams,makespan,baseline,lower_bound,planning_seconds,depots,
/// seed,claims` and one row per result that was built (runs that could not be built have no row).
/// `scenarios` are the sweep's, indexed by SweepRun::scenario. @returns the rows written.
/// O(results).
std::size_t write_sweep_csv(std::ostream& out, const std::vector<planning::Scenario>& scenarios,
                            const std::vector<planning::SweepResult>& results);

}  // namespace voxplan::io
