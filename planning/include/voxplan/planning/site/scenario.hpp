// A construction scenario: the target configuration and the site it is built on (base, depot,
// robot endpoints), with the documented defaults that make any voxel set plannable.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "voxplan/error.hpp"
#include "voxplan/geometry/configuration.hpp"

namespace voxplan::planning {

/// A cell of the base plane, by its (x, y); the base cell itself is (x, y, 0).
struct BaseCell {
  std::int32_t x = 0;
  std::int32_t y = 0;
  friend constexpr bool operator==(const BaseCell&, const BaseCell&) = default;
};

/// The prebuilt base: the rectangle of cells [min.x, max.x] x [min.y, max.y] at z = 0, inclusive.
struct BaseRectangle {
  BaseCell min;
  BaseCell max;
  bool contains(std::int32_t x, std::int32_t y) const {
    return x >= min.x && x <= max.x && y >= min.y && y <= max.y;
  }
};

/// Margin, in cells, by which the default base extends the structure's footprint on every side:
/// room for robots standing beside the structure and for their endpoints on the rim.
inline constexpr std::int32_t kDefaultBaseMargin = 4;

/// Thrown when a scenario's site is inconsistent; the message names the problem.
class InvalidScenario : public Error {
 public:
  using Error::Error;
};

/// Where the target's cells came from, so they map back to the source's coordinates: target cell
/// c is source grid cell c - offset, whose centre in source (mesh) coordinates is
/// origin + (c - offset + 1/2) * pitch. For voxel files, pitch 1 and origin 0.
struct GridMapping {
  geometry::Cell offset;
  double pitch = 1.0;
  std::array<double, 3> origin{0.0, 0.0, 0.0};
};

/// A scenario: what to build and where.
struct Scenario {
  std::string name;
  geometry::Configuration target;
  BaseRectangle base;
  /// The single spot where cargo robots get a voxel loaded (a base cell).
  BaseCell depot;
  /// Robot endpoints given by the user (base cells), used in this order (given_endpoints); empty
  /// means "choose them" along the base's rim (rim_endpoints).
  std::vector<BaseCell> endpoints;
  /// Set when the target was imported from a voxel file or a mesh.
  std::optional<GridMapping> grid;
  /// True when the base and the depot were given rather than defaulted (planners may then grow a
  /// default site to make room for more robots, never a given one).
  bool base_given = false;
  bool depot_given = false;
};

/// Places imported grid cells on the base: translates them along z so the lowest layer is z = 1,
/// and builds the scenario with the default site. The returned scenario's `grid` records the
/// translation. @throws geometry::InvalidConfiguration for duplicates or out-of-range cells;
/// InvalidScenario if `cells` is empty. O(n).
Scenario scenario_from_grid_cells(std::string name, std::vector<geometry::Cell> cells,
                                  GridMapping mapping = {});

/// The default base: the footprint (x, y bounding box) of `target` grown by `margin` on each side.
/// For an empty target, the square [-margin, margin]^2. O(n).
BaseRectangle default_base(const geometry::Configuration& target,
                           std::int32_t margin = kDefaultBaseMargin);

/// The default depot: the middle cell of the base's -x edge, (min.x, floor((min.y + max.y) / 2)).
BaseCell default_depot(const BaseRectangle& base);

/// Builds a scenario, filling the defaults for what is not given, and checks the site:
/// min <= max on the base; every voxel at z = 1 stands on the base; the depot and the endpoints lie
/// on the base, are not covered by a voxel at z = 1, and are pairwise distinct.
/// @throws InvalidScenario naming the first problem. O(n + k^2) for k endpoints.
Scenario make_scenario(std::string name, geometry::Configuration target,
                       std::optional<BaseRectangle> base = std::nullopt,
                       std::optional<BaseCell> depot = std::nullopt,
                       std::vector<BaseCell> endpoints = {});

}  // namespace voxplan::planning
