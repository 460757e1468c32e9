// Building a structure with teams of robots (paper §III.C and §IV): each team — a cargo SOLL-E, a
// crane SOLL-E and a bolter MMIC-I — places voxels one at a time, following G_C (the paper's
// order) or the lexicographic (z, y, x) order, with every path planned by Multi-Label A*.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "voxplan/error.hpp"
#include "voxplan/graphs/build_order.hpp"
#include "voxplan/planning/construction/figures.hpp"
#include "voxplan/planning/construction/orders.hpp"
#include "voxplan/planning/model/plan.hpp"
#include "voxplan/planning/search/multi_label_astar.hpp"
#include "voxplan/planning/site/site.hpp"

namespace voxplan::planning {

/// Thrown when a build cannot be finished: no team can claim any voxel still to be built and
/// nothing will change (no placement is pending, no team's robots can be sent home), or, with every
/// voxel placed, some team's robots cannot get back to their endpoints. A limitation of the
/// planner, not of the input; the stress runs of docs/results.md found three stalls, each fixed
/// with a regression test.
class BuildStalled : public Error {
 public:
  BuildStalled(const std::string& message, std::size_t unclaimed)
      : Error(message), unclaimed_(unclaimed) {}
  /// Voxels not yet claimed when the build stalled (0 if robots could not get home).
  std::size_t unclaimed() const { return unclaimed_; }

 private:
  std::size_t unclaimed_;
};

/// A fault: robot `robot` stops for good at step `t` (docs/robot-model.md, "Faults").
struct RobotStop {
  RobotId robot = 0;
  std::int64_t t = 0;
};

/// The largest depot lead and claim-ahead (in steps) the CLI and the bindings accept.
inline constexpr std::int64_t kMaxPacingSteps = 1'000'000;

/// The largest claim spacing the CLI and the bindings accept.
inline constexpr std::int64_t kMaxClaimSpacing = 64;

/// The largest relay_moves (ConstructionOptions) accepted: a relay's receiving stances are found
/// by a breadth-first search that many moves deep, once for each claim.
inline constexpr std::int64_t kMaxRelayMoves = 16;
/// The team count from which ConstructionOptions::claim_spacing is 1 when left automatic
/// (measured: docs/results.md, "Claim spacing").
inline constexpr std::size_t kSpacedTeams = 64;

/// How a cargo robot's way home is planned (docs/robot-model.md, "The way home" and "Ways home
/// give way").
enum class WayHome : std::uint8_t {
  /// In the one search of the trip, to the depot, the hand-off and home (the planner before
  /// 2026-12-22).
  joint,
  /// The trip's search ends where the hand-off does, and a search of its own plans the way home
  /// from there (the one search again if that finds none): a wait on the way home no longer makes
  /// the trip's search look at every equally short way to the depot and the hand-off first.
  separate,
  /// As separate, and ways home give way to placements. A voxel's cell closes, and a crane parks,
  /// only where no robot passes later, and what passed later was mostly a way home planned after a
  /// hand-off, which the robot's next trip would replace anyway. The ways home of other teams'
  /// robots that pass a placement's preferred crane stances (after the crane could be there) or
  /// its cell (after the crane could be at one) are released while the placement is planned, then
  /// planned again around it; if one cannot be, the placement is planned with them as they were.
  yield,
  /// yield for targets of kYieldingVoxels voxels or more, separate for smaller ones (way_home_for).
  automatic
};

inline constexpr std::array kWayHomes{WayHome::joint, WayHome::separate, WayHome::yield,
                                      WayHome::automatic};
/// The target size from which WayHome::automatic means yield: from there on ways home that give
/// way were measured to shorten the builds (by a fifth on a 4,000-voxel block, by half on the
/// 10^5-voxel block) and to plan no slower; below, the builds stay those of the paper's
/// configurations as docs/results.md measures them (docs/robot-model.md, "Ways home give way").
inline constexpr std::size_t kYieldingVoxels = 1000;

/// ConstructionOptions::yield_hold's default: of 0, 2, 4, 6 and 8 steps on the 10,240-voxel block
/// with 32 teams and four depots, 4 built shortest with fewest expansions; against 0 it was then
/// measured on blocks and the bunny of 3,148 to 20,250 voxels with 8 and 32 teams (docs/results.md,
/// "A way home that gives way stands still first").
inline constexpr std::int64_t kDefaultYieldHold = 4;

/// "joint", "separate", "yield" or "auto".
std::string_view to_string(WayHome way);

/// The way named `name`, or nullopt.
std::optional<WayHome> way_home_named(std::string_view name);

/// Options of `plan_construction`.
struct ConstructionOptions {
  std::size_t teams = 1;
  OrderKind order = OrderKind::paper;
  ClaimRule claims = ClaimRule::ready;
  /// Draws which rim endpoints each team gets; the plan is a function of the scenario, the options
  /// and this seed only.
  std::uint64_t seed = 1;
  RobotModel model;
  /// A search that fails within these limits is given up and its claim tried again later, so
  /// they are lower than a single request's default: `limits` for robots going to park or home,
  /// `trip_limits` for a cargo robot's trip (depot, hand-off, home), which seldom needs more than a
  /// few thousand expansions when it can be served at all (measured: docs/results.md).
  SearchLimits limits{100'000};
  SearchLimits trip_limits{20'000};
  /// As in DeliveryOptions: how far ahead of the depot freeing up a cargo robot may set out.
  std::int64_t depot_lead = 8;
  /// With ClaimRule::ready: a team may also claim a voxel whose earlier face-neighbours are all
  /// claimed but not yet placed, if the last of them is placed within this many steps; its
  /// hand-off waits for them (as ClaimRule::in_order's does). 0: only voxels ready now.
  std::int64_t claim_ahead = 0;
  /// Relays by choice: the crane takes the voxel min(relay_moves, d / 3) moves nearer the depots,
  /// d being its crane stances' moves from the depots' loading stances (if that is 2 or more),
  /// and carries it the rest of the way, so the cargo robot's trip is that much shorter each way
  /// (docs/robot-model.md, "Relays by choice"). Shortens builds where the teams bind (up to k*
  /// teams), not where the depots do. 0: a crane relays only where no hand-off is
  /// possible beside the voxel. In [0, kMaxRelayMoves].
  std::int64_t relay_moves = 0;
  /// With OrderKind::paper: where the BFS inside each slice of G_C's nodes starts
  /// (graphs::SliceSeed; the default: automatic, slice_seed_for).
  graphs::SliceSeed slice_seed = graphs::SliceSeed::automatic;
  /// How a cargo robot's way home is planned (WayHome; the default: automatic, way_home_for).
  WayHome way_home = WayHome::automatic;
  /// With WayHome::yield: a robot whose way home gives way to a placement stands where it is for
  /// this many steps from its release (where no one else holds its cells then), so the placement's
  /// paths, planned meanwhile, do not walk into it before it can step aside; then its way home is
  /// planned again from there. 0: it may be walked into at once, and its way home then mostly
  /// finds no way out, which plans the placement a second time with the ways home as they were
  /// (42 % of the placements of a 10,240-voxel block with 8 teams and one depot). In [0,
  /// kMaxPacingSteps] (docs/robot-model.md, "Ways home give way").
  std::int64_t yield_hold = kDefaultYieldHold;
  /// With ClaimRule::ready: teams keep apart. A team claims no voxel within this Chebyshev
  /// distance (the 26 cells around it for 1) of a voxel claimed (by any team, its own included)
  /// and not yet placed, and waits instead. Sites next to each other make each other's searches
  /// wait in the same few cells, and with many teams most of the planning time goes to trips
  /// that run out of budget there (docs/robot-model.md, "Claim spacing"). 0: no spacing (the
  /// paper's rule). nullopt: automatic, resolved by claim_spacing_for: 1 from kSpacedTeams teams
  /// on, else 0.
  std::optional<std::int64_t> claim_spacing;
  /// If a build with several teams stalls (BuildStalled), build again with three quarters of the
  /// teams (rounded down), until one builds or a single team stalls too; the result lists the team
  /// counts that stalled. Off: a stall throws (a sweep measures the team counts asked for).
  bool fewer_teams_on_stall = false;
  /// The fault model (docs/robot-model.md, "Faults"): each bolting fails with this probability,
  /// drawn with `seed` (an independent stream). A failed bolt leaves the voxel in the crane's grip;
  /// the crane carries it back to a depot and unloads it there, and the voxel is claimed again (by
  /// any team) from the step the bolt failed; if no path back can be found then, the team bolts
  /// again in place. 0 (the default) draws nothing: the build is the fault-free one. In [0, 0.9].
  double placement_failure_rate = 0;
  /// Robots that stop for good (docs/robot-model.md, "Faults"): from its step on the robot stands
  /// where it is, an obstacle; its team takes no more work, and what it had in hand that needs
  /// the stopped robot is given up (a voxel it carries is lost with it, one its partners carry goes
  /// back to a depot) and claimed by the other teams. What was planned after the step is planned
  /// again from the state then. A stop after the plan's end changes nothing. Each robot at most
  /// once; robots beyond the teams' are refused. A build with stops that stalls is not built again
  /// with fewer teams (fewer_teams_on_stall): the stall is reported.
  std::vector<RobotStop> robot_stops;
  /// If set, called after each claim with the voxels claimed so far and the target's size (a
  /// claim is planned in full, so claimed voxels are done planning), on the calling thread.
  std::function<void(std::size_t claimed, std::size_t total)> progress;
};

/// The claim spacing a build with `options` uses: `options.claim_spacing` if set, else 1 from
/// kSpacedTeams teams on and 0 below. O(1).
std::int64_t claim_spacing_for(const ConstructionOptions& options);

/// The slice seed a build on a site with `depots` depots uses: `options.slice_seed` unless it is
/// automatic; then graphs::SliceSeed::automatic (the centre of slices of
/// graphs::kCentralSeedVoxels voxels or more) with two depots or more, and the first seed with
/// one: from the centre, the built region grows towards every side, and with one depot half of
/// its front faces away from it (measured: docs/results.md, "Seeds at the slices' centres"). O(1).
graphs::SliceSeed slice_seed_for(const ConstructionOptions& options, std::size_t depots);

/// The way home a build of a target of `voxels` voxels with `options` uses: `options.way_home`
/// unless it is automatic, then yield from kYieldingVoxels voxels on and separate below. O(1).
WayHome way_home_for(const ConstructionOptions& options, std::size_t voxels);

/// The outcome of a build.
struct ConstructionResult {
  Plan plan;
  /// The scenario as built on: the base (and default depot) grown until the rim holds every robot.
  Scenario site;
  /// The step at which the last voxel becomes part of the structure (the paper's build time). The
  /// plan goes on until every robot is back at its endpoint (plan.makespan >= build_time).
  std::int64_t build_time = 0;
  BuildTimeBounds bounds;
  std::size_t searches = 0;
  std::size_t expansions = 0;
  /// Searches that gave up (not in time, or the expansion limit), and claims undone because a
  /// robot could not be served for now (docs/robot-model.md).
  std::size_t failed_searches = 0;
  /// The expansions of the searches that gave up (part of `expansions`): the work spent on
  /// nothing.
  std::size_t failed_expansions = 0;
  std::size_t undone_claims = 0;
  /// With ClaimRule::in_order: claims that took a later ready voxel because no team could serve
  /// its next one and nothing would change (the strict rule would have stalled).
  std::size_t relaxed_claims = 0;
  /// With relay_moves > 0: placements whose crane took the voxel nearer the depots and carried it
  /// the rest of the way (relays by choice).
  std::size_t relays_by_choice = 0;
  /// Times every team was idle with voxels left and nothing about to change, and all looked again
  /// with larger search budgets once every robot was done (instead of stalling).
  std::size_t fresh_looks = 0;
  /// With WayHome::yield: ways home planned again to give way to a
  /// placement, and placements planned with the ways home as they were because one of those
  /// could not be planned again.
  std::size_t ways_home_yielded = 0;
  std::size_t yields_undone = 0;
  /// The claim spacing the build used (claim_spacing_for).
  std::int64_t claim_spacing = 0;
  /// The way home the build used (way_home_for: never automatic).
  WayHome way_home = WayHome::separate;
  /// The slice seed the build's paper order used (slice_seed_for; automatic means central for
  /// slices of graphs::kCentralSeedVoxels voxels or more).
  graphs::SliceSeed slice_seed = graphs::SliceSeed::first;
  /// With faults: boltings that failed (`fail` events), and voxels carried back to a depot
  /// (`unload` events: after a failed bolt, or held by a running robot when another stopped).
  std::size_t failed_placements = 0;
  std::size_t returned_voxels = 0;
  /// The robot stops that happened within the plan (later ones change nothing).
  std::vector<RobotStop> stops;
  double planning_seconds = 0;
  /// The paper's order: G_C and the order inside its nodes that the teams followed.
  std::optional<graphs::BuildOrder> build_order;
  /// With fewer_teams_on_stall: the team counts whose builds stalled before this one, which has
  /// `teams` teams.
  std::vector<std::size_t> stalled_team_counts;
  std::size_t teams = 0;
};

/// Builds `scenario`'s target with `options.teams` teams (§III.C, §IV).
///
/// Team k has robots 3k (cargo), 3k + 1 (crane) and 3k + 2 (bolter); the two SOLL-Es get the
/// scenario's listed endpoints 2k and 2k + 1 (given_endpoints) or, if it lists none, flat endpoints
/// on the base rim (rim_endpoints, drawn with the seed), and the bolter the base cell under its
/// crane's endpoint. A free team takes a voxel — paper: from its node (a new one by
/// choose_node_for_team when its node has none left), sorted: from the (z, y, x) order; in both the
/// first unclaimed voxel whose face-neighbours earlier in that order are placed, which keeps every
/// placement sequence valid — and plans, in this order, with MLA* around every reservation made so
/// far: the bolter to a structure cell face-adjacent to the voxel and the crane to a crane stance
/// of it (crane_stances), both parking there, then the cargo robot to the depot (load), to a stance
/// with a cell face-adjacent to the crane's (hand-off, once crane and bolter are in place) and on
/// towards its endpoint. The voxel's cell is closed to SOLL-E bodies from the claim on and is part
/// of the structure from the end of the bolting; crane and bolter stay parked until their team's
/// next placement. A claim whose robots cannot be served for now is undone and tried again after
/// the next change (docs/robot-model.md, "Construction by teams").
///
/// @throws IllFormedScenario if the site cannot hold the robots; SortedOrderCannotBuild for the
///         sorted order on an overhang; graphs::UnbuildableConfiguration for the paper order on a
///         configuration with no valid order; std::invalid_argument for no teams, moves longer
///         than one step, a placement_failure_rate outside [0, 0.9] or a robot stop of no robot (or
///         twice, or before step 0); BuildStalled if the build
///         cannot be finished.
ConstructionResult plan_construction(const Scenario& scenario, const ConstructionOptions& options);

/// How many of the teams asked for a build takes (choose_teams), and why fewer.
struct TeamChoice {
  enum class Limit : std::uint8_t {
    none,       ///< every team asked for
    endpoints,  ///< the site has endpoints for no more
    depots,     ///< more would only crowd the depots
  };
  std::size_t teams = 0;
  Limit limit = Limit::none;
  std::string held_back;  ///< empty if every team asked for is used, else the reason
  /// k* (below), where it was computed (useful_factor > 0), else 0. Up to k* teams the teams, not
  /// the depots, bind the build; with one depot, relays by choice shorten it (measured:
  /// ConstructionOptions::relay_moves).
  double depot_binds_from = 0;
};

/// The teams to build `scenario` with when `asked` are offered: no more than the site has
/// endpoints for (endpoint_capacity: a given base or listed endpoints do not grow), and, if
/// `useful_factor` > 0, no more than useful_factor · k*, rounded up, where k* = work / depot of
/// build_time_bounds for one team: the team count from which the depots, not the teams, bind the
/// lower bound. Beyond a few times k* extra teams only crowd the site — on the paper's block the
/// best build has 8 teams (k* = 2.9), 16 take 29 % longer; the 1,000-voxel block builds in 6,062
/// steps with 8 teams and in 7,918 with 32 (docs/results.md) — so 3 is the CLI's default. At least
/// one team. O(n + base perimeter).
TeamChoice choose_teams(const Scenario& scenario, std::size_t asked, const Timings& timings,
                        double useful_factor);

/// The `useful_factor` of choose_teams that `voxplan plan` (and plan_as_asked) applies.
inline constexpr double kUsefulTeamsFactor = 3.0;

/// A build as `voxplan plan` makes it: the team choice, and the build.
struct PlanAsAsked {
  TeamChoice choice;
  ConstructionResult result;
};

/// Builds `scenario` as `voxplan plan` does, so a binding or a CAD tool gets the CLI's plan for the
/// same input and seed: `options.teams` is the number asked for; choose_teams with `useful_factor`
/// (0: every team the site has endpoints for) decides how many build, and a build that stalls is
/// built again with fewer teams (fewer_teams_on_stall). @throws std::invalid_argument for no teams;
/// what plan_construction throws.
PlanAsAsked plan_as_asked(const Scenario& scenario, ConstructionOptions options,
                          double useful_factor = kUsefulTeamsFactor);

/// The paper's baseline of a build (§IV.A): the build time of one team on the sorted order,
/// divided by the teams — "an estimated lower bound if none of the teams would interfere", not a
/// true one (build_time_bounds is). `steps` is unset, and `unavailable` says why, when the sorted
/// order cannot build the target.
struct PaperBaseline {
  std::optional<double> steps;
  std::string unavailable;
};

/// The baseline for `single_team_sorted` steps shared by `teams` teams. @pre teams >= 1. O(1).
double paper_baseline_steps(std::int64_t single_team_sorted, std::size_t teams);

/// The baseline of `built`, a build of `scenario` with `options`: `built` itself when it is one
/// team on the sorted order, else a single-team sorted build with the same seed and model.
/// @throws what plan_construction throws, but SortedOrderCannotBuild (reported in the result).
PaperBaseline paper_baseline(const Scenario& scenario, const ConstructionOptions& options,
                             const ConstructionResult& built);

}  // namespace voxplan::planning
