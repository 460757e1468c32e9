#include "voxplan/planning/construction/construction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "../detail/names.hpp"
#include "builder.hpp"

namespace voxplan::planning {

namespace {
constexpr std::array<std::pair<WayHome, std::string_view>, 4> kWayHomeNames{
    {{WayHome::joint, "joint"},
     {WayHome::separate, "separate"},
     {WayHome::yield, "yield"},
     {WayHome::automatic, "auto"}}};
}  // namespace

std::string_view to_string(WayHome way) { return detail::name_in(kWayHomeNames, way); }
std::optional<WayHome> way_home_named(std::string_view name) {
  return detail::value_in(kWayHomeNames, name);
}

ConstructionResult plan_construction(const Scenario& scenario, const ConstructionOptions& options) {
  if (options.teams == 0) throw std::invalid_argument("a build needs at least one team");
  if (options.yield_hold < 0 || options.yield_hold > kMaxPacingSteps)
    throw std::invalid_argument("yield_hold must be in [0, " + std::to_string(kMaxPacingSteps) +
                                "], not " + std::to_string(options.yield_hold));
  if (options.relay_moves < 0 || options.relay_moves > kMaxRelayMoves)
    throw std::invalid_argument("relay_moves must be in [0, " + std::to_string(kMaxRelayMoves) +
                                "], not " + std::to_string(options.relay_moves));
  if (options.order == OrderKind::sorted) sorted_build_order(scenario.target);  // refuse early
  std::vector<std::size_t> stalled;
  for (ConstructionOptions attempt = options;;
       attempt.teams = std::max<std::size_t>(1, attempt.teams * 3 / 4)) {
    try {
      ConstructionResult result = detail::build_with_teams(scenario, attempt);
      result.teams = attempt.teams;
      result.stalled_team_counts = std::move(stalled);
      return result;
    } catch (const BuildStalled&) {
      // With robot stops a stall is theirs to report: fewer teams would stop other robots.
      if (!options.fewer_teams_on_stall || attempt.teams == 1 || !options.robot_stops.empty())
        throw;
      stalled.push_back(attempt.teams);
    }
  }
}

WayHome way_home_for(const ConstructionOptions& options, std::size_t voxels) {
  if (options.way_home != WayHome::automatic) return options.way_home;
  return voxels >= kYieldingVoxels ? WayHome::yield : WayHome::separate;
}

graphs::SliceSeed slice_seed_for(const ConstructionOptions& options, std::size_t depots) {
  if (options.slice_seed != graphs::SliceSeed::automatic) return options.slice_seed;
  return depots >= 2 ? graphs::SliceSeed::automatic : graphs::SliceSeed::first;
}

std::int64_t claim_spacing_for(const ConstructionOptions& options) {
  if (options.claim_spacing) return *options.claim_spacing;
  return options.teams >= kSpacedTeams ? 1 : 0;
}

TeamChoice choose_teams(const Scenario& scenario, std::size_t asked, const Timings& timings,
                        double useful_factor) {
  TeamChoice choice;
  choice.teams = std::max<std::size_t>(1, asked);
  if (const std::optional<std::size_t> robots = endpoint_capacity(scenario)) {
    const std::size_t room = std::max<std::size_t>(1, *robots / 2);  // two SOLL-Es a team
    if (room < choice.teams) {
      choice.teams = room;
      choice.limit = TeamChoice::Limit::endpoints;
      choice.held_back = (scenario.endpoints.empty() ? "the given base's rim holds endpoints for "
                                                     : "the scenario lists endpoints for ") +
                         std::to_string(room) + (room == 1 ? " team" : " teams");
    }
  }
  if (useful_factor > 0 && !scenario.target.empty()) {
    const BuildTimeBounds one = build_time_bounds(scenario, {}, 1, timings);
    const double k_star =
        static_cast<double>(one.work) / static_cast<double>(std::max<std::int64_t>(1, one.depot));
    choice.depot_binds_from = k_star;
    const auto useful = static_cast<std::size_t>(std::max(1.0, std::ceil(useful_factor * k_star)));
    if (useful < choice.teams) {
      choice.teams = useful;
      choice.limit = TeamChoice::Limit::depots;
      char text[160];
      std::snprintf(text, sizeof text,
                    "beyond about %zu teams the %s the build, not the teams (k* = %.1f)", useful,
                    scenario.depots.size() == 1 ? "depot binds" : "depots bind", k_star);
      choice.held_back = text;
    }
  }
  return choice;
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

namespace voxplan::planning {

PlanAsAsked plan_as_asked(const Scenario& scenario, ConstructionOptions options,
                          double useful_factor) {
  // choose_teams takes at least one team, so no teams asked for is refused here.
  if (options.teams == 0) throw std::invalid_argument("teams must be at least 1");
  PlanAsAsked out;
  out.choice = choose_teams(scenario, options.teams, options.model.timings, useful_factor);
  options.teams = out.choice.teams;
  options.fewer_teams_on_stall = true;
  out.result = plan_construction(scenario, options);
  return out;
}

}  // namespace voxplan::planning
