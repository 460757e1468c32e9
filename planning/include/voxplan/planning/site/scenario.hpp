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
/// The largest base make_scenario accepts, in cells (2048 x 2048): the planners hold the base's
/// columns densely, and a base of 2·10^6 x 2·10^6 cells from a file ran out of memory.
inline constexpr std::int64_t kMaxBaseCells = std::int64_t{1} << 22;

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
  /// The mesh was y-up and voxelised turned z-up ((x, y, z) -> (x, -z, y)): a point p of the grid's
  /// frame is (p.x, p.z, -p.y) in the mesh's.
  bool y_up = false;
};

/// A scenario: what to build and where.
struct Scenario {
  std::string name;
  geometry::Configuration target;
  BaseRectangle base;
  /// The spots where cargo robots get a voxel loaded (base cells, at least one, pairwise distinct);
  /// the paper has one (§I), real sites may feed voxels at several.
  std::vector<BaseCell> depots;
  /// Robot endpoints given by the user (base cells), used in this order (given_endpoints); empty
  /// means "choose them" along the base's rim (rim_endpoints).
  std::vector<BaseCell> endpoints;
  /// Set when the target was imported from a voxel file or a mesh.
  std::optional<GridMapping> grid;
  /// True when the base and the depots were given rather than defaulted (planners may then grow a
  /// default site to make room for more robots, never a given one; default depots move with it).
  bool base_given = false;
  bool depots_given = false;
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

/// The base cells of the base's outermost ring, in order around it: along min.y from min.x, up
/// max.x, back along max.y, down min.x. O(perimeter).
std::vector<BaseCell> rim_cells(const BaseRectangle& base);

/// How far outside the target's footprint default depots stand when there are several: one free
/// cell between a depot and the target's bounding box (docs/robot-model.md, "Several depots").
inline constexpr std::int32_t kDepotGap = 2;

/// `count` default depots. One: the default depot, on the rim (the paper's). Several: spread on a
/// ring kDepotGap cells out from the target's bounding box seen from above (kept one cell inside
/// the rim; where the base is too tight for that ring to clear the target, the ring just inside
/// the rim): the ring cell nearest the default depot, then every perimeter / count ring cells on
/// from it (two face each other across the target, four sit on its four sides). Near the target,
/// so the cargo robots' trips stay short however far the base grows for the robots.
/// @throws InvalidScenario if the ring has fewer than `count` cells. O(perimeter).
std::vector<BaseCell> default_depots(const BaseRectangle& base,
                                     const geometry::Configuration& target, std::size_t count);

/// The scenario with `count` default depots instead of its defaulted one (docs/robot-model.md,
/// "Several depots"). @throws InvalidScenario if the scenario lists its own depots, or a default
/// depot would stand under a voxel. O(perimeter).
Scenario with_default_depots(Scenario scenario, std::size_t count);

/// Builds a scenario, filling the defaults for what is not given (no depots: the default depot),
/// and checks the site: min <= max on the base, at most kMaxBaseCells cells; every voxel at z = 1
/// stands on the base; the depots and the endpoints lie on the base, are not covered by a voxel at
/// z = 1, and are pairwise distinct. @throws InvalidScenario naming the first problem. O(n + k^2)
/// for k depots and endpoints.
Scenario make_scenario(std::string name, geometry::Configuration target,
                       std::optional<BaseRectangle> base = std::nullopt,
                       std::vector<BaseCell> depots = {}, std::vector<BaseCell> endpoints = {});

}  // namespace voxplan::planning
