#include "voxplan/planning/construction/construction.hpp"

#include <array>
#include <chrono>
#include <limits>
#include <optional>
#include <queue>
#include <random>
#include <span>
#include <tuple>
#include <type_traits>
#include <unordered_map>

#include "voxplan/graphs/build_order.hpp"
#include "voxplan/planning/construction/team_assignment.hpp"
#include "voxplan/planning/search/reachability.hpp"
#include "voxplan/planning/search/reserve_path.hpp"
#include "voxplan/planning/search/robot_spaces.hpp"
#include "voxplan/planning/site/depot.hpp"

namespace voxplan::planning {

std::string_view to_string(OrderKind kind) { return kind == OrderKind::paper ? "paper" : "sorted"; }

namespace {

using geometry::VoxelId;
constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
/// Expansions a search may take before its request is checked for reachability.
constexpr std::size_t kQuickSearch = 10'000;
/// Crane stances of each group (preferred, fallback) a placement tries before the claim is undone
/// (see Builder::place).
constexpr int kCraneAttempts = 3;

bool before_in_sorted_order(const Cell& a, const Cell& b) {
  return std::tie(a.z, a.y, a.x) < std::tie(b.z, b.y, b.x);
}

// The face-neighbours of `c` that come before it in (z, y, x) order: below, -y and -x.
constexpr std::array<Direction, 3> kEarlier{Direction::minus_z, Direction::minus_y,
                                            Direction::minus_x};

}  // namespace

std::vector<Cell> sorted_build_order(const geometry::Configuration& target) {
  std::vector<Cell> order(target.cells().begin(), target.cells().end());
  std::sort(order.begin(), order.end(), before_in_sorted_order);
  for (const Cell& c : order) {
    if (c.z == 1) continue;
    const bool attached = std::any_of(kEarlier.begin(), kEarlier.end(), [&](Direction d) {
      return target.contains(geometry::neighbour(c, d));
    });
    if (!attached) {
      throw SortedOrderCannotBuild(
          "the sorted (z, y, x) order cannot build this configuration: voxel " +
              geometry::to_string(c) +
              " has no face-neighbour before it to attach to (an overhang); use the paper's order",
          c);
    }
  }
  return order;
}

BuildTimeBounds build_time_bounds(const Scenario& site, std::span<const Stance> cargo_endpoints,
                                  std::size_t teams, const Timings& timings) {
  BuildTimeBounds bounds;
  const auto cells = site.target.cells();
  if (cells.empty() || teams == 0) return bounds;
  const Cell depot{site.depot.x, site.depot.y, 1};  // the cell a loading robot's foot faces into
  // Moves from a loading stance to a hand-off stance for v: a loading robot has a cell at `depot`
  // and its other cell within 2 of it; a hand-off stance has a cell within 2 of v (next to the
  // crane, next to v); a move keeps one cell and puts the other within 2 of it, so the nearest
  // cell to v gets at most 2 closer per move.
  auto trip = [&](const Cell& v) -> std::int64_t {
    return std::max(0, (geometry::manhattan_distance(depot, v) - 4 + 1) / 2);
  };
  // First arrival at a loading stance.
  std::int64_t first = kNever;
  const Face depot_top{{site.depot.x, site.depot.y, 0}, Direction::plus_z};
  for (const Stance& s : cargo_endpoints) {
    const int d = std::min(face_distance(s.a, depot_top),
                           face_distance(s.b, depot_top));
    first = std::min<std::int64_t>(first, (d + 3) / 4);
  }
  if (first == kNever) first = 0;
  std::int64_t nearest = kNever, farthest = 0, total = 0;
  int closest_to_depot = std::numeric_limits<int>::max();
  for (const Cell& v : cells) {
    const std::int64_t m = trip(v);
    nearest = std::min(nearest, m);
    farthest = std::max(farthest, m);
    total += timings.load + timings.handoff + 2 * m;
    closest_to_depot = std::min(closest_to_depot, geometry::manhattan_distance(depot, v));
  }
  // A loading robot holds the depot cell from the move in to the move out: load + 2 steps between
  // consecutive loads, unless a robot could hand off without leaving the depot cell (only when a
  // voxel lies within 2 of it), then load + hand-off.
  const std::int64_t gap =
      timings.load + (closest_to_depot > 2 ? 2 : std::min(2, std::max(1, timings.handoff)));
  const auto n = static_cast<std::int64_t>(cells.size());
  bounds.depot = first + (n - 1) * gap + timings.load + nearest + timings.handoff + timings.bolt;
  const auto k = static_cast<std::int64_t>(teams);
  const std::int64_t shared = total - k * farthest;
  bounds.work = first + timings.bolt + std::max<std::int64_t>(0, (shared + k - 1) / k);
  bounds.work = std::max(bounds.work, first + timings.load + nearest + timings.handoff + timings.bolt);
  return bounds;
}

std::array<RoleUsage, 3> role_usage(const Plan& plan, std::int64_t build_time) {
  std::array<RoleUsage, 3> usage{};
  if (build_time <= 0) return usage;
  const auto steps = static_cast<std::size_t>(build_time);
  // Working steps from the events: loads and hand-offs of the cargo robots; for each placement,
  // the crane from the hand-off to the end of the bolting and the bolter during the bolting.
  std::vector<std::vector<char>> working(plan.robots.size(), std::vector<char>(steps, 0));
  auto mark = [&](std::size_t r, std::int64_t from, std::int64_t to) {
    for (std::int64_t t = std::max<std::int64_t>(0, from); t < to && t < build_time; ++t)
      working[r][static_cast<std::size_t>(t)] = 1;
  };
  std::unordered_map<RobotId, std::size_t> by_id;
  for (std::size_t i = 0; i < plan.robots.size(); ++i) by_id[plan.robots[i].id] = i;
  // The last hand-off of each team's cargo robot, to find the crane's holding interval.
  std::unordered_map<int, std::int64_t> last_handoff;
  for (const PlanEvent& e : plan.events) {
    if (e.type == PlanEvent::load || e.type == PlanEvent::handoff) {
      const auto it = by_id.find(e.robot);
      if (it == by_id.end()) continue;
      const int duration = e.type == PlanEvent::load ? plan.timings.load : plan.timings.handoff;
      mark(it->second, e.t, e.t + duration);
      if (e.type == PlanEvent::handoff && plan.robots[it->second].team)
        last_handoff[*plan.robots[it->second].team] = e.t;
    } else if (e.team) {
      const std::int64_t start =
          last_handoff.count(*e.team) ? last_handoff[*e.team] : e.t - plan.timings.bolt;
      for (std::size_t i = 0; i < plan.robots.size(); ++i) {
        const RobotTrajectory& r = plan.robots[i];
        if (r.team != e.team) continue;
        if (r.role == Role::crane) mark(i, start, e.t);
        if (r.role == Role::bolter) mark(i, e.t - plan.timings.bolt, e.t);
      }
    }
  }
  std::array<std::size_t, 3> count{};
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    const RobotTrajectory& r = plan.robots[i];
    if (r.role == Role::free) continue;
    const auto role = static_cast<std::size_t>(r.role);
    std::size_t busy = 0, waiting = 0;
    for (std::size_t t = 0; t < steps && t + 1 < r.steps(); ++t) {
      const bool moved = r.kind == RobotKind::soll_e ? !(r.stances[t] == r.stances[t + 1])
                                                     : !(r.cells[t] == r.cells[t + 1]);
      const bool home = r.kind == RobotKind::soll_e ? r.stances[t] == r.stances.front()
                                                    : r.cells[t] == r.cells.front();
      if (moved || working[i][t]) {
        ++busy;
      } else if (!home) {
        ++waiting;
      }
    }
    usage[role].busy += static_cast<double>(busy) / static_cast<double>(steps);
    usage[role].waiting += static_cast<double>(waiting) / static_cast<double>(steps);
    ++count[role];
  }
  for (std::size_t role = 0; role < 3; ++role) {
    if (count[role] == 0) continue;
    usage[role].busy /= static_cast<double>(count[role]);
    usage[role].waiting /= static_cast<double>(count[role]);
  }
  return usage;
}

namespace {

// One robot of a team: its trajectory so far and when it is next free.
template <class Pose>
struct Member {
  RobotId id = 0;
  Pose endpoint;
  std::vector<Pose>* line = nullptr;  // the plan's trajectory of this robot
  std::int64_t available = 0;         // first step it may be given a new path from
  bool parked = false;                // its last path ends parked away from its endpoint
  const Pose& at(std::int64_t t) const {
    return (*line)[static_cast<std::size_t>(std::min<std::int64_t>(
        t, static_cast<std::int64_t>(line->size()) - 1))];
  }
};

struct Team {
  Member<Stance> cargo, crane;
  Member<Cell> bolter;
  std::optional<NodeId> node;  // paper order: the node it works on
};

// A site for one placement, as found on the current structure.
struct Site {
  std::vector<Cell> bolter_cells;
  /// The first `preferred` stand outside cells still to be built (all of them if none does); the
  /// rest are the fallback.
  std::vector<Stance> crane_stances;
  std::vector<std::vector<Stance>> handoffs;  // per crane stance
  std::size_t preferred = 0;
};

class Builder {
 public:
  Builder(const Scenario& scenario, const ConstructionOptions& options)
      : options_(options),
        site_(site_for_robots(scenario, 2 * options.teams)),
        structure_(site_),
        soll_(structure_.bounds().first, structure_.bounds().second),
        crawl_(structure_.bounds().first, structure_.bounds().second),
        solle_space_{structure_, options.model.soll_e},
        crawler_space_{structure_} {}

  ConstructionResult run();

 private:
  const Timings& timings() const { return options_.model.timings; }
  void set_up_teams();
  void set_up_order();
  void apply_placements_until(std::int64_t t);
  std::optional<Site> find_site(const Cell& cell, const Team& team) const;
  bool place(std::size_t team_index, VoxelId voxel, const Site& site, std::int64_t now);
  bool try_claim(std::size_t team_index, std::int64_t now);
  bool send_home(std::size_t team_index, std::int64_t now);
  // Claims the first unclaimed voxel of `order` (from `first_unclaimed` on) that is ready and can
  // be served now.
  template <class Ready>
  bool claim_first_ready(std::size_t team_index, std::int64_t now, std::span<const VoxelId> order,
                         std::size_t& first_unclaimed, Ready&& ready);

  // Plans `robot`'s path from `start` (see plan_construction); nullopt, touching nothing, when
  // the request cannot be served for now (unreachable, or not within the search limits).
  template <class Space, class Pose>
  std::optional<MultiLabelPath<Pose>> plan(const Space& space, ReservationTable& table,
                                           Member<Pose>& robot, std::int64_t start,
                                           MultiLabelRequest<Pose> request, bool park);
  template <class Pose>
  void park_at(ReservationTable& table, const Member<Pose>& robot, const Pose& pose,
               std::int64_t from);
  // What a robot had planned from `start` on, to undo a claim: the poses from index `kept` on of
  // its trajectory (the ones before never change), and whether it was parked at the end.
  template <class Pose>
  struct Saved {
    std::int64_t start = 0;
    std::size_t kept = 0;
    std::vector<Pose> tail;
    bool parked = false;
    Saved(const Member<Pose>& robot, std::int64_t from)
        : start(from),
          kept(std::min(robot.line->size(), static_cast<std::size_t>(from))),
          tail(robot.line->begin() + static_cast<std::ptrdiff_t>(kept), robot.line->end()),
          parked(robot.parked) {}
  };
  template <class Space, class Pose>
  void restore(ReservationTable& table, Member<Pose>& robot, const Saved<Pose>& saved);

  ConstructionOptions options_;
  Scenario site_;
  Structure structure_;
  ReservationTable soll_;   // SOLL-E bodies and cells receiving voxels (empty cells)
  ReservationTable crawl_;  // MMIC-Is (occupied cells); the two kinds never share a cell
  SolleSpace solle_space_;
  CrawlerSpace crawler_space_;
  Plan plan_;
  std::vector<Team> teams_;
  std::vector<Stance> loading_;
  std::int64_t depot_free_from_ = 0;
  std::size_t searches_ = 0, expansions_ = 0, failed_searches_ = 0, undone_claims_ = 0;
  // The last failed search of `plan` failed for good with the current reservations (no path at
  // any time, or walled in), not only for lack of expansions.
  bool last_search_walled_in_ = false;

  // The target and the progress of the build.
  std::vector<Cell> cells_;     // by VoxelId
  std::vector<char> placed_;    // by VoxelId: part of the structure
  std::vector<char> claimed_;   // by VoxelId
  // Something changed — a placement, a claim, robots sent home — since epoch_ began; a voxel
  // whose claim was undone in the current epoch is not tried again in it.
  std::uint64_t epoch_ = 0;
  std::vector<std::uint64_t> failed_in_epoch_;  // by VoxelId
  using Pending = std::pair<std::int64_t, VoxelId>;  // placed at, voxel
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> pending_;
  std::int64_t build_time_ = 0;
  // Paper order.
  graphs::BuildOrder order_;
  std::vector<NodeProgress> progress_;
  std::vector<std::size_t> first_unclaimed_in_node_, placed_in_node_, rank_in_node_;
  std::vector<NodeId> node_of_voxel_;
  // Sorted order.
  std::vector<VoxelId> sorted_;
  std::size_t first_unclaimed_ = 0;
};

void Builder::set_up_order() {
  const geometry::Configuration& target = site_.target;
  cells_.assign(target.cells().begin(), target.cells().end());
  placed_.assign(cells_.size(), 0);
  claimed_.assign(cells_.size(), 0);
  failed_in_epoch_.assign(cells_.size(), std::numeric_limits<std::uint64_t>::max());
  if (options_.order == OrderKind::sorted) {
    for (const Cell& c : sorted_build_order(target)) sorted_.push_back(target.find(c));
    return;
  }
  order_ = graphs::compute_build_order(target);
  const auto nodes = boost::num_vertices(order_.graph);
  progress_.resize(nodes);
  first_unclaimed_in_node_.assign(nodes, 0);
  placed_in_node_.assign(nodes, 0);
  rank_in_node_.assign(cells_.size(), 0);
  node_of_voxel_.assign(cells_.size(), 0);
  for (NodeId v = 0; v < nodes; ++v) {
    progress_[v].unclaimed = order_.graph[v].voxels.size();
    const auto& voxels = order_.graph[v].voxels;
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      node_of_voxel_[voxels[i]] = v;
      rank_in_node_[voxels[i]] = i;
    }
  }
}

void Builder::set_up_teams() {
  std::vector<Stance> endpoints = robot_endpoints(site_, structure_, 2 * options_.teams);
  if (site_.endpoints.empty()) {  // rim slots are drawn; endpoints the user lists go in order
    std::mt19937_64 rng(options_.seed);
    std::shuffle(endpoints.begin(), endpoints.end(), rng);
  }
  loading_ = depot_stances(structure_, site_.depot, options_.model.soll_e);
  if (loading_.empty()) throw IllFormedScenario("no SOLL-E can stand on the depot");

  plan_.scenario = site_.name;
  plan_.base = site_.base;
  plan_.depot = site_.depot;
  plan_.timings = timings();
  plan_.prebuilt = false;
  plan_.robots.resize(3 * options_.teams);
  teams_.resize(options_.teams);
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
    for (const Cell& c : stance_cells(cargo_end)) soll_.reserve_endpoint(c, id);
    for (const Cell& c : stance_cells(crane_end)) soll_.reserve_endpoint(c, id + 1);
    crawl_.reserve_endpoint(bolter_end, id + 2);
  }
}

void Builder::apply_placements_until(std::int64_t t) {
  while (!pending_.empty() && pending_.top().first <= t) {
    const VoxelId v = pending_.top().second;
    pending_.pop();
    structure_.place(cells_[v]);
    placed_[v] = 1;
    ++epoch_;
    if (options_.order == OrderKind::paper) {
      const NodeId node = node_of_voxel_[v];
      if (++placed_in_node_[node] == order_.graph[node].voxels.size())
        progress_[node].complete = true;
    }
  }
}

// Eventually free for `owner`: no other owner holds the cell for ever.
bool eventually_free(const ReservationTable& table, const Cell& c, RobotId owner) {
  return table.is_free_from(c, kForever - 1, owner);
}

std::optional<Site> Builder::find_site(const Cell& cell, const Team& team) const {
  if (soll_.free_for_ever_from(cell) == kForever) return std::nullopt;
  Site site;
  for (const Direction d : geometry::kDirections) {
    const Cell c = geometry::neighbour(cell, d);
    if (structure_.is_occupied(c) && eventually_free(crawl_, c, team.bolter.id))
      site.bolter_cells.push_back(c);
  }
  if (site.bolter_cells.empty()) return std::nullopt;
  // Robots park at these stances: never on the voxel's cell, the partner's cells or the depot.
  const Cell depot{site_.depot.x, site_.depot.y, 1};
  auto usable = [&](const Stance& s, RobotId owner, const std::vector<Cell>& avoid) {
    for (const Cell& c : stance_cells(s)) {
      if (c == cell || c == depot || std::find(avoid.begin(), avoid.end(), c) != avoid.end())
        return false;
      if (!eventually_free(soll_, c, owner)) return false;
    }
    return true;
  };
  // Robots parked in cells still to be built hold the build up: prefer stances outside them.
  auto in_the_way = [&](const Stance& s) {
    for (const Cell& c : stance_cells(s)) {
      const VoxelId u = site_.target.find(c);
      if (u != geometry::kNoVoxel && !placed_[u]) return true;
    }
    return false;
  };
  std::vector<Stance> candidates = crane_stances(structure_, cell, options_.model.soll_e);
  std::stable_partition(candidates.begin(), candidates.end(),
                        [&](const Stance& s) { return !in_the_way(s); });
  for (const Stance& crane : candidates) {
    if (!usable(crane, team.crane.id, {})) continue;
    const std::vector<Cell> crane_cells = stance_cells(crane);
    std::vector<Stance> handoffs;
    for (const Cell& k : crane_cells) {
      for (const Stance& s : handoff_stances(structure_, k, options_.model.soll_e)) {
        if (usable(s, team.cargo.id, crane_cells) &&
            std::find(handoffs.begin(), handoffs.end(), s) == handoffs.end())
          handoffs.push_back(s);
      }
    }
    if (handoffs.empty()) continue;
    std::stable_partition(handoffs.begin(), handoffs.end(),
                          [&](const Stance& s) { return !in_the_way(s); });
    if (!in_the_way(handoffs[0])) {
      handoffs.erase(std::find_if(handoffs.begin(), handoffs.end(), in_the_way), handoffs.end());
    }
    site.crane_stances.push_back(crane);
    site.handoffs.push_back(std::move(handoffs));
  }
  if (site.crane_stances.empty()) return std::nullopt;
  site.preferred = static_cast<std::size_t>(
      std::find_if(site.crane_stances.begin(), site.crane_stances.end(), in_the_way) -
      site.crane_stances.begin());
  if (site.preferred == 0) site.preferred = site.crane_stances.size();
  return site;
}

template <class Space, class Pose>
std::optional<MultiLabelPath<Pose>> Builder::plan(const Space& space, ReservationTable& table,
                                                  Member<Pose>& robot, std::int64_t start,
                                                  MultiLabelRequest<Pose> request, bool park) {
  request.start = robot.at(start);
  request.start_time = start;
  request.endpoint = robot.endpoint;
  // Keep the trajectory up to `start` (standing at its end if it ended earlier), drop the rest.
  const Saved<Pose> before(robot, start);
  std::vector<Pose>& line = *robot.line;
  while (static_cast<std::int64_t>(line.size()) < start + 1) line.push_back(line.back());
  line.resize(static_cast<std::size_t>(start) + 1);
  table.release_from(robot.id, move_after(start));
  // Most searches need few expansions. One that needs more may be hopeless — robots parked for
  // ever (for now) can wall a goal off, and the search would wait in vain until its limit — so
  // check that first (a search of the pose graph without time), then search on.
  // A robot going to park next to a voxel is the one most often walled in (by parked robots
  // around the voxels being built), so its request is checked first.
  MultiLabelPath<Pose> path;
  const SearchLimits& limits = request.goals.empty() ? options_.limits : options_.trip_limits;
  const bool hopeless = park && !reachable_eventually(space, request, table, robot.id);
  SearchLimits quick = limits;
  quick.max_expansions = std::min(quick.max_expansions, kQuickSearch);
  if (!hopeless) path = multi_label_astar(space, request, table, robot.id, quick);
  ++searches_;
  expansions_ += path.expansions;
  bool walled_in = hopeless;
  if (!hopeless && path.status.code == PlannerStatus::expansion_limit &&
      limits.max_expansions > kQuickSearch) {
    if (park || reachable_eventually(space, request, table, robot.id)) {
      path = multi_label_astar(space, request, table, robot.id, limits);
      expansions_ += path.expansions;
    } else {
      walled_in = true;
    }
  }
  // No path through space and time (the search covers all of time): not with these reservations.
  last_search_walled_in_ = walled_in || path.status.is_no_path();
  if (!path.status) {  // not in time, or not within the limits: as if unreachable, for now
    ++failed_searches_;
    restore<Space>(table, robot, before);
    return std::nullopt;
  }
  reserve_path<Space>(table, path.poses, start, robot.id);
  robot.parked = park;
  if (park) park_at(table, robot, path.poses.back(),
                    start + static_cast<std::int64_t>(path.poses.size()) - 1);
  line.insert(line.end(), path.poses.begin() + 1, path.poses.end());
  return path;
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
      throw std::logic_error("robot " + std::to_string(robot.id) + " cannot park where planned");
  }
}

template <class Space, class Pose>
void Builder::restore(ReservationTable& table, Member<Pose>& robot, const Saved<Pose>& saved) {
  table.release_from(robot.id, move_after(saved.start));
  std::vector<Pose>& line = *robot.line;
  line.resize(saved.kept);
  line.insert(line.end(), saved.tail.begin(), saved.tail.end());
  robot.parked = saved.parked;
  const auto last = static_cast<std::int64_t>(line.size()) - 1;
  if (last > saved.start) {
    const std::vector<Pose> rest(line.begin() + saved.start, line.end());
    reserve_path<Space>(table, rest, saved.start, robot.id);
  }
  if (saved.parked) park_at(table, robot, line.back(), std::max(last, saved.start));
}

bool Builder::place(std::size_t k, VoxelId voxel, const Site& site, std::int64_t now) {
  Team& team = teams_[k];
  const Cell cell = cells_[voxel];
  const Timings& time = timings();
  // Close the cell to SOLL-E bodies from the first tick nobody holds it any more.
  const Tick closed_from = soll_.free_for_ever_from(cell);
  soll_.reserve_from(cell, closed_from, kStructureOwner);
  const std::int64_t cell_ready = (closed_from + 1) / 2;

  // Bolter and crane go to the site and park there. If a robot cannot get there for now, the
  // claim is given up and every reservation it made is undone.
  const std::int64_t bolter_start = std::max(now, team.bolter.available);
  const std::int64_t crane_start = std::max(now, team.crane.available);
  const Saved<Cell> bolter_before(team.bolter, bolter_start);
  const Saved<Stance> crane_before(team.crane, crane_start);
  MultiLabelRequest<Cell> bolter_request;
  bolter_request.park = site.bolter_cells;
  const auto bolter = plan(crawler_space_, crawl_, team.bolter, bolter_start, bolter_request, true);
  // The crane parks at the preferred stance it reaches first; if the cargo robot then can never
  // hand off to it (the crane down in a pit walls its own hand-off stances in, say), the crane
  // tries the site without that stance, a few times, and then the fallback stances (in cells still
  // to be built) the same way. A search that only ran out of expansions ends the claim.
  std::optional<MultiLabelPath<Stance>> crane, cargo;
  const std::span<const Stance> stances(site.crane_stances);
  const std::array groups{stances.first(site.preferred), stances.subspan(site.preferred)};
  bool give_up = !bolter;
  for (std::size_t g = 0; g < groups.size() && !cargo && !give_up; ++g) {
    std::vector<Stance> crane_choices(groups[g].begin(), groups[g].end());
    for (int attempt = 0; attempt < kCraneAttempts && !crane_choices.empty(); ++attempt) {
      MultiLabelRequest<Stance> crane_request;
      crane_request.park = crane_choices;
      crane = plan(solle_space_, soll_, team.crane, crane_start, crane_request, true);
      if (!crane) {
        give_up = !last_search_walled_in_;  // walled off from this group: try the next
        break;
      }
      const std::int64_t bolter_arrival =
          bolter_start + static_cast<std::int64_t>(bolter->poses.size()) - 1;
      const std::int64_t crane_arrival =
          crane_start + static_cast<std::int64_t>(crane->poses.size()) - 1;
      const Stance crane_stance = crane->poses.back();
      const auto chosen = static_cast<std::size_t>(
          std::find(site.crane_stances.begin(), site.crane_stances.end(), crane_stance) -
          site.crane_stances.begin());
      const std::vector<Stance>& handoffs = site.handoffs[chosen];
      // The cargo robot: the depot, then the hand-off once crane and bolter are in place.
      const std::int64_t ready =
          std::max({crane_arrival, bolter_arrival - time.handoff, cell_ready});
      // (The depot's own pacing is already in the claim's time: see run.)
      const Stance from = team.cargo.at(now);
      const std::int64_t to_depot = fewest_moves({&from, 1}, loading_);
      const std::int64_t to_handoff = fewest_moves(loading_, handoffs);
      const std::int64_t cargo_start =
          std::max(now, ready - (to_depot + time.load + to_handoff) - options_.depot_lead);
      MultiLabelRequest<Stance> cargo_request;
      cargo_request.goals = {{loading_, time.load}, {handoffs, time.handoff, ready}};
      cargo = plan(solle_space_, soll_, team.cargo, cargo_start, cargo_request, false);
      if (cargo) break;
      // Only a crane that walls the hand-off in for good is worth moving; a cargo robot that only
      // ran out of search (late, or held up in traffic) will not do better with the crane
      // elsewhere.
      if (!last_search_walled_in_) {
        give_up = true;
        break;
      }
      restore<SolleSpace>(soll_, team.crane, crane_before);
      crane.reset();
      std::erase(crane_choices, crane_stance);
    }
  }
  if (!cargo) {
    if (crane) restore<SolleSpace>(soll_, team.crane, crane_before);
    if (bolter) restore<CrawlerSpace>(crawl_, team.bolter, bolter_before);
    soll_.cancel_permanent(cell, kStructureOwner);
    ++undone_claims_;
    return false;
  }
  const std::int64_t loaded_at = cargo->goal_times[0], handed_at = cargo->goal_times[1];
  depot_free_from_ =
      std::max(depot_free_from_, loaded_at + time.load + DepotPacer::kStepsToLeave);
  const std::int64_t placed_at = handed_at + time.handoff + time.bolt;

  // All three stay parked — crane and bolter at least until the voxel is bolted — until the
  // team's next placement replans them, or send_home when the team has nothing to do.
  team.crane.available = team.bolter.available = placed_at;
  team.cargo.available = handed_at + time.handoff;

  plan_.events.push_back({loaded_at, PlanEvent::load, team.cargo.id, std::nullopt, cell});
  plan_.events.push_back({handed_at, PlanEvent::handoff, team.cargo.id, std::nullopt, cell});
  plan_.events.push_back({placed_at, PlanEvent::place, 0, static_cast<int>(k), cell});
  pending_.emplace(placed_at, voxel);
  ++epoch_;
  build_time_ = std::max(build_time_, placed_at);
  claimed_[voxel] = 1;
  return true;
}

bool Builder::send_home(std::size_t k, std::int64_t now) {
  Team& team = teams_[k];
  bool moved = false;
  if (team.cargo.parked)
    moved |= plan(solle_space_, soll_, team.cargo, std::max(now, team.cargo.available), {}, false)
                 .has_value();
  if (team.crane.parked)
    moved |= plan(solle_space_, soll_, team.crane, std::max(now, team.crane.available), {}, false)
                 .has_value();
  if (team.bolter.parked)
    moved |= plan(crawler_space_, crawl_, team.bolter, std::max(now, team.bolter.available), {},
                  false)
                 .has_value();
  if (moved) ++epoch_;
  return moved;
}

template <class Ready>
bool Builder::claim_first_ready(std::size_t k, std::int64_t now, std::span<const VoxelId> order,
                                std::size_t& first_unclaimed, Ready&& ready) {
  while (first_unclaimed < order.size() && claimed_[order[first_unclaimed]]) ++first_unclaimed;
  constexpr int kAttempts = 3;  // claims undone because robots are in the way: wait for a change
  int attempts = 0;
  for (std::size_t i = first_unclaimed; i < order.size(); ++i) {
    const VoxelId v = order[i];
    if (claimed_[v] || failed_in_epoch_[v] == epoch_ || !ready(v)) continue;
    if (const auto site = find_site(cells_[v], teams_[k])) {
      if (place(k, v, *site, now)) return true;
      // Undone: no team is likely to do better until something changes (a placement, a robot
      // leaving a park), so no one tries this voxel again before that.
      failed_in_epoch_[v] = epoch_;
      if (++attempts == kAttempts) return false;
    }
  }
  return false;
}

bool Builder::try_claim(std::size_t k, std::int64_t now) {
  Team& team = teams_[k];
  if (options_.order == OrderKind::sorted) {
    // Ready: its earlier face-neighbours in (z, y, x) order (-z, -y, -x) are placed.
    return claim_first_ready(k, now, sorted_, first_unclaimed_, [&](VoxelId v) {
      return std::all_of(kEarlier.begin(), kEarlier.end(), [&](Direction d) {
        const VoxelId u = site_.target.find(geometry::neighbour(cells_[v], d));
        return u == geometry::kNoVoxel || placed_[u];
      });
    });
  }
  // Paper order: stay on the node while it has unclaimed voxels, else take another (§III.C).
  if (team.node && progress_[*team.node].unclaimed == 0) {
    --progress_[*team.node].teams;
    team.node.reset();
  }
  if (!team.node) {
    team.node = choose_node_for_team(order_.graph, progress_);
    if (!team.node) return false;
    ++progress_[*team.node].teams;
  }
  const NodeId node = *team.node;
  // Ready: its face-neighbours earlier in the node's order are placed (neighbours in other nodes
  // are in complete predecessors or in successors not yet started). Every placement sequence
  // that respects this is valid — see docs/algorithms.md, "Teams sharing a node".
  const bool claimed = claim_first_ready(
      k, now, order_.graph[node].voxels, first_unclaimed_in_node_[node], [&](VoxelId v) {
        for (const Direction d : geometry::kDirections) {
          const VoxelId u = site_.target.find(geometry::neighbour(cells_[v], d));
          if (u != geometry::kNoVoxel && node_of_voxel_[u] == node &&
              rank_in_node_[u] < rank_in_node_[v] && !placed_[u])
            return false;
        }
        return true;
      });
  if (claimed) --progress_[node].unclaimed;
  return claimed;
}

ConstructionResult Builder::run() {
  const auto started = std::chrono::steady_clock::now();
  if (timings().move != 1)
    throw std::invalid_argument("the planner supports moves of one step only (timings.move = 1)");
  set_up_order();
  set_up_teams();

  // Teams in the order they become free (ties by index); teams with nothing to do wait for the
  // next placement, which may make a voxel or a node available.
  using Free = std::pair<std::int64_t, std::size_t>;
  std::priority_queue<Free, std::vector<Free>, std::greater<>> free_at;
  for (std::size_t k = 0; k < teams_.size(); ++k) free_at.emplace(0, k);
  std::vector<std::size_t> idle;  // teams waiting for a placement to be scheduled
  std::size_t claimed = 0;
  while (claimed < cells_.size()) {
    if (free_at.empty()) {
      throw BuildStalled("the build stalled with " + std::to_string(cells_.size() - claimed) +
                             " voxels unclaimed: no team can place any of them",
                         cells_.size() - claimed);
    }
    const auto [now, k] = free_at.top();
    free_at.pop();
    // The single depot serves one cargo robot at a time: a team claims its next voxel only when
    // its cargo robot could reach the depot about when it frees up — claiming earlier would only
    // park its crane and bolter at the site, in everyone's way, for the length of the queue.
    {
      const Stance& cargo = teams_[k].cargo.at(now);
      const std::int64_t when =
          depot_free_from_ - fewest_moves({&cargo, 1}, loading_) - options_.depot_lead;
      if (when > now) {
        free_at.emplace(when, k);
        continue;
      }
    }
    apply_placements_until(now);
    if (try_claim(k, now)) {
      ++claimed;
      free_at.emplace(teams_[k].cargo.available, k);
      for (const std::size_t waiting : idle) free_at.emplace(pending_.top().first, waiting);
      idle.clear();
      continue;
    }
    // Nothing to do now: the team's robots go home, out of everyone's way; teams waiting for a
    // change try again (the robots that left may have stood where they wanted to build).
    if (send_home(k, now)) {
      for (const std::size_t waiting : idle) free_at.emplace(now, waiting);
      idle.clear();
      free_at.emplace(now, k);  // its own robots may have been in its way
    } else if (!pending_.empty()) {
      free_at.emplace(pending_.top().first, k);  // the structure changes next then
    } else {
      idle.push_back(k);
    }
  }
  // Everyone home, in the order they are free; a robot walled in by parked ones tries again once
  // they have left.
  std::vector<std::pair<std::int64_t, std::size_t>> last;
  for (std::size_t k = 0; k < teams_.size(); ++k) last.emplace_back(teams_[k].cargo.available, k);
  std::sort(last.begin(), last.end());
  auto parked = [&](const Team& t) { return t.cargo.parked || t.crane.parked || t.bolter.parked; };
  for (bool progress = true; progress;) {
    progress = false;
    for (const auto& [t, k] : last) progress |= parked(teams_[k]) && send_home(k, t);
  }
  for (std::size_t k = 0; k < teams_.size(); ++k) {
    if (parked(teams_[k]))
      throw BuildStalled("team " + std::to_string(k) + " cannot get back to its endpoints", 0);
  }
  apply_placements_until(kNever);

  // Everyone's trajectory runs to the end of the plan, at its endpoint.
  for (const RobotTrajectory& r : plan_.robots)
    plan_.makespan = std::max<std::int64_t>(plan_.makespan, static_cast<std::int64_t>(r.steps()) - 1);
  for (RobotTrajectory& r : plan_.robots) {
    const auto length = static_cast<std::size_t>(plan_.makespan) + 1;
    if (r.kind == RobotKind::soll_e) {
      r.stances.resize(length, r.stances.back());
    } else {
      r.cells.resize(length, r.cells.back());
    }
  }
  std::stable_sort(plan_.events.begin(), plan_.events.end(),
                   [](const PlanEvent& a, const PlanEvent& b) { return a.t < b.t; });

  ConstructionResult result;
  std::vector<Stance> cargo_endpoints;
  for (const Team& team : teams_) cargo_endpoints.push_back(team.cargo.endpoint);
  result.bounds = build_time_bounds(site_, cargo_endpoints, teams_.size(), timings());
  result.plan = std::move(plan_);
  result.site = std::move(site_);
  result.build_time = build_time_;
  result.searches = searches_;
  result.expansions = expansions_;
  result.failed_searches = failed_searches_;
  result.undone_claims = undone_claims_;
  result.planning_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace

ConstructionResult plan_construction(const Scenario& scenario, const ConstructionOptions& options) {
  if (options.teams == 0) throw std::invalid_argument("a build needs at least one team");
  if (options.order == OrderKind::sorted) sorted_build_order(scenario.target);  // refuse early
  Builder builder(scenario, options);
  return builder.run();
}

}  // namespace voxplan::planning
