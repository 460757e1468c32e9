#include "voxplan/planning/model/plan.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "../detail/names.hpp"

namespace voxplan::planning {

using detail::name_in;
using detail::value_in;

namespace {

// One table per enum: the value and its name.
constexpr std::array<std::pair<RobotKind, std::string_view>, 2> kKindNames{
    {{RobotKind::soll_e, "soll-e"}, {RobotKind::mmic_i, "mmic-i"}}};
constexpr std::array<std::pair<Role, std::string_view>, 4> kRoleNames{{{Role::cargo, "cargo"},
                                                                       {Role::crane, "crane"},
                                                                       {Role::bolter, "bolter"},
                                                                       {Role::free, "free"}}};
constexpr std::array<std::pair<PlanEvent::Type, std::string_view>, 6> kEventNames{
    {{PlanEvent::load, "load"},
     {PlanEvent::handoff, "handoff"},
     {PlanEvent::place, "place"},
     {PlanEvent::fail, "fail"},
     {PlanEvent::unload, "unload"},
     {PlanEvent::stop, "stop"}}};

}  // namespace

std::string_view to_string(RobotKind kind) { return name_in(kKindNames, kind); }
std::string_view to_string(Role role) { return name_in(kRoleNames, role); }
std::string_view to_string(PlanEvent::Type type) { return name_in(kEventNames, type); }
std::optional<RobotKind> robot_kind_named(std::string_view name) {
  return value_in(kKindNames, name);
}
std::optional<Role> role_named(std::string_view name) { return value_in(kRoleNames, name); }
std::optional<PlanEvent::Type> event_type_named(std::string_view name) {
  return value_in(kEventNames, name);
}

void finish_plan(Plan& plan) {
  for (const RobotTrajectory& r : plan.robots)
    plan.makespan = std::max<std::int64_t>(plan.makespan, static_cast<std::int64_t>(r.steps()) - 1);
  const auto length = static_cast<std::size_t>(plan.makespan) + 1;
  for (RobotTrajectory& r : plan.robots) r.resize(length);
  std::stable_sort(plan.events.begin(), plan.events.end(),
                   [](const PlanEvent& a, const PlanEvent& b) { return a.t < b.t; });
}

}  // namespace voxplan::planning
