// The site a build or a delivery run happens on (docs/robot-model.md, "The site"): room for the
// robots' dedicated endpoints, and the stances from which robots load at the depot, hand a voxel
// off and hold it in place. Shared by construction/ and deliveries/.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "voxplan/error.hpp"
#include "voxplan/planning/model/pose_graph.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::planning {

/// Thrown when a scenario is not well-formed for the robots asked for (docs/robot-model.md).
class IllFormedScenario : public Error {
 public:
  using Error::Error;
};

/// How many SOLL-Es the site can give dedicated endpoints to: as many as the scenario lists, or
/// with a given base as many as its rim holds (rim_endpoints); nullopt for a defaulted base, which
/// grows to hold any number (site_for_robots). O(base perimeter + n).
std::optional<std::size_t> endpoint_capacity(const Scenario& scenario);

/// The dedicated endpoints of `count` SOLL-Es: flat stances on the outermost ring of the base,
/// two base cells each, kept two cells away from the depot and from each other's cells, so every
/// robot leaves its endpoint inwards and no endpoint lies on another robot's way.
/// @throws IllFormedScenario if the ring is too short for `count` robots. O(base perimeter).
std::vector<Stance> rim_endpoints(const Scenario& scenario, const Structure& structure,
                                  std::size_t count);

/// The endpoints the scenario lists, as SOLL-E stances, for the first `count` of them in the
/// order listed: a flat stance with one foot on the listed base cell and the other on the
/// face-adjacent base cell farthest from the structure's footprint (ties: +x, -x, +y, -y) that is
/// not the depot, not listed, not taken by an earlier endpoint and not covered by a voxel. The
/// user's placement is trusted: unlike rim endpoints, these may stand in other robots' way.
/// @throws IllFormedScenario if fewer than `count` are listed or one has no free cell beside it.
/// O(count · listed).
std::vector<Stance> given_endpoints(const Scenario& scenario, const Structure& structure,
                                    std::size_t count);

/// The robots' endpoints: the scenario's own (given_endpoints) if it lists any, else rim_endpoints.
std::vector<Stance> robot_endpoints(const Scenario& scenario, const Structure& structure,
                                    std::size_t count);

/// The scenario with room for `robots` endpoints: a defaulted base (and depot) is grown, margin by
/// margin, until its rim holds them; a given base, or a scenario that lists its endpoints, is kept
/// as it is. @throws IllFormedScenario if it cannot hold them. O(margins tried · base area).
Scenario site_for_robots(const Scenario& scenario, std::size_t robots);

/// The loading stances: those with a foot on the depot's top face. O(1).
std::vector<Stance> depot_stances(const Structure& structure, const BaseCell& depot,
                                  const SolleModel& model);

/// The loading stances of every depot of `site`, by depot.
/// @throws IllFormedScenario naming a depot no SOLL-E can stand on. O(depots).
std::vector<std::vector<Stance>> site_loading_stances(const Scenario& site,
                                                      const Structure& structure,
                                                      const SolleModel& model);

/// The hand-off stances next to `cell`: stances with an outside cell face-adjacent to it (and not
/// covering it). O(1).
std::vector<Stance> handoff_stances(const Structure& structure, const geometry::Cell& cell,
                                    const SolleModel& model);

/// The stances from which a crane can put a voxel into the empty cell `cell`: those with a cell
/// face-adjacent to it (and not covering it), and those with a foot edge-adjacent to a foothold
/// whose outside cell is `cell` — the crane swings the voxel in as it would swing that foot.
/// The second kind is what makes convex corners buildable: a corner voxel whose neighbours in its
/// layer stand already has no empty face-neighbour next to the structure (docs/robot-model.md).
/// Sorted, without duplicates. O(1).
std::vector<Stance> crane_stances(const Structure& structure, const geometry::Cell& cell,
                                  const SolleModel& model);

}  // namespace voxplan::planning
