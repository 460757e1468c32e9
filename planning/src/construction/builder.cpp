#include "builder.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <random>
#include <span>
#include <tuple>
#include <type_traits>
#include <unordered_set>

#include "order_policy.hpp"
#include "voxplan/geometry/shape_analysis.hpp"
#include "voxplan/planning/search/reachability.hpp"
#include "voxplan/planning/search/reserve_path.hpp"
#include "voxplan/planning/search/robot_spaces.hpp"
#include "voxplan/planning/site/depot.hpp"

namespace voxplan::planning::detail {

namespace {

using geometry::Cell;
using geometry::Direction;
using geometry::VoxelId;

constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
/// A hand-off that need wait for no other placement.
constexpr std::int64_t kAnyTime = std::numeric_limits<std::int64_t>::min();
/// Expansions a search may take before its request is checked for reachability.
constexpr std::size_t kQuickSearch = 10'000;
/// The reachability check's (pose, goals done) pairs per expansion of the search's limit: the check
/// is worth at most what a "no" saves (see Builder::search).
constexpr std::size_t kCheckVisitsPerExpansion = 4;
/// Crane stances of each group (preferred, fallback) a placement tries before the claim is undone
/// (see Builder::send_crane_and_cargo).
constexpr int kCraneAttempts = 3;
/// The heuristic weight of a way home planned again to give way to a placement
/// (WayHome::yield): optimal ones, planned again around a site on the open
/// base of the 10^5-voxel block, slowed its planning several times over (docs/results.md, "What
/// cranes wait for, and ways home that give way").
constexpr double kYieldedHomeWeight = 2.0;
/// Claims a free team tries and sees undone before it waits for a change (see claim_first_ready).
constexpr int kClaimAttempts = 3;
/// How many times the usual expansions a search may take when every team has looked again after
/// the build would otherwise have stalled (see Builder::claim_every_voxel).
constexpr std::size_t kFreshLookBudget = 50;
/// Poses a hand-off stance's surroundings are searched for a way home before the stance counts as
/// one the cargo robot can leave (see can_leave, Builder::send_cargo).
constexpr std::size_t kEscapePoses = 64;
/// A relay (see Builder::find_site): the moves from a holding stance the crane's receiving stances
/// are looked for within, and how many of them are tried.
constexpr int kRelayMoves = 8;
constexpr std::size_t kRelayStances = 8;
/// A relay by choice (ConstructionOptions::relay_moves) saves the cargo robot fewer moves than
/// this each way: not worth the crane's walk.
constexpr int kMinRelayMoves = 2;
/// Steps the earliest start of any search must have moved on before the reservations behind it are
/// forgotten again (see Builder::forget_the_past).
constexpr std::int64_t kForgetEvery = 1024;
/// Placements after which the landmark distances are recomputed, at the least (see
/// LandmarkDistances and apply_placements_until).
constexpr std::size_t kLandmarkRefresh = 16;
/// The owner of a claimed cell's closure when it is no longer for ever (its voxel goes back: see
/// Builder::open_cell_after): one per voxel, below kStructureOwner and far above any robot, so a
/// stop can withdraw it (release_from) without touching other closures.
constexpr RobotId closing_owner(geometry::VoxelId voxel) {
  return kStructureOwner - 1 - static_cast<RobotId>(voxel);
}
/// The highest placement_failure_rate accepted: above it a build is mostly carrying voxels back.
constexpr double kMaxPlacementFailureRate = 0.9;
/// Bolts a team tries in place, one after another, before the build gives up on a voxel (only
/// when its crane cannot carry it back; at the highest rate 0.9^1000 ~ 10^-46).
constexpr int kMaxBoltsInPlace = 1000;

/// How a search for one robot ended (docs/robot-model.md, "Never blocked for good").
enum class SearchOutcome : std::uint8_t {
  solved,
  out_of_budget,  ///< not within the search limits: it may succeed later
  walled_in,      ///< the goals lie outside the start's part of the pose graph, for now
  no_path,        ///< no path at any time with the current reservations
};

/// A path, or why there is none for now.
template <class Pose>
struct Leg {
  SearchOutcome outcome = SearchOutcome::no_path;
  MultiLabelPath<Pose> path;
  std::int64_t start = 0;  // the step of path.poses[0]
  explicit operator bool() const { return outcome == SearchOutcome::solved; }
  const Pose& at(std::int64_t t) const { return path.poses[static_cast<std::size_t>(t - start)]; }
  /// Failed for good with the current reservations, not only for lack of expansions.
  bool is_blocked() const {
    return outcome == SearchOutcome::walled_in || outcome == SearchOutcome::no_path;
  }
  std::int64_t arrival() const { return start + static_cast<std::int64_t>(path.poses.size()) - 1; }
};

/// One robot of a team: its trajectory so far and when it is next free.
template <class Pose>
struct Member {
  RobotId id = 0;
  Pose endpoint;
  PoseRuns<Pose>* line = nullptr;  // the plan's trajectory of this robot
  std::int64_t available = 0;      // first step it may be given a new path from
  bool parked = false;             // its last path ends parked away from its endpoint
  /// From this step on its path is a way home, which may be planned again to give way to a
  /// placement (WayHome::yield); kNever if it is not.
  std::int64_t soft_from = kNever;
  const Pose& at(std::int64_t t) const {
    return (*line)[static_cast<std::size_t>(
        std::min<std::int64_t>(t, static_cast<std::int64_t>(line->size()) - 1))];
  }
  /// Cuts the trajectory after step t, holding its last pose on to t if it ended earlier.
  void keep_until(std::int64_t t) { line->resize(static_cast<std::size_t>(t) + 1); }
};

/// What a robot had planned from `start` on, to undo a claim: the poses from index `kept` on of
/// its trajectory (the ones before never change), and whether it was parked at the end.
template <class Pose>
struct Saved {
  std::int64_t start = 0;
  std::size_t kept = 0;
  PoseRuns<Pose> tail;
  bool parked = false;
  std::int64_t soft_from = kNever;
  Saved(const Member<Pose>& robot, std::int64_t from)
      : start(from),
        kept(std::min(robot.line->size(), static_cast<std::size_t>(from))),
        tail(robot.line->suffix(kept)),
        parked(robot.parked),
        soft_from(robot.soft_from) {}
};

struct Team {
  Member<Stance> cargo, crane;
  Member<Cell> bolter;
  bool is_parked() const { return cargo.parked || crane.parked || bolter.parked; }
};

/// Where one placement can happen, as found on the current structure.
struct PlacementSite {
  std::vector<Cell> bolter_cells;
  /// The first `preferred` stand outside cells still to be built (all of them if none does); the
  /// rest are the fallback.
  std::vector<Stance> crane_stances;
  std::vector<std::vector<Stance>> handoffs;  // per crane stance
  std::size_t preferred = 0;
  /// A relay, where no crane stance of the cell has a hand-off stance (the top of a one-voxel
  /// pedestal): the crane takes the voxel at one of `crane_stances`, then walks holding it to one
  /// of these, from which it holds it for the bolting. Empty: the crane holds it where it took it.
  std::vector<Stance> holds;
};

/// The bolter's and the crane's paths to the site and the cargo robot's trip: one placement.
struct Delivery {
  Stance loaded_from;  // the loading stance, which says at which depot
  std::int64_t loaded_at = 0;
  std::int64_t handed_at = 0;
  std::int64_t bolt_from = 0;  // the crane holds the voxel in place from then: the bolting starts
};

/// Builds a target with teams, one placement at a time (docs/robot-model.md, "Construction by
/// teams"): each step of the algorithm is a method with the step's name; the state of the build
/// lives in the object, the searches return their outcome.
class Builder {
 public:
  Builder(const Scenario& scenario, const ConstructionOptions& options)
      : options_(options),
        site_(site_for_robots(scenario, 2 * options.teams)),
        structure_(site_),
        soll_(structure_.bounds().first, structure_.bounds().second),
        crawl_(structure_.bounds().first, structure_.bounds().second),
        solle_space_{structure_, options.model.soll_e},
        crawler_space_{structure_},
        depot_(),
        faults_(options.seed ^ 0x6661756c74730aULL),
        claim_spacing_(claim_spacing_for(options)),
        way_home_(way_home_for(options, scenario.target.size())) {}

  ConstructionResult run();

 private:
  const Timings& timings() const { return options_.model.timings; }

  // Setting up.
  void set_up_order();
  void set_up_teams();

  // The build: teams claim voxels until every voxel is claimed, then everyone goes home.
  void claim_every_voxel(std::int64_t from);
  void send_everyone_home();
  ConstructionResult result(std::chrono::steady_clock::time_point started);

  // One claim: choose a voxel (try_claim, claim_first_ready), find its site, place it.
  bool near_a_claim_in_flight(VoxelId voxel) const;
  bool try_claim(std::size_t team, std::int64_t now);
  bool claim_first_ready(std::size_t team, std::int64_t now, const ClaimList& list);
  bool claim_next_in_order(std::size_t team, std::int64_t now, const ClaimList& list);
  std::optional<std::size_t> relax_one_claim(const std::vector<std::size_t>& idle,
                                             std::int64_t now);
  std::optional<std::size_t> claim_in_another_list(const std::vector<std::size_t>& idle,
                                                   std::int64_t now);
  std::optional<PlacementSite> find_site(const Cell& cell, const Team& team,
                                         PlacementSite* relay = nullptr) const;
  bool place_at_a_site(std::size_t team, VoxelId voxel, const PlacementSite& site,
                       const PlacementSite& relay, std::int64_t now, std::int64_t handoff_after);

  // One placement, step by step (the steps of docs/robot-model.md).
  bool place(std::size_t team, VoxelId voxel, const PlacementSite& site, std::int64_t now,
             std::int64_t handoff_after);
  std::int64_t close_cell(VoxelId voxel);
  Leg<Cell> send_bolter(Team& team, const PlacementSite& site, std::int64_t start);
  // A robot whose way home gives way (WayHome::yield): released from step
  // `from` on, planned again from there once the placement is; `before`, its path as it was.
  struct Yielding {
    Member<Stance>* robot;
    std::int64_t from;
    Saved<Stance> before;
  };
  std::vector<Yielding> make_way(const Team& team, VoxelId voxel, const PlacementSite& site,
                                 std::int64_t now);
  bool plan_ways_home_again(std::vector<Yielding>& yielding);
  std::optional<Delivery> plan_placement(Team& team, VoxelId voxel, const PlacementSite& site,
                                         std::int64_t now, std::int64_t handoff_after,
                                         const Saved<Cell>& bolter_before,
                                         const Saved<Stance>& crane_before);
  std::optional<Delivery> send_crane_and_cargo(Team& team, const PlacementSite& site,
                                               std::int64_t bolter_arrival, std::int64_t cell_ready,
                                               std::int64_t now, const Saved<Stance>& crane_before);
  std::int64_t placed_after(VoxelId voxel) const;
  // With a relay: the crane's walk from the receiving stance once the hand-off's step is known
  // (walk, false if it cannot be planned), and its undoing.
  struct WalkAfter {
    std::function<bool(std::int64_t handed_at)> walk;
    std::function<void()> undo;
  };
  Leg<Stance> send_cargo(Team& team, const std::vector<Stance>& handoffs, std::int64_t ready,
                         std::int64_t now, const WalkAfter& walk_after = {});
  void record_bolting(std::size_t team, VoxelId voxel, const Delivery& delivery);
  bool bolt_fails();
  bool carry_back(Member<Stance>& robot, const Cell& cell, std::int64_t from);
  void open_cell_after(VoxelId voxel, std::int64_t t);
  void reopen(VoxelId voxel);
  // Robot stops (docs/robot-model.md, "Faults").
  void set_up_stops();
  bool stop_due(std::int64_t now) const {
    return next_stop_ < stops_.size() && stops_[next_stop_].t <= now;
  }
  void stop_robot(const RobotStop& stop);
  std::string stopped_on_every_depot() const;
  bool on_a_depot(const Cell& c) const;
  void carry_held_voxels(std::int64_t now);
  bool holds_a_voxel(std::size_t team) const;
  std::int64_t horizon() const;
  void undo_claim(const Cell& cell);
  bool send_home(std::size_t team, std::int64_t now);
  void apply_placements_until(std::int64_t t);
  void forget_the_past(std::int64_t now);

  // Searches and reservations.
  template <class Space, class Pose>
  Leg<Pose> plan(const Space& space, ReservationTable& table, Member<Pose>& robot,
                 std::int64_t start, MultiLabelRequest<Pose> request, bool park);
  template <class Space, class Pose>
  Leg<Pose> search(const Space& space, const ReservationTable& table, const Member<Pose>& robot,
                   const MultiLabelRequest<Pose>& request);
  template <class Pose>
  void park_at(ReservationTable& table, const Member<Pose>& robot, const Pose& pose,
               std::int64_t from);
  template <class Space, class Pose>
  void restore(ReservationTable& table, Member<Pose>& robot, const Saved<Pose>& saved);

  ConstructionOptions options_;
  Scenario site_;
  Structure structure_;
  ReservationTable soll_;   // SOLL-E bodies and cells receiving voxels (empty cells)
  ReservationTable crawl_;  // MMIC-Is (occupied cells); the two kinds never share a cell
  SolleSpace solle_space_;
  CrawlerSpace crawler_space_;
  DepotPacers depot_;
  // Moves from the depots' loading stances, the SOLL-E searches' landmark; recomputed as the
  // structure grows (see apply_placements_until).
  LandmarkDistances<SolleSpace> from_depots_;
  std::size_t placed_since_landmark_ = 0, placed_total_ = 0;
  std::int64_t forgotten_before_ = 0;  // the reservations before this step are forgotten
  std::vector<Stance> new_stances_;    // scratch of lower_landmark
  void refresh_landmark();
  void lower_landmark(const Cell& cell);
  Plan plan_;
  std::vector<Team> teams_;
  std::size_t searches_ = 0, expansions_ = 0, failed_searches_ = 0, failed_expansions_ = 0,
              undone_claims_ = 0;
  std::size_t relaxed_claims_ = 0;
  std::size_t fresh_looks_ = 0;   // times every team was idle and looked again
  std::size_t budget_scale_ = 1;  // search limits times this (kFreshLookBudget in a fresh look)
  std::mt19937_64 faults_;        // draws of the fault model
  std::size_t relays_by_choice_ = 0;
  // Faults: the placements planned (a claim's steps), the voxels carried back, the robot stops.
  struct Attempt {
    std::size_t team = 0;
    VoxelId voxel = 0;
    std::int64_t loaded_at = 0, handed_at = 0;
    std::int64_t bolt_from = 0;  // the crane in place (after the hand-off, or a relay's walk)
    std::int64_t bolted_at = 0;  // the end of its last bolting: a place or a fail
  };
  struct Return {
    RobotId robot = 0;
    Cell cell;
    std::int64_t held_from = 0;  // the step it set out with the voxel (a crane: the failed bolt)
    std::int64_t unloaded_at = 0;
  };
  std::vector<Attempt> attempts_;
  std::vector<Return> returns_;
  std::vector<RobotStop> stops_;  // by step
  std::size_t next_stop_ = 0;
  std::vector<char> stopped_;  // by robot
  std::vector<char> retired_;  // by team: a member stopped
  std::vector<RobotStop> stops_done_;
  std::vector<std::pair<RobotId, Cell>> holding_;  // running robots still to carry a voxel back

  // The target and the progress of the build.
  std::vector<Cell> cells_;              // by VoxelId
  std::vector<char> placed_;             // by VoxelId: part of the structure
  std::vector<char> claimed_;            // by VoxelId
  std::vector<std::int64_t> placed_at_;  // by VoxelId: the step it is placed at, once claimed
  std::vector<Tick> closed_from_;        // by VoxelId: the tick its claim closed its cell from
  // The empty cells the finished target shuts in: a crane parked there could be sealed in.
  geometry::Configuration enclosed_;
  std::unique_ptr<OrderPolicy> order_;
  // Something changed — a placement, a claim, robots sent home — since epoch_ began; a voxel
  // whose claim was undone in the current epoch is not tried again in it.
  std::uint64_t epoch_ = 0;
  std::vector<std::uint64_t> failed_in_epoch_;  // by VoxelId
  // By team: the step at which its cargo robot, away from its endpoint, could make no trip at all
  // (try_claim); set by send_cargo through trip_blocked_away_.
  std::vector<std::int64_t> trip_blocked_at_;
  // By robot: its last search was walled in, so its next one is checked first (see search).
  std::vector<char> walled_last_;
  // The SOLL-E robots by id (nullptr for bolters), and the ways home planned again to give way.
  std::vector<Member<Stance>*> solle_by_id_;
  std::size_t ways_home_yielded_ = 0, yields_undone_ = 0;
  double home_weight_ = 1;  // a heuristic weight for ways home (plan_ways_home_again)
  bool trip_blocked_away_ = false;
  // Teams keep this far (Chebyshev) from the voxels claimed and not yet placed (claim_spacing_for).
  std::int64_t claim_spacing_ = 0;
  // Where the paper order's BFS starts in each slice (slice_seed_for).
  graphs::SliceSeed slice_seed_ = graphs::SliceSeed::first;
  // How cargo robots' ways home are planned (way_home_for: never automatic).
  WayHome way_home_ = WayHome::separate;
  // What changes the structure or the claims next: a voxel placed at t, or, with faults, a voxel
  // claimable again from t (its bolt failed then).
  struct Pending {
    std::int64_t t = 0;
    VoxelId voxel = 0;
    bool reopen = false;
    bool operator>(const Pending& other) const {
      return std::tie(t, voxel, reopen) > std::tie(other.t, other.voxel, other.reopen);
    }
  };
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> pending_;
  std::size_t claimed_count_ = 0;    // voxels claimed and not reopened
  std::size_t reopens_pending_ = 0;  // failed voxels not yet claimable again
};

// --- Setting up ---------------------------------------------------------------------------

void Builder::set_up_order() {
  const geometry::Configuration& target = site_.target;
  cells_.assign(target.cells().begin(), target.cells().end());
  placed_.assign(cells_.size(), 0);
  claimed_.assign(cells_.size(), 0);
  placed_at_.assign(cells_.size(), kNever);
  closed_from_.assign(cells_.size(), 0);
  failed_in_epoch_.assign(cells_.size(), std::numeric_limits<std::uint64_t>::max());
  enclosed_ = geometry::Configuration(geometry::enclosed_cells(target));
  slice_seed_ = slice_seed_for(options_, site_.depots.size());
  order_ = make_order_policy(options_.order, target, options_.teams, placed_, slice_seed_);
}

void Builder::set_up_teams() {
  std::vector<Stance> endpoints = robot_endpoints(site_, structure_, 2 * options_.teams);
  if (site_.endpoints.empty()) {  // rim slots are drawn; endpoints the user lists go in order
    std::mt19937_64 rng(options_.seed);
    std::shuffle(endpoints.begin(), endpoints.end(), rng);
  }
  depot_ = DepotPacers(site_loading_stances(site_, structure_, options_.model.soll_e),
                       options_.depot_lead);
  refresh_landmark();

  plan_.scenario = site_.name;
  plan_.base = site_.base;
  plan_.depots = site_.depots;
  plan_.timings = timings();
  plan_.prebuilt = false;
  plan_.robots.resize(3 * options_.teams);
  teams_.resize(options_.teams);
  trip_blocked_at_.assign(options_.teams, -1);
  walled_last_.assign(3 * options_.teams, 0);
  solle_by_id_.assign(3 * options_.teams, nullptr);
  for (std::size_t k = 0; k < options_.teams; ++k) {
    const Stance cargo_end = endpoints[2 * k], crane_end = endpoints[2 * k + 1];
    const Cell bolter_end = crane_end.a.cell;  // a base cell under the crane's endpoint
    const auto id = static_cast<RobotId>(3 * k);
    const std::array<Role, 3> roles{Role::cargo, Role::crane, Role::bolter};
    for (std::size_t j = 0; j < 3; ++j) {
      RobotTrajectory& r = plan_.robots[3 * k + j];
      r.id = id + static_cast<RobotId>(j);
      r.role = roles[j];
      r.team = static_cast<int>(k);
      r.kind = j == 2 ? RobotKind::mmic_i : RobotKind::soll_e;
    }
    plan_.robots[3 * k].stances = {cargo_end};
    plan_.robots[3 * k + 1].stances = {crane_end};
    plan_.robots[3 * k + 2].cells = {bolter_end};
    Team& team = teams_[k];
    team.cargo = {id, cargo_end, &plan_.robots[3 * k].stances, 0};
    team.crane = {id + 1, crane_end, &plan_.robots[3 * k + 1].stances, 0};
    team.bolter = {id + 2, bolter_end, &plan_.robots[3 * k + 2].cells, 0};
    solle_by_id_[id] = &team.cargo;
    solle_by_id_[id + 1] = &team.crane;
    for (const Cell& c : stance_cells(cargo_end)) soll_.reserve_endpoint(c, id);
    for (const Cell& c : stance_cells(crane_end)) soll_.reserve_endpoint(c, id + 1);
    crawl_.reserve_endpoint(bolter_end, id + 2);
  }
}

// The robot stops asked for, checked and sorted by step.
void Builder::set_up_stops() {
  stopped_.assign(plan_.robots.size(), 0);
  retired_.assign(teams_.size(), 0);
  stops_ = options_.robot_stops;
  std::vector<char> seen(plan_.robots.size(), 0);
  for (const RobotStop& s : stops_) {
    if (s.robot >= plan_.robots.size())
      throw std::invalid_argument("a robot stop of robot " + std::to_string(s.robot) +
                                  ", but the teams have robots 0 to " +
                                  std::to_string(plan_.robots.size() - 1));
    if (s.t < 0) throw std::invalid_argument("a robot stop before step 0");
    if (seen[s.robot]++)
      throw std::invalid_argument("robot " + std::to_string(s.robot) + " stops twice");
  }
  std::stable_sort(stops_.begin(), stops_.end(),
                   [](const RobotStop& a, const RobotStop& b) { return a.t < b.t; });
}

// --- The build ----------------------------------------------------------------------------

ConstructionResult Builder::run() {
  const auto started = std::chrono::steady_clock::now();
  if (timings().move != 1)
    throw std::invalid_argument("the planner supports moves of one step only (timings.move = 1)");
  if (!(options_.placement_failure_rate >= 0 &&
        options_.placement_failure_rate <= kMaxPlacementFailureRate))
    throw std::invalid_argument("the placement failure rate must be in [0, 0.9]");
  if (claim_spacing_ < 0 || claim_spacing_ > kMaxClaimSpacing)
    throw std::invalid_argument("the claim spacing must be in [0, " +
                                std::to_string(kMaxClaimSpacing) + "]");
  set_up_order();
  set_up_teams();
  set_up_stops();
  claim_every_voxel(0);
  send_everyone_home();
  // Stops the claims did not reach: during the last placements or on the way home.
  while (next_stop_ < stops_.size() && stops_[next_stop_].t < horizon()) {
    const std::int64_t at = stops_[next_stop_].t;
    stop_robot(stops_[next_stop_++]);
    claim_every_voxel(at);
    send_everyone_home();
  }
  apply_placements_until(kNever);
  finish_plan(plan_);
  return result(started);
}

// Teams in the order they become free (ties by index) claim voxels; teams with nothing to do wait
// for the next placement, which may make a voxel or a node available.
void Builder::claim_every_voxel(std::int64_t from) {
  using Free = std::pair<std::int64_t, std::size_t>;
  std::priority_queue<Free, std::vector<Free>, std::greater<>> free_at;
  for (std::size_t k = 0; k < teams_.size(); ++k)
    if (!retired_[k]) free_at.emplace(std::max(from, teams_[k].cargo.available), k);
  std::vector<std::size_t> idle;  // teams waiting for a placement to be scheduled
  std::int64_t last = 0;          // the latest step a team was free at
  std::uint64_t fresh_look_epoch = std::numeric_limits<std::uint64_t>::max();
  // Team k claimed a voxel: it is free again when its cargo robot is; the teams waiting for a
  // change try again when the structure next changes.
  auto claimed_by = [&](std::size_t k) {
    free_at.emplace(teams_[k].cargo.available, k);
    for (const std::size_t waiting : idle)
      if (waiting != k) free_at.emplace(pending_.top().t, waiting);
    idle.clear();
  };
  while (claimed_count_ < cells_.size() || reopens_pending_ > 0 || !holding_.empty()) {
    if (free_at.empty() && options_.claims == ClaimRule::in_order) {
      // Strictly in order, every team waits for a next voxel nobody can serve, and nothing will
      // change: instead of stalling, one team takes a later ready voxel (relaxed_claims).
      if (const auto k = relax_one_claim(idle, last)) {
        claimed_by(*k);
        continue;
      }
    }
    if (free_at.empty() && !idle.empty() && epoch_ != fresh_look_epoch) {
      // Every team waits for a change and none will come: the voxels left were undone in this
      // epoch, a robot in the way then or a search out of budget (a long trip over the target).
      // Every team looks again once, when every robot planned so far is done, with searches
      // allowed kFreshLookBudget times the expansions; only if that changes nothing has the
      // build stalled.
      ++epoch_;
      fresh_look_epoch = epoch_;
      budget_scale_ = kFreshLookBudget;
      std::int64_t quiet = last;
      for (const Team& team : teams_)
        quiet =
            std::max({quiet, team.cargo.available, team.crane.available, team.bolter.available});
      for (const std::size_t waiting : idle) free_at.emplace(quiet, waiting);
      idle.clear();
      ++fresh_looks_;
      continue;
    }
    if (free_at.empty() && holding_.empty() &&
        std::all_of(retired_.begin(), retired_.end(), [](char r) { return r; }))
      throw BuildStalled(
          "every team has a stopped robot: " + std::to_string(cells_.size() - claimed_count_) +
              " voxels are left unbuilt",
          cells_.size() - claimed_count_);
    if (free_at.empty() && !idle.empty()) {
      // Every team has looked again and none can serve a voxel of its own node: one takes a
      // ready voxel of another available node instead (the paper's order lets a team stay on a
      // node whose next voxels no robot can reach yet, e.g. a column in a field of pits, until
      // the neighbouring nodes grow).
      if (const auto k = claim_in_another_list(idle, last)) {
        claimed_by(*k);
        continue;
      }
    }
    if (free_at.empty()) {
      if (std::string on = stopped_on_every_depot(); !on.empty())
        throw BuildStalled(on + ": no voxel can be loaded again, " +
                               std::to_string(cells_.size() - claimed_count_) +
                               " voxels are left unbuilt (a stopped robot is not removed)",
                           cells_.size() - claimed_count_);
    }
    if (free_at.empty() && !holding_.empty()) {
      throw BuildStalled("robot " + std::to_string(holding_.front().first) +
                             " cannot carry the voxel it holds back to a depot: a stopped robot "
                             "walls it or the depots in",
                         cells_.size() - claimed_count_);
    }
    if (free_at.empty()) {
      // A robot that stopped for good standing in cells still to be built walls them off: no
      // plan can place them while it stands there (removing it is not modelled).
      for (const RobotStop& stop : stops_done_) {
        const RobotTrajectory& r = plan_.robots[stop.robot];
        if (r.kind != RobotKind::soll_e) continue;
        std::string blocked;
        for (const Cell& c : stance_cells(r.stances.back())) {
          const VoxelId v = site_.target.find(c);
          if (v != geometry::kNoVoxel && !claimed_[v])
            blocked += (blocked.empty() ? "" : " and ") + geometry::to_string(c);
        }
        if (!blocked.empty())
          throw BuildStalled(
              "robot " + std::to_string(stop.robot) + " stopped for good at step " +
                  std::to_string(stop.t) + " standing in " + blocked +
                  ", cells of the target: " + std::to_string(cells_.size() - claimed_count_) +
                  " voxels are left unbuilt (a stopped robot is not removed)",
              cells_.size() - claimed_count_);
      }
      std::string first;  // the first few voxels left, to look at
      std::size_t listed = 0;
      for (VoxelId v = 0; v < cells_.size() && listed < 3; ++v)
        if (!claimed_[v]) first += (listed++ ? ", " : ": ") + geometry::to_string(cells_[v]);
      if (cells_.size() - claimed_count_ > listed) first += ", ...";
      throw BuildStalled("the build stalled with " +
                             std::to_string(cells_.size() - claimed_count_) +
                             " voxels unclaimed: no team can place any of them" + first,
                         cells_.size() - claimed_count_);
    }
    const auto [now, k] = free_at.top();
    free_at.pop();
    forget_the_past(now);
    if (stop_due(now)) {  // a robot stops: what was planned after that step is planned again
      const std::int64_t at = stops_[next_stop_].t;
      stop_robot(stops_[next_stop_++]);
      free_at = {};
      for (std::size_t j = 0; j < teams_.size(); ++j)
        if (!retired_[j] || holds_a_voxel(j))
          free_at.emplace(std::max(at, teams_[j].cargo.available), j);
      idle.clear();
      last = std::max(last, at);
      continue;
    }
    if (holds_a_voxel(k)) {  // a voxel to carry back first (after a stop)
      apply_placements_until(now);
      carry_held_voxels(now);
      if (holds_a_voxel(k)) {
        if (!pending_.empty()) {
          free_at.emplace(std::max(now + 1, pending_.top().t), k);
        } else {
          idle.push_back(k);
        }
        continue;
      }
      if (retired_[k]) send_home(k, now);
      for (const std::size_t waiting : idle) free_at.emplace(now, waiting);
      idle.clear();
      free_at.emplace(std::max(now, teams_[k].cargo.available), k);
      continue;
    }
    if (retired_[k]) continue;
    last = std::max(last, now);
    // The depot serves one cargo robot at a time: a team claims its next voxel only when its
    // cargo robot could reach the depot about when it frees up — claiming earlier would only
    // park its crane and bolter at the site, in everyone's way, for the length of the queue.
    if (const std::int64_t when = depot_.earliest_departure(teams_[k].cargo.at(now)); when > now) {
      free_at.emplace(when, k);
      continue;
    }
    apply_placements_until(now);
    if (try_claim(k, now)) {
      budget_scale_ = 1;
      if (options_.progress) options_.progress(claimed_count_, cells_.size());
      claimed_by(k);
      continue;
    }
    // Nothing to do now: the team's robots go home, out of everyone's way; teams waiting for a
    // change try again (the robots that left may have stood where they wanted to build).
    if (send_home(k, now)) {
      for (const std::size_t waiting : idle) free_at.emplace(now, waiting);
      idle.clear();
      free_at.emplace(now, k);  // its own robots may have been in its way
    } else if (!pending_.empty()) {
      free_at.emplace(pending_.top().t, k);  // the structure changes next then
    } else {
      idle.push_back(k);
    }
  }
}

// Everyone home, in the order they are free; a robot walled in by parked ones tries again once
// they have left, and a search out of budget once more with kFreshLookBudget times the budget, as
// a fresh look does.
void Builder::send_everyone_home() {
  std::vector<std::pair<std::int64_t, std::size_t>> last;
  for (std::size_t k = 0; k < teams_.size(); ++k) last.emplace_back(teams_[k].cargo.available, k);
  std::sort(last.begin(), last.end());
  for (const std::size_t scale : {std::size_t{1}, kFreshLookBudget}) {
    budget_scale_ = scale;
    for (bool progress = true; progress;) {
      progress = false;
      for (const auto& [t, k] : last) progress |= teams_[k].is_parked() && send_home(k, t);
    }
  }
  budget_scale_ = 1;
  for (std::size_t k = 0; k < teams_.size(); ++k) {
    if (teams_[k].is_parked())
      throw BuildStalled("team " + std::to_string(k) + " cannot get back to its endpoints", 0);
  }
}

ConstructionResult Builder::result(std::chrono::steady_clock::time_point started) {
  ConstructionResult result;
  std::vector<Stance> cargo_endpoints;
  for (const Team& team : teams_) cargo_endpoints.push_back(team.cargo.endpoint);
  result.bounds =
      build_time_bounds(site_, cargo_endpoints, teams_.size(), timings(), options_.relay_moves);
  result.plan = std::move(plan_);
  result.site = std::move(site_);
  result.searches = searches_;
  result.expansions = expansions_;
  result.failed_searches = failed_searches_;
  result.failed_expansions = failed_expansions_;
  result.undone_claims = undone_claims_;
  result.relaxed_claims = relaxed_claims_;
  result.relays_by_choice = relays_by_choice_;
  result.fresh_looks = fresh_looks_;
  result.ways_home_yielded = ways_home_yielded_;
  result.yields_undone = yields_undone_;
  result.claim_spacing = claim_spacing_;
  result.way_home = way_home_;
  result.slice_seed = slice_seed_;
  result.failed_placements = result.returned_voxels = 0;
  result.build_time = 0;
  for (const PlanEvent& e : result.plan.events) {  // from the plan: stops undo what was planned
    result.failed_placements += e.type == PlanEvent::fail;
    result.returned_voxels += e.type == PlanEvent::unload;
    if (e.type == PlanEvent::place) result.build_time = std::max(result.build_time, e.t);
  }
  result.stops = stops_done_;
  if (const graphs::BuildOrder* order = order_->build_order()) result.build_order = *order;
  result.planning_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

// --- One claim ----------------------------------------------------------------------------

// A cargo robot away from its endpoint whose trips were all blocked (no path at any time, or
// walled in) stands in a part of the site that is closing: it has a way out, the path it was on,
// but any trip from there fails the same way, after a whole search each (on a 4,000-voxel block
// with 32 teams, two thirds of such failures were the same robot asked again at the same step).
// Its team is not asked again at that step.
bool Builder::try_claim(std::size_t k, std::int64_t now) {
  if (trip_blocked_at_[k] == now) return false;
  const std::optional<ClaimList> list = order_->claimable(k);
  if (!list) return false;
  trip_blocked_away_ = false;
  const bool claimed = options_.claims == ClaimRule::in_order ? claim_next_in_order(k, now, *list)
                                                              : claim_first_ready(k, now, *list);
  if (!claimed && trip_blocked_away_) trip_blocked_at_[k] = now;
  if (!claimed) return false;
  order_->claimed(k);
  return true;
}

// Claims the first unclaimed voxel of the list that is ready and can be served now.
bool Builder::claim_first_ready(std::size_t k, std::int64_t now, const ClaimList& list) {
  std::size_t& first = *list.first_unclaimed;
  while (first < list.voxels.size() && claimed_[list.voxels[first]]) ++first;
  int attempts = 0;  // claims undone because robots are in the way: wait for a change
  // Only ready voxels can be claimed unless claiming ahead: those are found by their positions.
  const bool ready_only = options_.claim_ahead <= 0;
  const auto next = [&](std::size_t i) { return ready_only ? list.ready->next(i) : i; };
  for (std::size_t i = next(first); i < list.voxels.size(); i = next(i + 1)) {
    const VoxelId v = list.voxels[i];
    if (claimed_[v]) {
      list.ready->erase(i);  // claimed since it became ready
      continue;
    }
    if (failed_in_epoch_[v] == epoch_ || near_a_claim_in_flight(v)) continue;
    std::int64_t handoff_after = kAnyTime;
    if (!order_->is_ready(v)) {
      // Claimed ahead: its earlier neighbours are all claimed and placed soon enough.
      if (options_.claim_ahead <= 0) continue;
      handoff_after = placed_after(v);
      if (handoff_after == kNever || handoff_after > now + options_.claim_ahead) continue;
    }
    PlacementSite relay;
    if (const auto site = find_site(cells_[v], teams_[k], &relay)) {
      if (place_at_a_site(k, v, *site, relay, now, handoff_after)) return true;
      // Undone: no team is likely to do better until something changes (a placement, a robot
      // leaving a park), so no one tries this voxel again before that.
      failed_in_epoch_[v] = epoch_;
      if (++attempts == kClaimAttempts) return false;
    }
  }
  return false;
}

// True if a voxel within claim_spacing_ (Chebyshev) of `voxel` is claimed and not yet placed: a
// team's site would crowd another's (ConstructionOptions::claim_spacing). The claims of teams
// still at work are those; one whose placement step has passed counts as placed once
// apply_placements_until reaches it, as before every claim. O((2 spacing + 1)^3).
bool Builder::near_a_claim_in_flight(VoxelId voxel) const {
  const auto r = static_cast<std::int32_t>(claim_spacing_);  // at most kMaxClaimSpacing
  if (r == 0) return false;
  const Cell& c = cells_[voxel];
  for (std::int32_t dz = -r; dz <= r; ++dz)
    for (std::int32_t dy = -r; dy <= r; ++dy)
      for (std::int32_t dx = -r; dx <= r; ++dx) {
        const VoxelId u = site_.target.find(Cell{c.x + dx, c.y + dy, c.z + dz});
        if (u != geometry::kNoVoxel && u != voxel && claimed_[u] && !placed_[u]) return true;
      }
  return false;
}

// Claims the first unclaimed voxel of the list, or nothing (ClaimRule::in_order): its hand-off
// waits until its earlier face-neighbours, all claimed before it, are placed.
bool Builder::claim_next_in_order(std::size_t k, std::int64_t now, const ClaimList& list) {
  std::size_t& first = *list.first_unclaimed;
  while (first < list.voxels.size() && claimed_[list.voxels[first]]) ++first;
  if (first == list.voxels.size()) return false;
  const VoxelId v = list.voxels[first];
  if (failed_in_epoch_[v] == epoch_) return false;
  const std::int64_t after = placed_after(v);
  if (after == kNever) return false;  // an earlier neighbour is not claimed yet
  PlacementSite relay;
  const auto site = find_site(cells_[v], teams_[k], &relay);
  if (!site) return false;
  if (place_at_a_site(k, v, *site, relay, now, after)) return true;
  failed_in_epoch_[v] = epoch_;
  return false;
}

// A relay by choice where find_site found one (`relay` has crane stances), else, or if that
// cannot be planned, the voxel's own site.
bool Builder::place_at_a_site(std::size_t k, VoxelId v, const PlacementSite& site,
                              const PlacementSite& relay, std::int64_t now,
                              std::int64_t handoff_after) {
  if (!relay.crane_stances.empty() && place(k, v, relay, now, handoff_after)) {
    ++relays_by_choice_;
    return true;
  }
  return place(k, v, site, now, handoff_after);
}

// The first idle team that can claim a ready voxel of its order (as ClaimRule::ready would) claims
// it; nullopt if none can.
std::optional<std::size_t> Builder::relax_one_claim(const std::vector<std::size_t>& idle,
                                                    std::int64_t now) {
  ++epoch_;  // a fresh look: voxels undone earlier may be tried again
  for (const std::size_t k : idle) {
    const std::optional<ClaimList> list = order_->claimable(k);
    if (list && claim_first_ready(k, now, *list)) {
      order_->claimed(k);
      ++relaxed_claims_;
      return k;
    }
  }
  return std::nullopt;
}

// The first idle team that can claim a ready voxel of another list of its order (another node of
// G_C) claims it and moves there; nullopt if none can.
std::optional<std::size_t> Builder::claim_in_another_list(const std::vector<std::size_t>& idle,
                                                          std::int64_t now) {
  ++epoch_;  // a fresh look: voxels undone earlier may be tried again
  for (const std::size_t k : idle) {
    if (retired_[k]) continue;
    const std::vector<ClaimList> lists = order_->other_lists(k);
    for (std::size_t i = 0; i < lists.size(); ++i) {
      if (!claim_first_ready(k, now, lists[i])) continue;
      order_->move_to(k, i);
      order_->claimed(k);
      return k;
    }
  }
  return std::nullopt;
}

// The step the last of `voxel`'s earlier face-neighbours is placed at; kNever if one is not
// claimed.
std::int64_t Builder::placed_after(VoxelId voxel) const {
  std::vector<VoxelId> earlier;
  order_->earlier_neighbours(voxel, earlier);
  std::int64_t last = kAnyTime;
  for (const VoxelId u : earlier) last = std::max(last, placed_at_[u]);
  return last;
}

namespace {
// Eventually free for `owner`: no other owner holds the cell for ever.
bool eventually_free(const ReservationTable& table, const Cell& c, RobotId owner) {
  return table.is_free_from(c, kForever - 1, owner);
}
}  // namespace

std::optional<PlacementSite> Builder::find_site(const Cell& cell, const Team& team,
                                                PlacementSite* relay_by_choice) const {
  if (soll_.free_for_ever_from(cell) == kForever) return std::nullopt;
  PlacementSite site;
  for (const Direction d : geometry::kDirections) {
    const Cell c = geometry::neighbour(cell, d);
    if (structure_.is_occupied(c) && eventually_free(crawl_, c, team.bolter.id))
      site.bolter_cells.push_back(c);
  }
  if (site.bolter_cells.empty()) return std::nullopt;
  // Robots park at these stances: never on the voxel's cell, the partner's cells or a depot.
  auto usable = [&](const Stance& s, RobotId owner, const StanceCells& avoid) {
    for (const Cell& c : cells_of(s)) {
      if (c == cell || on_a_depot(c) || avoid.contains(c)) return false;
      if (!eventually_free(soll_, c, owner)) return false;
    }
    return true;
  };
  // Robots parked in cells still to be built hold the build up: prefer stances outside them.
  auto in_the_way = [&](const Stance& s) {
    for (const Cell& c : cells_of(s)) {
      const VoxelId u = site_.target.find(c);
      if (u != geometry::kNoVoxel && !placed_[u]) return true;
    }
    return false;
  };
  auto in_a_cavity = [&](const Stance& s) {
    const StanceCells cells = cells_of(s);
    return std::any_of(cells.begin(), cells.end(),
                       [&](const Cell& c) { return enclosed_.contains(c); });
  };
  std::vector<Stance> candidates = crane_stances(structure_, cell, options_.model.soll_e);
  // A crane parks at its stance until its team's next placement: never in a cavity of the target,
  // which a later voxel may seal with the crane inside (a cargo robot only passes through).
  std::erase_if(candidates, in_a_cavity);
  std::stable_partition(candidates.begin(), candidates.end(),
                        [&](const Stance& s) { return !in_the_way(s); });
  // The stances a cargo robot can hand off to a crane at `crane` from, outside cells still to be
  // built if any is; `any_on_the_structure` becomes true if the structure itself has such a stance,
  // whether or not a robot is parked there now.
  auto handoffs_to = [&](const Stance& crane, bool& any_on_the_structure) {
    const StanceCells crane_cells = cells_of(crane);
    std::vector<Stance> handoffs;
    for (const Cell& k : crane_cells) {
      for (const Stance& s : handoff_stances(structure_, k, options_.model.soll_e)) {
        bool clear = true;
        for (const Cell& c : cells_of(s))
          clear = clear && c != cell && !on_a_depot(c) && !crane_cells.contains(c);
        any_on_the_structure = any_on_the_structure || clear;
        if (usable(s, team.cargo.id, crane_cells) &&
            std::find(handoffs.begin(), handoffs.end(), s) == handoffs.end())
          handoffs.push_back(s);
      }
    }
    std::stable_partition(handoffs.begin(), handoffs.end(),
                          [&](const Stance& s) { return !in_the_way(s); });
    if (!handoffs.empty() && !in_the_way(handoffs[0])) {
      handoffs.erase(std::find_if(handoffs.begin(), handoffs.end(), in_the_way), handoffs.end());
    }
    return handoffs;
  };
  std::vector<Stance> holds;     // usable crane stances no cargo robot can hand off to
  bool served_directly = false;  // some crane stance has a hand-off stance, free now or later
  for (const Stance& crane : candidates) {
    if (!usable(crane, team.crane.id, {})) {
      handoffs_to(crane, served_directly);
      continue;
    }
    std::vector<Stance> handoffs = handoffs_to(crane, served_directly);
    if (handoffs.empty()) {
      holds.push_back(crane);
      continue;
    }
    site.crane_stances.push_back(crane);
    site.handoffs.push_back(std::move(handoffs));
  }
  // Stances breadth first from `from` (never through the voxel's cell), up to `depth` moves, in
  // the order found: those `accept` takes, with the hand-off stances beside them, go into `relay`
  // (at most `limit`).
  auto receiving = [&](const std::vector<Stance>& from, int depth, std::size_t limit,
                       PlacementSite& relay, auto&& accept) {
    std::unordered_set<Stance, StanceHash> seen(from.begin(), from.end());
    std::vector<Stance> frontier = from, next, around;
    for (int d = 1; d <= depth && !frontier.empty() && relay.crane_stances.size() < limit; ++d) {
      next.clear();
      for (const Stance& p : frontier) {
        around.clear();
        solle_space_.neighbours(p, around);
        for (const Stance& q : around) {
          if (cells_of(q).contains(cell) || !seen.insert(q).second) continue;
          next.push_back(q);
          if (relay.crane_stances.size() == limit || in_a_cavity(q) ||
              !usable(q, team.crane.id, {}) || !accept(q))
            continue;
          bool unused = false;
          std::vector<Stance> handoffs = handoffs_to(q, unused);
          if (handoffs.empty()) continue;
          relay.crane_stances.push_back(q);
          relay.handoffs.push_back(std::move(handoffs));
        }
      }
      frontier.swap(next);
    }
  };
  if (site.crane_stances.empty() && !served_directly && !holds.empty()) {
    // A relay, where the structure as it stands has no hand-off stance beside any crane stance of
    // the cell (not only none free now: then the team waits, as elsewhere): the crane takes the
    // voxel where a cargo robot can reach it, a few moves from a holding stance, and walks back
    // holding it. The walk itself is searched in space and time.
    receiving(holds, kRelayMoves, kRelayStances, site, [](const Stance&) { return true; });
    if (!site.crane_stances.empty()) site.holds = std::move(holds);
  }
  if (site.crane_stances.empty()) return std::nullopt;
  site.preferred = static_cast<std::size_t>(
      std::find_if(site.crane_stances.begin(), site.crane_stances.end(), in_the_way) -
      site.crane_stances.begin());
  if (site.preferred == 0) site.preferred = site.crane_stances.size();
  // A relay by choice (ConstructionOptions::relay_moves), into `relay_by_choice` if asked for:
  // the crane holds the voxel from a preferred crane stance of the cell (out of the way where any
  // are), takes it a third of the way along the cargo robot's trip — at a stance up to `reach`
  // moves from one, that many nearer the depots by the landmark distances, less one — and walks
  // back holding it. Not halfway: the crane also hands over, bolts and walks between sites, and
  // with half the walk it became the slower of the two (docs/results.md, "Relays by choice").
  if (relay_by_choice && options_.relay_moves > 0 && site.holds.empty()) {
    PlacementSite& relay = *relay_by_choice;
    relay.holds.assign(site.crane_stances.begin(),
                       site.crane_stances.begin() + static_cast<std::ptrdiff_t>(site.preferred));
    int hold_distance = std::numeric_limits<int>::max();
    for (const Stance& s : relay.holds)
      if (const int d = from_depots_.to(s); d >= 0) hold_distance = std::min(hold_distance, d);
    const int reach =
        hold_distance == std::numeric_limits<int>::max()
            ? 0
            : static_cast<int>(std::min<std::int64_t>(options_.relay_moves, hold_distance / 3));
    if (reach >= kMinRelayMoves) {
      receiving(relay.holds, reach, kRelayStances, relay, [&](const Stance& q) {
        const int d = from_depots_.to(q);
        return d >= 0 && d <= hold_distance - reach + 1;
      });
    }
    if (relay.crane_stances.empty()) {
      relay.holds.clear();  // none: the voxel is placed from its own site
    } else {
      relay.bolter_cells = site.bolter_cells;
      relay.preferred = relay.crane_stances.size();
    }
  }
  return site;
}

// --- One placement ------------------------------------------------------------------------

// Claim, bolter, crane, cargo, bolting — or, if a robot cannot be served for now, the claim is
// given up and every reservation it made is undone. With ways home that give way
// (WayHome::yield), those in the placement's way are released first
// (make_way) and planned again once it is; if one cannot be, all goes back and the placement is
// planned with them as they were.
bool Builder::place(std::size_t k, VoxelId voxel, const PlacementSite& site, std::int64_t now,
                    std::int64_t handoff_after) {
  Team& team = teams_[k];
  const Saved<Cell> bolter_before(team.bolter, std::max(now, team.bolter.available));
  const Saved<Stance> crane_before(team.crane, std::max(now, team.crane.available));
  std::vector<Yielding> yielding;
  if (way_home_ == WayHome::yield) yielding = make_way(team, voxel, site, now);
  std::optional<Saved<Stance>> cargo_before;  // to undo the cargo robot's trip, if ways home yield
  if (!yielding.empty()) cargo_before.emplace(team.cargo, now);
  std::optional<Delivery> delivery =
      plan_placement(team, voxel, site, now, handoff_after, bolter_before, crane_before);
  if (!yielding.empty()) {
    if (delivery && plan_ways_home_again(yielding)) {
      ways_home_yielded_ += yielding.size();
    } else {
      if (delivery) {
        // Back as it was, every new path released before an old one is reserved again; then
        // the placement as it would have been planned with the ways home as they were.
        for (const Yielding& y : yielding) soll_.release_from(y.robot->id, move_after(y.from));
        soll_.release_from(team.cargo.id, move_after(cargo_before->start));
        soll_.release_from(team.crane.id, move_after(crane_before.start));
        restore<SolleSpace>(soll_, team.crane, crane_before);
        restore<SolleSpace>(soll_, team.cargo, *cargo_before);
        restore<CrawlerSpace>(crawl_, team.bolter, bolter_before);
        soll_.cancel_permanent(cells_[voxel], kStructureOwner);  // planned again below
        ++yields_undone_;
      }
      // Every way home that gave way released before any is restored: one's old path may
      // pass where another now holds still (make_way).
      for (const Yielding& y : yielding) soll_.release_from(y.robot->id, move_after(y.from));
      for (const Yielding& y : yielding) restore<SolleSpace>(soll_, *y.robot, y.before);
      if (delivery)
        delivery =
            plan_placement(team, voxel, site, now, handoff_after, bolter_before, crane_before);
    }
  }
  if (!delivery) return false;
  record_bolting(k, voxel, *delivery);
  return true;
}

// The robots of other teams whose ways home (Member::soft_from) are in the way of placing
// `voxel` at `site` — they pass a preferred crane stance after the crane could first be there,
// where it can park only once they have, or the voxel's cell after the crane could first be at
// any of them, which cannot close before they have (a robot through the cell before that delays
// nothing) — each with its way home from max(soft_from, now) released. A crane waiting for a
// stance to be free for ever mostly waited for such a way home, which the robot's next trip would
// mostly replace anyway. O(runs of those cells from then on).
std::vector<Builder::Yielding> Builder::make_way(const Team& team, VoxelId voxel,
                                                 const PlacementSite& site, std::int64_t now) {
  std::vector<std::pair<RobotId, Tick>> holders;
  const std::int64_t crane_from = std::max(now, team.crane.available);
  const Stance crane_at = team.crane.at(crane_from);
  Tick first_reach = kForever;  // the earliest the crane could be at any preferred stance
  for (std::size_t i = 0; i < site.preferred; ++i) {
    const Stance& s = site.crane_stances[i];
    const Tick reach = instant(crane_from + fewest_moves(crane_at, s));
    first_reach = std::min(first_reach, reach);
    for (const Cell& c : stance_cells(s)) soll_.holders_from(c, reach, team.crane.id, holders);
  }
  soll_.holders_from(cells_[voxel], first_reach == kForever ? instant(now) : first_reach,
                     team.crane.id, holders);
  std::vector<Yielding> yielding;
  for (const auto& [id, last] : holders) {
    Member<Stance>* robot = id < solle_by_id_.size() ? solle_by_id_[id] : nullptr;
    if (!robot || robot == &team.cargo || robot->soft_from == kNever || stopped_[id]) continue;
    const std::int64_t from = std::max(robot->soft_from, now);
    if (last < move_after(from)) continue;  // held before its way home can change
    if (std::any_of(yielding.begin(), yielding.end(),
                    [&](const Yielding& y) { return y.robot == robot; }))
      continue;
    yielding.push_back({robot, from, Saved<Stance>(*robot, from)});
    soll_.release_from(robot->id, move_after(from));
    robot->keep_until(from);
    // It stands where it is for the first yield_hold steps, as far as no one else holds its
    // cells then (ConstructionOptions::yield_hold): the placement is planned around that, and its
    // way home, planned again after it, starts from there.
    for (const Cell& c : stance_cells(robot->at(from)))
      for (Tick t = move_after(from); t <= instant(from + options_.yield_hold); ++t)
        soll_.reserve(c, t, robot->id);
  }
  return yielding;
}

// The ways home that gave way, planned again from where they were released, around everything
// planned since; false at the first that cannot be (those before it stay planned).
// They are searched by weighted A* (kYieldedHomeWeight): when they were planned first they were
// the shortest, and the robot's next trip mostly replaces them.
bool Builder::plan_ways_home_again(std::vector<Yielding>& yielding) {
  home_weight_ = kYieldedHomeWeight;
  bool all = true;
  for (Yielding& y : yielding) {
    if (!plan(solle_space_, soll_, *y.robot, y.from, {}, false)) {
      all = false;
      break;
    }
    y.robot->soft_from = y.from;
  }
  home_weight_ = 1;
  return all;
}

// Claim, bolter, crane, cargo: the paths of one placement, or nullopt with nothing changed.
std::optional<Delivery> Builder::plan_placement(Team& team, VoxelId voxel,
                                                const PlacementSite& site, std::int64_t now,
                                                std::int64_t handoff_after,
                                                const Saved<Cell>& bolter_before,
                                                const Saved<Stance>& crane_before) {
  const std::int64_t cell_ready = close_cell(voxel);
  const Leg<Cell> bolter = send_bolter(team, site, bolter_before.start);
  std::optional<Delivery> delivery;
  if (bolter) {
    delivery = send_crane_and_cargo(team, site, bolter.arrival(),
                                    std::max(cell_ready, handoff_after), now, crane_before);
  }
  if (!delivery) {
    if (bolter) restore<CrawlerSpace>(crawl_, team.bolter, bolter_before);
    undo_claim(cells_[voxel]);
  }
  return delivery;
}

// Claim: the cell is closed to SOLL-E bodies from the first tick nobody holds it any more (so no
// later path puts a foot on a face it will cover). Returns the first step it is free for the voxel.
std::int64_t Builder::close_cell(VoxelId voxel) {
  const Cell& cell = cells_[voxel];
  const Tick closed_from = soll_.free_for_ever_from(cell);
  soll_.reserve_from(cell, closed_from, kStructureOwner);
  closed_from_[voxel] = closed_from;
  return (closed_from + 1) / 2;
}

// Bolter: to an occupied cell face-adjacent to the voxel, where it parks.
Leg<Cell> Builder::send_bolter(Team& team, const PlacementSite& site, std::int64_t start) {
  MultiLabelRequest<Cell> request;
  request.park = site.bolter_cells;
  return plan(crawler_space_, crawl_, team.bolter, start, request, true);
}

// Crane, then cargo. The crane parks at the preferred stance it reaches first; if the cargo robot
// then can never hand off to it (the crane down in a pit walls its own hand-off stances in, say),
// the crane tries the site without that stance, a few times, and then the fallback stances (in
// cells still to be built) the same way. A search that only ran out of expansions ends the claim.
// On failure the crane's reservations are restored.
std::optional<Delivery> Builder::send_crane_and_cargo(Team& team, const PlacementSite& site,
                                                      std::int64_t bolter_arrival,
                                                      std::int64_t cell_ready, std::int64_t now,
                                                      const Saved<Stance>& crane_before) {
  const Timings& time = timings();
  const std::span<const Stance> stances(site.crane_stances);
  const std::array groups{stances.first(site.preferred), stances.subspan(site.preferred)};
  for (const std::span<const Stance> group : groups) {
    std::vector<Stance> choices(group.begin(), group.end());
    for (int attempt = 0; attempt < kCraneAttempts && !choices.empty(); ++attempt) {
      MultiLabelRequest<Stance> crane_request;
      crane_request.park = choices;
      const Leg<Stance> crane =
          plan(solle_space_, soll_, team.crane, crane_before.start, crane_request, true);
      if (!crane) {
        if (crane.is_blocked()) break;  // walled off from this group: try the next
        return std::nullopt;
      }
      const Stance crane_stance = crane.path.poses.back();
      const auto chosen = static_cast<std::size_t>(
          std::find(site.crane_stances.begin(), site.crane_stances.end(), crane_stance) -
          site.crane_stances.begin());
      // The cargo robot hands off once crane and bolter are in place.
      const std::int64_t ready =
          std::max({crane.arrival(), bolter_arrival - time.handoff, cell_ready});
      std::optional<Saved<Stance>> cargo_before;  // a relay may have to undo the cargo's trip
      if (!site.holds.empty()) cargo_before.emplace(team.cargo, now);
      Leg<Stance> relay;  // a relay's walk, holding the voxel, from the hand-off to a hold
      bool walked = false;
      std::optional<Saved<Stance>> receiving;  // the crane before its walk
      const auto plan_walk = [&](std::int64_t handed_at) {
        MultiLabelRequest<Stance> walk;
        walk.park = site.holds;
        receiving.emplace(team.crane, handed_at + time.handoff);
        relay = plan(solle_space_, soll_, team.crane, handed_at + time.handoff, walk, true);
        walked = true;
        return static_cast<bool>(relay);
      };
      // With relays by choice the crane's walk is planned as soon as the hand-off's step is known,
      // before the cargo robot's way home where that is planned on its own (so that the way home
      // does not go round a crane parked at the receiving stance for ever); without them, after
      // the cargo robot's whole path, as before.
      WalkAfter walk_after;
      if (!site.holds.empty() && options_.relay_moves > 0) {
        walk_after.walk = plan_walk;
        walk_after.undo = [&] {
          if (relay) restore<SolleSpace>(soll_, team.crane, *receiving);
          relay = {};
          walked = false;
        };
      }
      const Leg<Stance> cargo = send_cargo(team, site.handoffs[chosen], ready, now, walk_after);
      if (cargo && !site.holds.empty()) {
        if (!walked) plan_walk(cargo.path.goal_times[1]);
        if (!relay) restore<SolleSpace>(soll_, team.cargo, *cargo_before);
      }
      if (cargo && (site.holds.empty() || relay)) {
        const std::int64_t loaded_at = cargo.path.goal_times[0];
        const std::int64_t handed_at = cargo.path.goal_times[1];
        return Delivery{cargo.at(loaded_at), loaded_at, handed_at,
                        relay ? relay.arrival() : handed_at + time.handoff};
      }
      restore<SolleSpace>(soll_, team.crane, crane_before);
      // Only a crane that walls the hand-off (or its walk) in for good is worth moving; a robot
      // that only ran out of search (late, or held up in traffic) will not do better with the
      // crane elsewhere.
      if (!(cargo ? relay : cargo).is_blocked()) return std::nullopt;
      std::erase(choices, crane_stance);
    }
  }
  return std::nullopt;
}

// Cargo: from where it is to the depot (load), then to a hand-off stance, where the hand-off starts
// once crane and bolter are in place (`ready`), then on towards its endpoint. It sets out so as to
// reach the hand-off about then (the depot's own pacing is already in the claim's time).
Leg<Stance> Builder::send_cargo(Team& team, const std::vector<Stance>& handoffs, std::int64_t ready,
                                std::int64_t now, const WalkAfter& walk_after) {
  const Timings& time = timings();
  // A hand-off stance the crane's park and the closed cell wall in would leave the cargo robot no
  // way home: the search would exhaust every safe interval around it to find that out (41 % of
  // the expansions of a 4,000-voxel build with 32 teams and 4 depots). Such stances are dropped.
  std::vector<Stance> open_handoffs;
  for (const Stance& h : handoffs)
    if (can_leave(solle_space_, h, ready, team.cargo.endpoint, soll_, team.cargo.id, kEscapePoses))
      open_handoffs.push_back(h);
  if (open_handoffs.empty()) {
    Leg<Stance> walled;
    walled.outcome = SearchOutcome::walled_in;
    ++searches_;  // counted as a search given up, as reachable_eventually's walled-in ones are
    ++failed_searches_;
    return walled;
  }
  const std::vector<Stance>& loading = depot_.loading_stances();
  const Stance from = team.cargo.at(now);
  const std::int64_t to_depot = fewest_moves({&from, 1}, loading);
  const std::int64_t to_handoff = fewest_moves(loading, open_handoffs);
  const std::int64_t start =
      std::max(now, ready - (to_depot + time.load + to_handoff) - options_.depot_lead);
  MultiLabelRequest<Stance> request;
  request.goals = {{loading, time.load}, {std::move(open_handoffs), time.handoff, ready}};
  if (way_home_ == WayHome::joint)
    return plan(solle_space_, soll_, team.cargo, start, request, false);
  const bool away = !(team.cargo.at(start) == team.cargo.endpoint);
  auto noted = [&](Leg<Stance> leg) {
    if (!leg && leg.is_blocked() && away) trip_blocked_away_ = true;
    return leg;
  };
  // The trip to the end of the hand-off, then the way home from there; if there is none then,
  // the trip is planned again in one search with the way home (whose timing may need another
  // hand-off stance or time).
  const Saved<Stance> before(team.cargo, start);
  request.ends_at_last_goal = true;
  Leg<Stance> trip = plan(solle_space_, soll_, team.cargo, start, request, false);
  if (!trip) return noted(std::move(trip));
  // A relay's walk that cannot be planned undoes the placement anyway: the trip is kept for the
  // caller to undo.
  if (walk_after.walk && !walk_after.walk(trip.path.goal_times[1])) return trip;
  const Leg<Stance> home = plan(solle_space_, soll_, team.cargo, trip.arrival(), {}, false);
  if (!home) {
    if (walk_after.undo) walk_after.undo();  // planned again below, after the joint search
    restore<SolleSpace>(soll_, team.cargo, before);
    request.ends_at_last_goal = false;
    return noted(plan(solle_space_, soll_, team.cargo, start, request, false));
  }
  team.cargo.soft_from = trip.arrival();
  trip.path.poses.insert(trip.path.poses.end(), home.path.poses.begin() + 1, home.path.poses.end());
  return trip;
}

// Bolting: the crane holds still from the hand-off (or the end of a relay's walk) to the end of the
// bolting, the bolter bolts;
// from then on the voxel is part of the structure. All three stay parked — crane and bolter at
// least until the voxel is bolted — until the team's next placement replans them, or send_home
// when the team has nothing to do.
void Builder::record_bolting(std::size_t k, VoxelId voxel, const Delivery& delivery) {
  Team& team = teams_[k];
  const Cell cell = cells_[voxel];
  const Timings& time = timings();
  depot_.record_load(delivery.loaded_from, delivery.loaded_at, time.load);
  std::int64_t placed_at = delivery.bolt_from + time.bolt;
  team.cargo.available = delivery.handed_at + time.handoff;
  plan_.events.push_back({delivery.loaded_at, PlanEvent::load, team.cargo.id, std::nullopt, cell});
  plan_.events.push_back(
      {delivery.handed_at, PlanEvent::handoff, team.cargo.id, std::nullopt, cell});
  claimed_[voxel] = 1;
  ++claimed_count_;
  ++epoch_;
  // The fault model: a bolt that does not take leaves the voxel in the crane's grip when the
  // bolting ends. The crane carries it back to a depot if it can, and the voxel is claimed again
  // from then; else the team bolts again in place.
  attempts_.push_back(
      {k, voxel, delivery.loaded_at, delivery.handed_at, delivery.bolt_from, placed_at});
  for (int bolts = 1; bolt_fails(); ++bolts) {
    plan_.events.push_back({placed_at, PlanEvent::fail, 0, static_cast<int>(k), cell});
    if (carry_back(team.crane, cell, placed_at)) {
      open_cell_after(voxel, placed_at);
      team.bolter.available = placed_at;
      pending_.push({placed_at, voxel, true});
      ++reopens_pending_;
      attempts_.back().bolted_at = placed_at;
      return;
    }
    if (bolts == kMaxBoltsInPlace)
      throw BuildStalled("team " + std::to_string(k) + " cannot bolt " + geometry::to_string(cell) +
                             " and cannot carry it back",
                         cells_.size() - claimed_count_);
    placed_at += time.bolt;
  }
  team.crane.available = team.bolter.available = placed_at;
  attempts_.back().bolted_at = placed_at;
  plan_.events.push_back({placed_at, PlanEvent::place, 0, static_cast<int>(k), cell});
  pending_.push({placed_at, voxel, false});
  placed_at_[voxel] = placed_at;
}

// A draw of the fault model: true if a bolting fails. Draws nothing at rate 0, so a fault-free
// build is the same with and without the model.
bool Builder::bolt_fails() {
  if (options_.placement_failure_rate <= 0) return false;
  return std::bernoulli_distribution(options_.placement_failure_rate)(faults_);
}

// A voxel held by a SOLL-E that cannot place it (a crane after a failed bolt, a cargo robot after a
// stop): from `from` the robot carries it to a depot, unloads it there for `load` steps (an unload
// event), and goes home. False (and nothing changed) if no such path can be planned now.
bool Builder::carry_back(Member<Stance>& robot, const Cell& cell, std::int64_t from) {
  MultiLabelRequest<Stance> request;
  request.goals = {{depot_.loading_stances(), timings().load}};
  const Leg<Stance> leg = plan(solle_space_, soll_, robot, from, request, false);
  if (!leg) return false;
  const std::int64_t unloaded_at = leg.path.goal_times[0];
  depot_.record_load(leg.at(unloaded_at), unloaded_at, timings().load);
  plan_.events.push_back({unloaded_at, PlanEvent::unload, robot.id, std::nullopt, cell});
  robot.available = leg.arrival();
  returns_.push_back({robot.id, cell, from, unloaded_at});
  return true;
}

// A claimed cell whose voxel will not be placed: open to SOLL-E bodies again after step t (the
// crane lifts the voxel out then).
void Builder::open_cell_after(VoxelId voxel, std::int64_t t) {
  const Cell& cell = cells_[voxel];
  soll_.cancel_permanent(cell, kStructureOwner);
  const RobotId owner = closing_owner(voxel);
  soll_.release_from(owner, move_after(t));
  for (Tick u = closed_from_[voxel]; u <= instant(t); ++u) soll_.reserve(cell, u, owner);
}

// The step after which no robot has anything planned.
std::int64_t Builder::horizon() const {
  std::int64_t last = 0;
  for (const RobotTrajectory& r : plan_.robots)
    last = std::max(last, static_cast<std::int64_t>(r.steps()) - 1);
  return last;
}

// True if `c` is the cell above a depot: a SOLL-E with a cell there has a foot on it.
bool Builder::on_a_depot(const Cell& c) const {
  return c.z == 1 && std::find(site_.depots.begin(), site_.depots.end(), BaseCell{c.x, c.y}) !=
                         site_.depots.end();
}

// The robots that stopped for good with a foot on a depot, if they block every depot ("robot R
// stopped for good at step T on the depot at [x, y], ..."), else "". Every loading stance has a
// foot on its depot's top face (depot_stances), so a robot standing there blocks every load from
// it. O(stops · depots).
std::string Builder::stopped_on_every_depot() const {
  std::vector<BaseCell> blocked;
  std::string named;
  for (const RobotStop& stop : stops_done_) {
    const RobotTrajectory& r = plan_.robots[stop.robot];
    if (r.kind != RobotKind::soll_e) continue;
    for (const Cell& c : stance_cells(r.stances.back())) {
      const BaseCell below{c.x, c.y};
      if (!on_a_depot(c) || std::find(blocked.begin(), blocked.end(), below) != blocked.end())
        continue;
      blocked.push_back(below);
      named += std::string(named.empty() ? "" : ", ") + "robot " + std::to_string(stop.robot) +
               " stopped for good at step " + std::to_string(stop.t) + " on the depot at [" +
               std::to_string(c.x) + ", " + std::to_string(c.y) + "]";
    }
  }
  return !site_.depots.empty() && blocked.size() == site_.depots.size() ? named : "";
}

// Robot `stop.robot` stops for good at step t = stop.t (docs/robot-model.md, "Faults"). What every
// robot does up to t stands; so does what it has in hand at t and can finish without moving —
// a load, a hand-off between two running robots, a bolting with a running bolter, an unload —
// and everything else planned after t is given up: claims whose hand-off has not happened are
// undone (their voxels claimable again), a voxel a running robot then holds is carried back to a
// depot, one the stopped robot holds is lost with it. Every running robot is parked where its
// kept plan ends, to be planned again; the stopped one stands where it is for ever; its team
// takes no more work. O(attempts + events + robots · their reservations after t).
void Builder::stop_robot(const RobotStop& stop) {
  const std::int64_t t = stop.t;
  const Timings& time = timings();
  apply_placements_until(t);
  stopped_[stop.robot] = 1;
  const std::size_t retired_team = stop.robot / 3;
  retired_[retired_team] = 1;
  order_->retire(retired_team);
  stops_done_.push_back(stop);
  auto alive = [&](RobotId id) { return !stopped_[id]; };

  std::vector<std::int64_t> keep(plan_.robots.size(), t);  // each robot's plan stands up to this
  struct Drop {  // events of this type and cell after a step are given up
    PlanEvent::Type type;
    Cell cell;
    std::int64_t after;
  };
  std::vector<Drop> drops;
  auto drop_after = [&](const Cell& cell, std::int64_t after,
                        std::initializer_list<PlanEvent::Type> types) {
    for (const PlanEvent::Type type : types) drops.push_back({type, cell, after});
  };
  std::vector<std::pair<RobotId, Cell>> carry;            // running robots left holding a voxel
  std::vector<VoxelId> undone;                            // claims given up
  std::vector<std::pair<VoxelId, std::int64_t>> failing;  // boltings failing: voxel, step

  std::vector<Attempt> kept_attempts;
  for (const Attempt& a : attempts_) {
    if (a.bolted_at <= t) {
      kept_attempts.push_back(a);
      continue;
    }
    const RobotId cargo = static_cast<RobotId>(3 * a.team), crane = cargo + 1, bolter = cargo + 2;
    const Cell cell = cells_[a.voxel];
    const bool handed =
        a.handed_at <= t && (a.handed_at + time.handoff <= t || (alive(cargo) && alive(crane)));
    if (!handed) {  // the hand-off has not happened: the claim is given up
      drop_after(cell, t, {PlanEvent::place, PlanEvent::fail, PlanEvent::unload});
      drop_after(cell, t - 1, {PlanEvent::handoff});  // one begun at t does not finish either
      if (a.loaded_at > t) {
        drop_after(cell, t, {PlanEvent::load});
      } else if (alive(cargo)) {  // it has (or is loading) the voxel: it takes it back
        keep[cargo] = std::max(keep[cargo], a.handed_at <= t ? t : a.loaded_at + time.load);
        carry.emplace_back(cargo, cell);
      }
      undone.push_back(a.voxel);
      continue;
    }
    if (alive(cargo)) keep[cargo] = std::max(keep[cargo], a.handed_at + time.handoff);
    if (!alive(crane) && t < a.bolt_from) {  // it stopped on a relay's walk: the voxel is lost
      drop_after(cell, t, {PlanEvent::place, PlanEvent::fail, PlanEvent::unload});
      undone.push_back(a.voxel);
      continue;
    }
    if (alive(bolter)) {  // the bolting ends as planned; a failed one's voxel is carried back
      keep[crane] = std::max(keep[crane], a.bolted_at);
      keep[bolter] = std::max(keep[bolter], a.bolted_at);
      kept_attempts.push_back(a);
      const bool fails = std::any_of(returns_.begin(), returns_.end(), [&](const Return& r) {
        return r.robot == crane && r.cell == cell && r.held_from == a.bolted_at;
      });
      if (fails) {  // its carry-back is planned again from then (or lost with a stopped crane)
        drop_after(cell, t, {PlanEvent::unload});
        if (alive(crane)) carry.emplace_back(crane, cell);
      }
      continue;
    }
    // The bolter stopped while bolting: the bolting in progress ends without the bolt taking.
    std::int64_t end = a.bolt_from + time.bolt;
    while (end <= t) end += time.bolt;
    drop_after(cell, t, {PlanEvent::place, PlanEvent::fail, PlanEvent::unload});
    failing.emplace_back(a.voxel, end);
    if (alive(crane)) {
      keep[crane] = std::max(keep[crane], end);
      carry.emplace_back(crane, cell);
    }
    Attempt failed = a;
    failed.bolted_at = end;
    kept_attempts.push_back(failed);
  }
  attempts_ = std::move(kept_attempts);
  std::vector<Return> kept_returns;
  for (const Return& r : returns_) {
    // One that sets out after t belongs to a bolting above (its unload given up with it).
    if (r.held_from > t) continue;
    if (r.unloaded_at + time.load <= t || (r.unloaded_at <= t && alive(r.robot))) {
      if (r.unloaded_at + time.load > t)
        keep[r.robot] = std::max(keep[r.robot], r.unloaded_at + time.load);
      kept_returns.push_back(r);
      continue;
    }
    if (r.unloaded_at > t) {  // on its way with the voxel: planned again from t (or lost with it)
      drop_after(r.cell, t, {PlanEvent::unload});
      if (alive(r.robot)) carry.emplace_back(r.robot, r.cell);
    }
  }
  returns_ = std::move(kept_returns);

  // The events given up, and the claims: their cells open, their voxels claimable again.
  std::erase_if(plan_.events, [&](const PlanEvent& e) {
    return e.cell && std::any_of(drops.begin(), drops.end(), [&](const Drop& d) {
             return d.type == e.type && d.cell == *e.cell && e.t > d.after;
           });
  });
  std::vector<Pending> pending;
  for (; !pending_.empty(); pending_.pop()) pending.push_back(pending_.top());
  for (const Pending& p : pending) {
    const bool gone = std::find(undone.begin(), undone.end(), p.voxel) != undone.end() ||
                      std::any_of(failing.begin(), failing.end(),
                                  [&](const auto& f) { return f.first == p.voxel; });
    if (!gone) {
      pending_.push(p);
    } else if (p.reopen) {
      --reopens_pending_;
    }
  }
  for (const VoxelId v : undone) {
    soll_.cancel_permanent(cells_[v], kStructureOwner);
    soll_.release_from(closing_owner(v), instant(t));
    claimed_[v] = 0;
    placed_at_[v] = kNever;
    --claimed_count_;
    order_->unclaimed(v);
  }
  for (const auto& [v, end] : failing) {
    plan_.events.push_back({end, PlanEvent::fail, 0, static_cast<int>(retired_team), cells_[v]});
    open_cell_after(v, end);
    placed_at_[v] = kNever;
    pending_.push({end, v, true});
    ++reopens_pending_;
  }

  // Every robot's plan cut where it stands, then parked there (the stopped one for ever).
  auto cut = [&](auto& member, ReservationTable& table) {
    const std::int64_t at = alive(member.id) ? keep[member.id] : t;
    member.keep_until(at);
    table.release_from(member.id, move_after(at));
  };
  auto park = [&](auto& member, ReservationTable& table) {
    const std::int64_t at = alive(member.id) ? keep[member.id] : t;
    park_at(table, member, member.line->back(), at);
    member.parked = alive(member.id);  // the stopped one is never planned again
    member.available = at;
  };
  for (Team& team : teams_) {
    cut(team.cargo, soll_);
    cut(team.crane, soll_);
    cut(team.bolter, crawl_);
  }
  for (Team& team : teams_) {
    park(team.cargo, soll_);
    park(team.crane, soll_);
    park(team.bolter, crawl_);
  }
  plan_.events.push_back({t, PlanEvent::stop, stop.robot, std::nullopt, std::nullopt});
  refresh_landmark();
  ++epoch_;

  holding_.insert(holding_.end(), carry.begin(), carry.end());
  carry_held_voxels(t);
  if (!holds_a_voxel(retired_team)) send_home(retired_team, t);
}

// The voxels running robots hold after a stop go back to a depot, in rounds (one robot's path
// back may be open only once another's is planned); those that cannot for now stay held, and
// their teams try again when free (claim_every_voxel). O(held² searches).
void Builder::carry_held_voxels(std::int64_t now) {
  const std::size_t scale = std::exchange(budget_scale_, kFreshLookBudget);
  for (bool progress = true; progress && !holding_.empty();) {
    progress = false;
    for (auto it = holding_.begin(); it != holding_.end();) {
      Team& team = teams_[it->first / 3];
      Member<Stance>& robot = it->first % 3 == 0 ? team.cargo : team.crane;
      if (carry_back(robot, it->second, std::max(now, robot.available))) {
        it = holding_.erase(it);
        progress = true;
      } else {
        ++it;
      }
    }
  }
  budget_scale_ = scale;
}

bool Builder::holds_a_voxel(std::size_t team) const {
  return std::any_of(holding_.begin(), holding_.end(),
                     [&](const auto& held) { return held.first / 3 == team; });
}

// A voxel whose bolt failed may be claimed again (by any team): from the step the failure is
// known, as the robots would learn of it.
void Builder::reopen(VoxelId voxel) {
  claimed_[voxel] = 0;
  --claimed_count_;
  --reopens_pending_;
  order_->unclaimed(voxel);
  ++epoch_;
}

// Release: a claim given up opens its cell again.
void Builder::undo_claim(const Cell& cell) {
  soll_.cancel_permanent(cell, kStructureOwner);
  ++undone_claims_;
}

bool Builder::send_home(std::size_t k, std::int64_t now) {
  Team& team = teams_[k];
  bool moved = false;
  for (Member<Stance>* robot : {&team.cargo, &team.crane}) {
    if (!robot->parked) continue;
    const std::int64_t from = std::max(now, robot->available);
    if (plan(solle_space_, soll_, *robot, from, {}, false)) {
      robot->soft_from = from;
      moved = true;
    }
  }
  if (team.bolter.parked)
    moved |= static_cast<bool>(
        plan(crawler_space_, crawl_, team.bolter, std::max(now, team.bolter.available), {}, false));
  if (moved) ++epoch_;
  return moved;
}

void Builder::apply_placements_until(std::int64_t t) {
  while (!pending_.empty() && pending_.top().t <= t) {
    const Pending next = pending_.top();
    pending_.pop();
    if (next.reopen) {
      reopen(next.voxel);
      continue;
    }
    const VoxelId v = next.voxel;
    structure_.place(cells_[v]);
    placed_[v] = 1;
    ++placed_total_;
    ++epoch_;
    order_->placed(v);
    // The landmark takes in the stances on the new voxel at once (it stays a valid bound), and is
    // recomputed every kLandmarkRefresh placements, and no more often than every 1/32 of those
    // made so far, so the searches of the whole build cost O(n log n) (each is O(structure)).
    if (++placed_since_landmark_ >= std::max(kLandmarkRefresh, placed_total_ / 32))
      refresh_landmark();
    else
      lower_landmark(cells_[v]);
  }
}

// The reservation tables keep every run of the whole build unless told to forget; this forgets
// what lies before the earliest step any search can still start at: the claims' `now` (which only
// grows, but for a robot stop, which plans again from its step: the next stop's step is a bound
// too), and for each team with a parked robot the step send_everyone_home would plan it from.
// Every query comes at or after that step, so the plan is the same; the memory of a long build
// stays that of its recent past. O(cells + runs) every kForgetEvery steps.
void Builder::forget_the_past(std::int64_t now) {
  std::int64_t earliest = now;
  if (next_stop_ < stops_.size()) earliest = std::min(earliest, stops_[next_stop_].t);
  for (const Team& team : teams_) {
    const std::int64_t home_from = team.cargo.available;
    if (team.cargo.parked) earliest = std::min(earliest, home_from);
    if (team.crane.parked) earliest = std::min(earliest, std::max(home_from, team.crane.available));
    if (team.bolter.parked)
      earliest = std::min(earliest, std::max(home_from, team.bolter.available));
  }
  if (earliest < forgotten_before_ + kForgetEvery) return;
  soll_.forget_before(instant(earliest));
  crawl_.forget_before(instant(earliest));
  forgotten_before_ = earliest;
}

void Builder::refresh_landmark() {
  from_depots_ = LandmarkDistances<SolleSpace>(solle_space_, depot_.loading_stances());
  placed_since_landmark_ = 0;
}

// Every stance the placement at `cell` made has a foot on the new voxel (append_stances_on).
void Builder::lower_landmark(const Cell& cell) {
  new_stances_.clear();
  append_stances_on(structure_, cell, solle_space_.model, new_stances_);
  from_depots_.lower(solle_space_, new_stances_);
}

// --- Searches and reservations ------------------------------------------------------------

// Plans `robot`'s path from `start`, keeping its trajectory up to `start` (standing at its end if
// it ended earlier) and replacing the rest; a robot that cannot be served for now is left as it
// was (its reservations restored).
template <class Space, class Pose>
Leg<Pose> Builder::plan(const Space& space, ReservationTable& table, Member<Pose>& robot,
                        std::int64_t start, MultiLabelRequest<Pose> request, bool park) {
  request.start = robot.at(start);
  request.start_time = start;
  request.endpoint = robot.endpoint;
  const Saved<Pose> before(robot, start);
  robot.keep_until(start);
  table.release_from(robot.id, move_after(start));
  Leg<Pose> leg = search(space, table, robot, request);
  leg.start = start;
  if (!leg) {
    ++failed_searches_;
    restore<Space>(table, robot, before);
    return leg;
  }
  reserve_path<Space>(table, leg.path.poses, start, robot.id);
  robot.parked = park;
  robot.soft_from = kNever;
  if (park) park_at(table, robot, leg.path.poses.back(), leg.arrival());
  robot.line->append(leg.path.poses.begin() + 1, leg.path.poses.end());
  return leg;
}

// Most searches need few expansions. One that needs more may be hopeless — robots parked for ever
// (for now) can wall a goal off, or the voxels a trip helps place can shut its way home, and the
// search would wait in vain until its limit — so that is checked then (reachable_eventually: a
// search of the pose graph without time, goal after goal), and the search goes on from where it
// stopped (MultiLabelAStar::resume: no expansion is made twice). The check is O(poses of the
// structure), so it is not made before every search (only after a walled-in one, below): most
// searches succeed within the quick budget, and a walled-in goal whose region is small is found
// exhausted within it. Nor is it let cost more than the expansions a "no" would save: it visits
// at most kCheckVisitsPerExpansion times the search's limit of (pose, goals done) pairs, and
// undecided, the search goes on. That caps the worst case, not the number of checks: on a
// 10^5-voxel block, where most cargo trips run out of their quick budget, the check is 27-28 % of
// the time with the cap or without.
template <class Space, class Pose>
Leg<Pose> Builder::search(const Space& space, const ReservationTable& table,
                          const Member<Pose>& robot, const MultiLabelRequest<Pose>& request) {
  Leg<Pose> leg;
  ++searches_;
  SearchLimits limits = request.goals.empty() ? options_.limits : options_.trip_limits;
  limits.max_expansions *= budget_scale_;
  if (home_weight_ > 1) limits.heuristic_weight = std::max(limits.heuristic_weight, home_weight_);
  SearchLimits quick = limits;
  quick.max_expansions = std::min(quick.max_expansions, kQuickSearch);
  const LandmarkDistances<Space>* landmark = nullptr;
  if constexpr (std::is_same_v<Space, SolleSpace>) landmark = &from_depots_;
  // The check, when the search may go on past the quick budget.
  const bool checkable = limits.max_expansions > kQuickSearch;
  auto is_walled_in = [&] {
    return !reachable_eventually(space, request, table, robot.id,
                                 kCheckVisitsPerExpansion * limits.max_expansions);
  };
  char& walled_last = walled_last_[robot.id];
  // A robot walled in mostly stays so for its next searches (a cargo robot in a pocket of the
  // site with a depot, asked for one voxel after another), so its next search is checked before it
  // starts: a small walled-in region costs the visits of the region, not kQuickSearch expansions.
  // The answer is the one the check after the quick search would give (the same function of the
  // request and the table), so the builder does what it did: a search the check refuses now
  // counts as walled in where the quick search alone would have ended it as exhausted, and the
  // builder treats both alike (Leg::is_blocked). On the 19,534-voxel bunny with 32 teams and four
  // depots the build is the same, 10 % faster to plan.
  // A bolter's searches are always checked first: its graph is the structure's cells, where a
  // "yes" costs the check about what it costs the search (36 expansions a park on the 19,534-voxel
  // bunny), and a bolter walled in by others parked inside a thin part is found at once.
  constexpr bool always_checked_first = std::is_same_v<Space, CrawlerSpace>;
  const bool checked_first = (walled_last || always_checked_first) && checkable;
  bool walled_in = checked_first && is_walled_in();
  if (!walled_in) {
    MultiLabelAStar<Space> astar(space, table, robot.id, thread_search_memory<Pose>(), landmark);
    leg.path = astar.solve(request, quick);
    if (leg.path.status.code == PlannerStatus::expansion_limit && checkable) {
      walled_in = !checked_first && is_walled_in();
      if (!walled_in) leg.path = astar.resume(limits.max_expansions);
    }
  }
  walled_last = walled_in;
  expansions_ += leg.path.expansions;
  // No path through space and time (the search covers all of time): not with these reservations.
  leg.outcome = walled_in                      ? SearchOutcome::walled_in
                : leg.path.status              ? SearchOutcome::solved
                : leg.path.status.is_no_path() ? SearchOutcome::no_path
                                               : SearchOutcome::out_of_budget;
  if (leg.outcome != SearchOutcome::solved) failed_expansions_ += leg.path.expansions;
  return leg;
}

template <class Pose>
void Builder::park_at(ReservationTable& table, const Member<Pose>& robot, const Pose& pose,
                      std::int64_t from) {
  std::vector<Cell> cells;
  if constexpr (std::is_same_v<Pose, Stance>) {
    SolleSpace::cells(pose, cells);
  } else {
    CrawlerSpace::cells(pose, cells);
  }
  for (const Cell& c : cells) {
    if (!table.reserve_from(c, instant(from), robot.id))
      throw std::logic_error("robot " + std::to_string(robot.id) +
                             " cannot park where planned, in " + geometry::to_string(c) +
                             " from step " + std::to_string(from));
  }
}

template <class Space, class Pose>
void Builder::restore(ReservationTable& table, Member<Pose>& robot, const Saved<Pose>& saved) {
  table.release_from(robot.id, move_after(saved.start));
  PoseRuns<Pose>& line = *robot.line;
  line.resize(saved.kept);
  line.append(saved.tail);
  robot.parked = saved.parked;
  robot.soft_from = saved.soft_from;
  const auto last = static_cast<std::int64_t>(line.size()) - 1;
  if (last > saved.start) {
    const PoseRuns<Pose> rest = line.suffix(static_cast<std::size_t>(saved.start));
    reserve_path<Space>(table, std::vector<Pose>(rest.begin(), rest.end()), saved.start, robot.id);
  }
  if (saved.parked) park_at(table, robot, line.back(), std::max(last, saved.start));
}

}  // namespace

ConstructionResult build_with_teams(const Scenario& scenario, const ConstructionOptions& options) {
  return Builder(scenario, options).run();
}

}  // namespace voxplan::planning::detail
