#include "voxplan/planning/construction/construction.hpp"

#include <stdexcept>

#include "builder.hpp"

namespace voxplan::planning {

ConstructionResult plan_construction(const Scenario& scenario, const ConstructionOptions& options) {
  if (options.teams == 0) throw std::invalid_argument("a build needs at least one team");
  if (options.order == OrderKind::sorted) sorted_build_order(scenario.target);  // refuse early
  return detail::build_with_teams(scenario, options);
}

double paper_baseline_steps(std::int64_t single_team_sorted, std::size_t teams) {
  return static_cast<double>(single_team_sorted) / static_cast<double>(teams);
}

PaperBaseline paper_baseline(const Scenario& scenario, const ConstructionOptions& options,
                             const ConstructionResult& built) {
  PaperBaseline baseline;
  if (options.order == OrderKind::sorted && options.teams == 1) {
    baseline.steps = static_cast<double>(built.build_time);
    return baseline;
  }
  ConstructionOptions single = options;
  single.teams = 1;
  single.order = OrderKind::sorted;
  try {
    baseline.steps =
        paper_baseline_steps(plan_construction(scenario, single).build_time, options.teams);
  } catch (const SortedOrderCannotBuild& e) {
    baseline.unavailable = e.what();
  }
  return baseline;
}

}  // namespace voxplan::planning
