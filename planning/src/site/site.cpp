#include "voxplan/planning/site/site.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <tuple>

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;

namespace {

constexpr Direction kUp = Direction::plus_z;

// The base cells of the outermost ring, in order around the rectangle.
std::vector<Cell> ring(const BaseRectangle& b) {
  std::vector<Cell> cells;
  for (const BaseCell& c : rim_cells(b)) cells.push_back({c.x, c.y, 0});
  return cells;
}

}  // namespace

namespace {

// Up to `count` rim endpoints, in order around the ring.
std::vector<Stance> rim_slots(const Scenario& scenario, const Structure& structure,
                              std::size_t count) {
  const std::vector<Cell> cells = ring(scenario.base);
  std::vector<Stance> endpoints;
  auto usable = [&](const Cell& c) {
    const bool off_depots = std::all_of(
        scenario.depots.begin(), scenario.depots.end(),
        [&](const BaseCell& d) { return std::abs(c.x - d.x) + std::abs(c.y - d.y) > 2; });
    return off_depots && structure.is_foothold({c, kUp});
  };
  // Two ring cells per endpoint, then one left free.
  for (std::size_t i = 0; i + 1 < cells.size() && endpoints.size() < count;) {
    if (usable(cells[i]) && usable(cells[i + 1])) {
      endpoints.push_back(Stance::of({cells[i], kUp}, {cells[i + 1], kUp}));
      i += 3;
    } else {
      ++i;
    }
  }
  return endpoints;
}

// The structure of the finished target on the scenario's base.
Structure finished(const Scenario& scenario) {
  Structure structure(scenario);
  for (const Cell& c : scenario.target.cells()) structure.place(c);
  return structure;
}

}  // namespace

std::vector<Stance> rim_endpoints(const Scenario& scenario, const Structure& structure,
                                  std::size_t count) {
  std::vector<Stance> endpoints = rim_slots(scenario, structure, count);
  if (endpoints.size() < count) {
    throw IllFormedScenario("the base's rim holds " + std::to_string(endpoints.size()) +
                            " robot endpoints, " + std::to_string(count) +
                            " robots need a larger base");
  }
  return endpoints;
}

std::optional<std::size_t> endpoint_capacity(const Scenario& scenario) {
  if (!scenario.endpoints.empty()) return scenario.endpoints.size();
  if (!scenario.base_given) return std::nullopt;
  return rim_slots(scenario, finished(scenario), std::numeric_limits<std::size_t>::max()).size();
}

std::vector<Stance> given_endpoints(const Scenario& scenario, const Structure& structure,
                                    std::size_t count) {
  const std::vector<BaseCell>& given = scenario.endpoints;
  if (given.size() < count) {
    throw IllFormedScenario("the scenario lists " + std::to_string(given.size()) +
                            " robot endpoints, " + std::to_string(count) + " robots need one each");
  }
  // Cells no second foot may take: the depot, every listed endpoint, partners already chosen.
  std::vector<BaseCell> taken(given.begin(), given.end());
  taken.insert(taken.end(), scenario.depots.begin(), scenario.depots.end());
  const auto footprint = scenario.target.bounding_box();
  // Twice the distance of a base cell's centre from the footprint's centre (L1, in half cells).
  auto outwards = [&](const BaseCell& c) {
    if (scenario.target.empty()) return 0;
    return std::abs(2 * c.x - footprint.min.x - footprint.max.x) +
           std::abs(2 * c.y - footprint.min.y - footprint.max.y);
  };
  std::vector<Stance> endpoints;
  for (std::size_t i = 0; i < count; ++i) {
    const BaseCell e = given[i];
    std::array<BaseCell, 4> around{
        {{e.x + 1, e.y}, {e.x - 1, e.y}, {e.x, e.y + 1}, {e.x, e.y - 1}}};
    std::stable_sort(around.begin(), around.end(), [&](const BaseCell& a, const BaseCell& b) {
      return outwards(a) > outwards(b);
    });
    // A base cell's top a robot may stand on for the whole build: not under a voxel to come.
    auto standing = [&](const BaseCell& c) {
      return structure.is_foothold({{c.x, c.y, 0}, kUp}) &&
             !scenario.target.contains({c.x, c.y, 1});
    };
    const auto partner = std::find_if(around.begin(), around.end(), [&](const BaseCell& c) {
      return standing(c) && std::find(taken.begin(), taken.end(), c) == taken.end();
    });
    if (!standing(e) || partner == around.end()) {
      throw IllFormedScenario("endpoint [" + std::to_string(e.x) + ", " + std::to_string(e.y) +
                              "] has no free base cell beside it for a SOLL-E's second foot");
    }
    taken.push_back(*partner);
    endpoints.push_back(Stance::of({{e.x, e.y, 0}, kUp}, {{partner->x, partner->y, 0}, kUp}));
  }
  return endpoints;
}

std::vector<Stance> robot_endpoints(const Scenario& scenario, const Structure& structure,
                                    std::size_t count) {
  return scenario.endpoints.empty() ? rim_endpoints(scenario, structure, count)
                                    : given_endpoints(scenario, structure, count);
}

Scenario site_for_robots(const Scenario& scenario, std::size_t robots) {
  if (!scenario.endpoints.empty()) {  // the user placed the robots: the site stays as given
    given_endpoints(scenario, finished(scenario), robots);
    return scenario;
  }
  for (std::int32_t margin = kDefaultBaseMargin;; ++margin) {
    Scenario site = scenario;
    if (!scenario.base_given) {
      site.base = default_base(scenario.target, margin);
      if (!scenario.depots_given)
        site.depots = default_depots(site.base, site.target, scenario.depots.size());
    }
    try {
      rim_endpoints(site, finished(site), robots);
      return site;
    } catch (const IllFormedScenario&) {
      if (scenario.base_given || margin > 4096) throw;
    }
  }
}

std::vector<Stance> depot_stances(const Structure& structure, const BaseCell& depot,
                                  const SolleModel& model) {
  const Face top{{depot.x, depot.y, 0}, kUp};
  std::vector<Stance> result;
  if (!structure.is_foothold(top)) return result;
  for (const auto& [g, kind] : adjacent_footholds(structure, top, model))
    result.push_back(Stance::of(top, g));
  return result;
}

std::vector<std::vector<Stance>> site_loading_stances(const Scenario& site,
                                                      const Structure& structure,
                                                      const SolleModel& model) {
  std::vector<std::vector<Stance>> loading;
  for (const BaseCell& d : site.depots) {
    loading.push_back(depot_stances(structure, d, model));
    if (loading.back().empty()) {
      throw IllFormedScenario(site.depots.size() == 1
                                  ? std::string("no SOLL-E can stand on the depot")
                                  : "no SOLL-E can stand on depot [" + std::to_string(d.x) + ", " +
                                        std::to_string(d.y) + "]");
    }
  }
  return loading;
}

std::vector<Stance> handoff_stances(const Structure& structure, const Cell& cell,
                                    const SolleModel& model) {
  std::vector<Stance> result;
  for (const Direction side : geometry::kDirections) {
    const Cell beside = geometry::neighbour(cell, side);
    for (const Direction d : geometry::kDirections) {
      const Face f{geometry::neighbour(beside, geometry::opposite(d)),
                   d};  // a foot whose outside is `beside`
      if (!structure.is_foothold(f)) continue;
      for_each_adjacent_foothold(structure, f, model, [&](const Face& g, Adjacency) {
        const Stance s = Stance::of(f, g);
        if (cells_of(s).contains(cell)) return;
        if (std::find(result.begin(), result.end(), s) == result.end()) result.push_back(s);
      });
    }
  }
  return result;
}

std::vector<Stance> crane_stances(const Structure& structure, const Cell& cell,
                                  const SolleModel& model) {
  std::vector<Stance> result = handoff_stances(structure, cell, model);
  auto covers = [&](const Face& f) { return f.outside() == cell; };
  for (const Direction side : geometry::kDirections) {
    // g: a face whose outside cell is `cell` — where a swung foot would land.
    const Face g{geometry::neighbour(cell, geometry::opposite(side)), side};
    if (!structure.is_foothold(g)) continue;
    for_each_adjacent_foothold(structure, g, model, [&](const Face& kept, Adjacency) {
      if (covers(kept)) return;
      for_each_adjacent_foothold(structure, kept, model, [&](const Face& other, Adjacency) {
        if (!covers(other)) result.push_back(Stance::of(kept, other));
      });
    });
  }
  std::sort(result.begin(), result.end(), [](const Stance& a, const Stance& b) {
    return std::tie(a.a.cell, a.a.normal, a.b.cell, a.b.normal) <
           std::tie(b.a.cell, b.a.normal, b.b.cell, b.b.normal);
  });
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

}  // namespace voxplan::planning
