// Test helper: a construction result checked through the independent plan verifier and the bounds.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace voxplan::testing {

/// Expects `r`, a build of `s`, to be a valid plan placing every voxel, no faster than its lower
/// bound, with robots home no earlier than the last placement.
inline void expect_valid_build(const planning::Scenario& s, const planning::ConstructionResult& r,
                               const std::string& what) {
  const planning::PlanVerdict verdict = planning::verify_plan(r.site, r.plan);
  ASSERT_TRUE(verdict) << what << ": " << verdict.message;
  std::size_t placed = 0;
  for (const planning::PlanEvent& e : r.plan.events) placed += e.type == planning::PlanEvent::place;
  EXPECT_EQ(placed, s.target.size()) << what;
  EXPECT_GE(r.build_time, r.bounds.lower()) << what;
  EXPECT_GE(r.plan.makespan, r.build_time) << what;
}

}  // namespace voxplan::testing
