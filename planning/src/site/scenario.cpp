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

std::vector<BaseCell> rim_cells(const BaseRectangle& b) {
  std::vector<BaseCell> cells;
  for (std::int32_t x = b.min.x; x <= b.max.x; ++x) cells.push_back({x, b.min.y});
  for (std::int32_t y = b.min.y + 1; y <= b.max.y; ++y) cells.push_back({b.max.x, y});
  for (std::int32_t x = b.max.x - 1; x >= b.min.x && b.max.y > b.min.y; --x)
    cells.push_back({x, b.max.y});
  for (std::int32_t y = b.max.y - 1; y > b.min.y && b.max.x > b.min.x; --y)
    cells.push_back({b.min.x, y});
  return cells;
}

std::vector<BaseCell> default_depots(const BaseRectangle& base,
                                     const geometry::Configuration& target, std::size_t count) {
  const BaseCell first = default_depot(base);
  if (count <= 1) return {first};
  // The ring the depots stand on: kDepotGap cells out from the target's footprint (its bounding
  // box seen from above), kept one cell inside the rim so that the rim keeps its endpoint slots.
  // Where the base is too tight for that ring to clear the target, the ring is the one just
  // inside the rim.
  BaseRectangle ring = base;
  const bool roomy = base.max.x - base.min.x >= 2 && base.max.y - base.min.y >= 2;
  if (roomy) ring = {{base.min.x + 1, base.min.y + 1}, {base.max.x - 1, base.max.y - 1}};
  if (!target.empty() && roomy) {
    const geometry::BoundingBox box = target.bounding_box();
    const BaseRectangle near{
        {std::max(ring.min.x, box.min.x - kDepotGap), std::max(ring.min.y, box.min.y - kDepotGap)},
        {std::min(ring.max.x, box.max.x + kDepotGap), std::min(ring.max.y, box.max.y + kDepotGap)}};
    const bool clears = near.min.x < box.min.x && near.min.y < box.min.y &&
                        near.max.x > box.max.x && near.max.y > box.max.y;
    if (clears) ring = near;
  }
  const std::vector<BaseCell> cells = rim_cells(ring);
  if (cells.size() < count) {
    throw InvalidScenario("the base's rim has " + std::to_string(cells.size()) +
                          " cells, too few for " + std::to_string(count) + " depots");
  }
  // The first depot on the ring across from the paper's default one (on the rim, mid -x side).
  std::size_t at = 0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    auto distance = [&](const BaseCell& c) {
      return std::abs(std::int64_t{c.x} - first.x) + std::abs(std::int64_t{c.y} - first.y);
    };
    if (distance(cells[i]) < distance(cells[at])) at = i;
  }
  std::vector<BaseCell> depots;
  for (std::size_t k = 0; k < count; ++k)
    depots.push_back(cells[(at + k * cells.size() / count) % cells.size()]);
  return depots;
}

Scenario with_default_depots(Scenario scenario, std::size_t count) {
  if (scenario.depots_given)
    throw InvalidScenario(
        "the scenario lists its own depots; default depots are for those that do not");
  if (count == 0) throw InvalidScenario("a site needs at least one depot");
  scenario.depots = default_depots(scenario.base, scenario.target, count);
  for (const BaseCell& d : scenario.depots) {
    if (scenario.target.contains({d.x, d.y, 1}))
      throw InvalidScenario("default depot " + name_of(d) + " is covered by a voxel");
  }
  return scenario;
}

Scenario make_scenario(std::string name, geometry::Configuration target,
                       std::optional<BaseRectangle> base, std::vector<BaseCell> depots,
                       std::vector<BaseCell> endpoints) {
  Scenario scenario;
  scenario.name = std::move(name);
  scenario.base = base ? *base : default_base(target);
  if (scenario.base.min.x > scenario.base.max.x || scenario.base.min.y > scenario.base.max.y) {
    throw InvalidScenario("base min " + name_of(scenario.base.min) + " exceeds max " +
                          name_of(scenario.base.max));
  }
  const std::int64_t base_cells = (std::int64_t{scenario.base.max.x} - scenario.base.min.x + 1) *
                                  (std::int64_t{scenario.base.max.y} - scenario.base.min.y + 1);
  if (base_cells > kMaxBaseCells) {
    throw InvalidScenario("the base " + name_of(scenario.base.min) + " - " +
                          name_of(scenario.base.max) + " has " + std::to_string(base_cells) +
                          " cells, more than the limit of " + std::to_string(kMaxBaseCells));
  }
  for (const geometry::Cell& c : target.cells()) {
    if (c.z == 1 && !scenario.base.contains(c.x, c.y)) {
      throw InvalidScenario("voxel " + geometry::to_string(c) +
                            " stands at z = 1 outside the base");
    }
  }
  scenario.depots_given = !depots.empty();
  scenario.depots = depots.empty() ? std::vector<BaseCell>{default_depot(scenario.base)} : depots;
  scenario.base_given = base.has_value();
  auto check_site = [&](const BaseCell& cell, const std::string& what) {
    if (!scenario.base.contains(cell.x, cell.y)) {
      throw InvalidScenario(what + " " + name_of(cell) + " is not on the base");
    }
    if (target.contains({cell.x, cell.y, 1})) {
      throw InvalidScenario(what + " " + name_of(cell) + " is covered by a voxel");
    }
  };
  for (std::size_t i = 0; i < scenario.depots.size(); ++i) {
    const BaseCell& d = scenario.depots[i];
    check_site(d, "depot");
    if (std::find(scenario.depots.begin(), scenario.depots.begin() + static_cast<std::ptrdiff_t>(i),
                  d) != scenario.depots.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw InvalidScenario("depot " + name_of(d) + " is listed twice");
    }
  }
  for (std::size_t i = 0; i < endpoints.size(); ++i) {
    check_site(endpoints[i], "endpoint");
    if (std::find(scenario.depots.begin(), scenario.depots.end(), endpoints[i]) !=
        scenario.depots.end()) {
      throw InvalidScenario("endpoint " + name_of(endpoints[i]) + " is a depot");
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
