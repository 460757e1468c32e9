#include "voxplan/planning/site/scenario.hpp"

#include <algorithm>

namespace voxplan::planning {

namespace {

std::string name_of(const BaseCell& c) {
  return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]";
}

}  // namespace

BaseRectangle default_base(const geometry::Configuration& target, std::int32_t margin) {
  if (target.empty()) return {{-margin, -margin}, {margin, margin}};
  const geometry::BoundingBox box = target.bounding_box();
  return {{box.min.x - margin, box.min.y - margin}, {box.max.x + margin, box.max.y + margin}};
}

BaseCell default_depot(const BaseRectangle& base) {
  const std::int64_t sum = std::int64_t{base.min.y} + base.max.y;
  return {base.min.x, static_cast<std::int32_t>(sum >= 0 ? sum / 2 : (sum - 1) / 2)};
}

Scenario make_scenario(std::string name, geometry::Configuration target,
                       std::optional<BaseRectangle> base, std::optional<BaseCell> depot,
                       std::vector<BaseCell> endpoints) {
  Scenario scenario;
  scenario.name = std::move(name);
  scenario.base = base ? *base : default_base(target);
  if (scenario.base.min.x > scenario.base.max.x || scenario.base.min.y > scenario.base.max.y) {
    throw InvalidScenario("base min " + name_of(scenario.base.min) + " exceeds max " +
                          name_of(scenario.base.max));
  }
  for (const geometry::Cell& c : target.cells()) {
    if (c.z == 1 && !scenario.base.contains(c.x, c.y)) {
      throw InvalidScenario("voxel " + geometry::to_string(c) +
                            " stands at z = 1 outside the base");
    }
  }
  scenario.depot = depot ? *depot : default_depot(scenario.base);
  scenario.base_given = base.has_value();
  scenario.depot_given = depot.has_value();
  auto check_site = [&](const BaseCell& cell, const std::string& what) {
    if (!scenario.base.contains(cell.x, cell.y)) {
      throw InvalidScenario(what + " " + name_of(cell) + " is not on the base");
    }
    if (target.contains({cell.x, cell.y, 1})) {
      throw InvalidScenario(what + " " + name_of(cell) + " is covered by a voxel");
    }
  };
  check_site(scenario.depot, "depot");
  for (std::size_t i = 0; i < endpoints.size(); ++i) {
    check_site(endpoints[i], "endpoint");
    if (endpoints[i] == scenario.depot) {
      throw InvalidScenario("endpoint " + name_of(endpoints[i]) + " is the depot");
    }
    if (std::find(endpoints.begin(), endpoints.begin() + static_cast<std::ptrdiff_t>(i),
                  endpoints[i]) != endpoints.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw InvalidScenario("endpoint " + name_of(endpoints[i]) + " is listed twice");
    }
  }
  scenario.endpoints = std::move(endpoints);
  scenario.target = std::move(target);
  return scenario;
}

Scenario scenario_from_grid_cells(std::string name, std::vector<geometry::Cell> cells,
                                  GridMapping mapping) {
  if (cells.empty()) throw InvalidScenario("the configuration is empty (no voxels)");
  std::int64_t lowest = cells.front().z;
  for (const geometry::Cell& c : cells) lowest = std::min<std::int64_t>(lowest, c.z);
  const std::int64_t shift = 1 - lowest;
  for (geometry::Cell& c : cells) {
    const std::int64_t z = c.z + shift;
    if (z > geometry::kMaxCoordinate) {
      throw geometry::InvalidConfiguration("voxel " + geometry::to_string(c) +
                                           " lies too high once the lowest layer is z = 1");
    }
    c.z = static_cast<std::int32_t>(z);
  }
  mapping.offset.z += static_cast<std::int32_t>(shift);
  Scenario scenario = make_scenario(std::move(name), geometry::Configuration(std::move(cells)));
  scenario.grid = mapping;
  return scenario;
}

}  // namespace voxplan::planning
