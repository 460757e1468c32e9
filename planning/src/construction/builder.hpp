// The builder of plan_construction (not API): teams placing voxels one at a time.
#pragma once

#include "voxplan/planning/construction/construction.hpp"

namespace voxplan::planning::detail {

/// plan_construction's work once its options are checked (docs/robot-model.md, "Construction by
/// teams").
ConstructionResult build_with_teams(const Scenario& scenario, const ConstructionOptions& options);

}  // namespace voxplan::planning::detail
