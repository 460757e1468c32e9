// Fuzz harness: the plan JSON reader, and the plan verifier on every plan that parses, against a
// fixed small scenario (fuzz/corpus/plan_json/ holds a valid plan for it, written by `voxplan
// plan`). The verifier must answer (valid or a fault) without trusting anything in the plan.
#include "voxplan/io/plan_json.hpp"

#include "harness.hpp"
#include "voxplan/io/scenario_json.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace {
// Also fuzz/plan_scenario.json, which the seed plan was made for.
constexpr const char* kScenario =
    R"({"name": "plan_scenario", "voxels": [[0,0,1],[1,0,1],[0,0,2]]})";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const voxplan::planning::Scenario scenario =
      voxplan::io::parse_scenario(kScenario, "plan_scenario.json");
  return voxplan::fuzz::refuse_or_accept([&] {
    const voxplan::planning::Plan plan =
        voxplan::io::parse_plan(voxplan::fuzz::as_text(data, size), "fuzz.plan.json");
    // Either mode: the seed is a construction; a mutated one may read as deliveries.
    voxplan::planning::PlanExpectations expected;
    (void)voxplan::planning::verify_plan(scenario, plan, expected);
    expected.mode = voxplan::planning::PlanMode::deliveries;
    (void)voxplan::planning::verify_plan(scenario, plan, expected);
  });
}
