#include "voxplan/planning/verify/plan_verifier.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "../detail/names.hpp"
#include "voxplan/graphs/order_verifier.hpp"

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;

namespace {

using CellSet = std::unordered_set<Cell, geometry::CellHash>;

// The structure as the verifier sees it: base cells, voxels with the step they appear at.
class Occupancy {
 public:
  Occupancy(const Scenario& scenario, const Plan& plan) : base_(plan.base) {
    if (plan.prebuilt) {
      for (const Cell& c : scenario.target.cells()) since_[c] = 0;
    }
    for (const PlanEvent& e : plan.events) {
      if (e.type == PlanEvent::place && e.cell) since_.emplace(*e.cell, e.t);
    }
  }
  bool occupied(const Cell& c, std::int64_t t) const {
    if (c.z == 0) return base_.contains(c.x, c.y);
    const auto it = since_.find(c);
    return it != since_.end() && it->second <= t;
  }
  bool foothold(const Face& f, std::int64_t t) const {
    const Cell out = f.outside();
    return out.z >= 1 && occupied(f.cell, t) && !occupied(out, t);
  }

 private:
  BaseRectangle base_;
  std::unordered_map<Cell, std::int64_t, geometry::CellHash> since_;
};

// Edge-adjacency of two faces, written out from the definitions.
bool edge_adjacent(const Face& f, const Face& g, const SolleModel& model) {
  for (const Direction d : geometry::kDirections) {
    if (geometry::axis_of(d) == geometry::axis_of(f.normal)) continue;
    if (model.flat && g == Face{geometry::neighbour(f.cell, d), f.normal}) return true;
    if (model.convex && g == Face{f.cell, d}) return true;
    if (model.concave && g == Face{geometry::neighbour(f.outside(), d), geometry::opposite(d)})
      return true;
  }
  return false;
}

std::vector<Cell> body(const Stance& s) {
  const Cell a = s.a.outside(), b = s.b.outside();
  return a == b ? std::vector<Cell>{a} : std::vector<Cell>{a, b};
}

bool beside(const Cell& a, const Cell& b) {
  const Cell d = a - b;
  return std::abs(d.x) + std::abs(d.y) + std::abs(d.z) == 1;
}

std::string where(std::int64_t t, std::initializer_list<RobotId> robots) {
  if (robots.size() == 0) return "step " + std::to_string(t) + ": ";
  std::string text = "step " + std::to_string(t) + ", robot";
  if (robots.size() > 1) text += "s";
  bool first = true;
  for (const RobotId r : robots) {
    text += (first ? " " : " and ") + std::to_string(r);
    first = false;
  }
  return text + ": ";
}

PlanVerdict fault(PlanFault kind, std::int64_t t, std::initializer_list<RobotId> robots,
                  const std::string& what) {
  PlanVerdict verdict;
  verdict.fault = kind;
  verdict.message = where(t, robots) + what;
  verdict.t = t;
  verdict.robots = robots;
  return verdict;
}

constexpr std::array<std::pair<PlanFault, std::string_view>, 12> kFaultNames{{
    {PlanFault::none, "none"},
    {PlanFault::contract, "contract"},
    {PlanFault::malformed, "malformed"},
    {PlanFault::pose, "pose"},
    {PlanFault::move, "move"},
    {PlanFault::collision, "collision"},
    {PlanFault::endpoint, "endpoint"},
    {PlanFault::event, "event"},
    {PlanFault::load, "load"},
    {PlanFault::handoff, "handoff"},
    {PlanFault::placement, "placement"},
    {PlanFault::order, "order"},
}};

}  // namespace

std::string to_string(PlanFault fault) { return std::string(detail::name_in(kFaultNames, fault)); }

namespace {

/// The verifier's checks, one rule group per method, in the order verify_plan runs them; each
/// returns the first fault of its rules, or a valid verdict.
class PlanChecker {
 public:
  PlanChecker(const Scenario& scenario, const Plan& plan, const PlanExpectations& expected)
      : scenario_(scenario),
        plan_(plan),
        expected_(expected),
        model_(expected.model.soll_e),
        structure_(scenario, plan),
        // A makespan of INT64_MAX has no step count; lengths() refuses it.
        steps_(plan.makespan < std::numeric_limits<std::int64_t>::max() ? plan.makespan + 1 : 0) {}

  PlanVerdict check() {
    PlanVerdict verdict = contract();
    if (verdict) verdict = lengths();
    if (verdict) checked_ = changing_steps();
    if (verdict) verdict = poses_and_moves();
    if (verdict) verdict = conflicts();
    if (verdict) verdict = events();
    if (verdict) verdict = order();
    return verdict;
  }

 private:
  // The plan against what the caller expects; nothing here is taken from the plan itself.
  PlanVerdict contract() const {
    auto broken = [](const std::string& what) {
      PlanVerdict v;
      v.fault = PlanFault::contract;
      v.message = what;
      return v;
    };
    const Timings& t = plan_.timings;
    const Timings& want = expected_.model.timings;
    if (t.move != want.move || t.load != want.load || t.handoff != want.handoff ||
        t.bolt != want.bolt)
      return broken("the plan's timings (move " + std::to_string(t.move) + ", load " +
                    std::to_string(t.load) + ", hand-off " + std::to_string(t.handoff) + ", bolt " +
                    std::to_string(t.bolt) + ") are not the robot model's");
    const bool construction = expected_.mode == PlanMode::construction;
    if (plan_.prebuilt == construction)
      return broken(construction ? "a construction plan cannot start with the target prebuilt"
                                 : "a delivery plan starts with the target prebuilt");
    const BaseRectangle& base = plan_.base;
    if (scenario_.base_given ? !(base.min == scenario_.base.min && base.max == scenario_.base.max)
                             : !(base.contains(scenario_.base.min.x, scenario_.base.min.y) &&
                                 base.contains(scenario_.base.max.x, scenario_.base.max.y)))
      return broken(scenario_.base_given
                        ? "the plan's base is not the scenario's"
                        : "the plan's base does not hold the scenario's default base");
    if (scenario_.depots_given ? plan_.depots != scenario_.depots : plan_.depots.empty())
      return broken(scenario_.depots_given ? "the plan's depots are not the scenario's"
                                           : "the plan has no depot");
    for (const BaseCell& d : plan_.depots)
      if (!base.contains(d.x, d.y))
        return broken("depot [" + std::to_string(d.x) + ", " + std::to_string(d.y) +
                      "] is not a cell of the base");
    std::set<RobotId> ids;
    for (const RobotTrajectory& r : plan_.robots)
      if (!ids.insert(r.id).second)
        return broken("two robots share the id " + std::to_string(r.id));
    if (!construction) return {};
    // Teams: one cargo SOLL-E, one crane SOLL-E, one bolter MMIC-I each.
    std::map<int, std::array<int, 3>> members;
    for (const RobotTrajectory& r : plan_.robots) {
      const bool fits = r.team && r.role != Role::free &&
                        (r.kind == RobotKind::mmic_i) == (r.role == Role::bolter);
      if (!fits)
        return broken("robot " + std::to_string(r.id) +
                      " is not a team's cargo SOLL-E, crane SOLL-E or bolter MMIC-I");
      ++members[*r.team][static_cast<std::size_t>(r.role)];
    }
    for (const auto& [team, count] : members)
      if (count != std::array<int, 3>{1, 1, 1})
        return broken("team " + std::to_string(team) +
                      " is not one cargo robot, one crane and one bolter");
    std::size_t placed = 0;
    for (const PlanEvent& e : plan_.events) {
      if (e.type != PlanEvent::place) continue;
      ++placed;
      if (!e.team || !members.count(*e.team))
        return broken("a placement at step " + std::to_string(e.t) + " names no team of the plan");
    }
    if (placed != scenario_.target.size())
      return broken("the plan places " + std::to_string(placed) + " voxels of a target of " +
                    std::to_string(scenario_.target.size()));
    return {};
  }

  // Every trajectory has one pose per step; the makespan is no more than the trajectories and
  // events show (with no robots, the steps are only the events': a claimed makespan of 10^15 is not
  // walked).
  PlanVerdict lengths() const {
    if (plan_.makespan < 0 || steps_ == 0)
      return fault(PlanFault::malformed, 0, {},
                   "the makespan " + std::to_string(plan_.makespan) + " is not a step count");
    if (plan_.robots.empty()) {
      std::int64_t last = 0;
      for (const PlanEvent& e : plan_.events) last = std::max(last, e.t);
      if (plan_.makespan > last)
        return fault(PlanFault::malformed, 0, {},
                     "a makespan of " + std::to_string(plan_.makespan) +
                         " steps with no robot and no event after step " + std::to_string(last));
    }
    for (const RobotTrajectory& robot : plan_.robots) {
      if (static_cast<std::int64_t>(robot.steps()) != steps_) {
        return fault(PlanFault::malformed, 0, {robot.id},
                     "has " + std::to_string(robot.steps()) + " poses for " +
                         std::to_string(steps_) + " steps");
      }
    }
    return {};
  }

  // Every pose valid on the structure of its step, every change of pose a move, every robot home.
  PlanVerdict poses_and_moves() const {
    std::set<RobotId> stops;  // a robot that stops for good need not end at its endpoint (events()
                              // checks it stands still from then on)
    for (const PlanEvent& e : plan_.events)
      if (e.type == PlanEvent::stop) stops.insert(e.robot);
    for (const RobotTrajectory& robot : plan_.robots) {
      for (const std::int64_t t : checked_) {
        const PlanVerdict verdict =
            robot.kind == RobotKind::soll_e ? solle_pose(robot, t) : crawler_pose(robot, t);
        if (!verdict) return verdict;
      }
      if (robot.steps() > 0 && !stops.count(robot.id)) {
        const bool home = robot.kind == RobotKind::soll_e
                              ? robot.stances.front() == robot.stances.back()
                              : robot.cells.front() == robot.cells.back();
        if (!home)
          return fault(PlanFault::endpoint, plan_.makespan, {robot.id},
                       "does not end at its endpoint");
      }
    }
    return {};
  }
  PlanVerdict solle_pose(const RobotTrajectory& robot, std::int64_t t) const {
    const auto k = static_cast<std::size_t>(t);
    const Stance& s = robot.stances[k];
    if (s.a == s.b) return fault(PlanFault::pose, t, {robot.id}, "both feet on one face");
    if (!structure_.foothold(s.a, t) || !structure_.foothold(s.b, t))
      return fault(PlanFault::pose, t, {robot.id}, "a foot is not on a foothold");
    if (!edge_adjacent(s.a, s.b, model_))
      return fault(PlanFault::pose, t, {robot.id}, "the feet are not edge-adjacent");
    if (t > 0) {
      const Stance& p = robot.stances[k - 1];
      const bool kept_a = s.a == p.a || s.a == p.b, kept_b = s.b == p.a || s.b == p.b;
      if (!(p == s) && !(kept_a || kept_b))
        return fault(PlanFault::move, t, {robot.id}, "both feet moved at once (a teleport)");
    }
    return {};
  }
  PlanVerdict crawler_pose(const RobotTrajectory& robot, std::int64_t t) const {
    const auto k = static_cast<std::size_t>(t);
    const Cell& c = robot.cells[k];
    if (!structure_.occupied(c, t))
      return fault(PlanFault::pose, t, {robot.id},
                   "an MMIC-I outside the structure at " + geometry::to_string(c));
    if (t > 0) {
      const Cell d = c - robot.cells[k - 1];
      if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) > 1)
        return fault(PlanFault::move, t, {robot.id}, "an MMIC-I jumped (a teleport)");
    }
    return {};
  }

  // No two SOLL-E bodies in a cell at a step or during a move; no two MMIC-Is in a cell or
  // swapping. Instant by instant and move by move, at the steps where something changes.
  PlanVerdict conflicts() const {
    for (const std::int64_t t : checked_) {
      std::unordered_map<Cell, RobotId, geometry::CellHash> at, during, crawler_at;
      std::map<std::pair<std::uint64_t, std::uint64_t>, RobotId> crawler_moves;
      for (const RobotTrajectory& robot : plan_.robots) {
        const auto k = static_cast<std::size_t>(t);
        if (robot.kind == RobotKind::soll_e) {
          for (const Cell& c : body(robot.stances[k])) {
            if (const auto [it, fresh] = at.emplace(c, robot.id); !fresh && it->second != robot.id)
              return fault(PlanFault::collision, t, {it->second, robot.id},
                           "SOLL-E bodies collide in " + geometry::to_string(c));
          }
          if (t + 1 < steps_) {
            CellSet sweep;
            for (const Cell& c : body(robot.stances[k])) sweep.insert(c);
            for (const Cell& c : body(robot.stances[k + 1])) sweep.insert(c);
            for (const Cell& c : sweep) {
              if (const auto [it, fresh] = during.emplace(c, robot.id);
                  !fresh && it->second != robot.id)
                return fault(
                    PlanFault::collision, t, {it->second, robot.id},
                    "SOLL-E bodies collide in " + geometry::to_string(c) + " during a move");
            }
          }
        } else {
          const Cell& c = robot.cells[k];
          if (const auto [it, fresh] = crawler_at.emplace(c, robot.id); !fresh)
            return fault(PlanFault::collision, t, {it->second, robot.id},
                         "MMIC-Is share " + geometry::to_string(c));
          if (t + 1 < steps_ && !(robot.cells[k + 1] == c)) {
            const auto edge = std::make_pair(geometry::pack(c), geometry::pack(robot.cells[k + 1]));
            const auto reverse = std::make_pair(edge.second, edge.first);
            if (const auto it = crawler_moves.find(reverse); it != crawler_moves.end())
              return fault(PlanFault::collision, t, {it->second, robot.id}, "MMIC-Is swap cells");
            crawler_moves.emplace(edge, robot.id);
          }
        }
      }
    }
    return {};
  }

  // Loads, hand-offs and placements, in the order of the plan's events.
  PlanVerdict events() {
    // Every event's step, and the stops, first: an action that needs a robot must be done before
    // it stops, whichever event comes first in the list (a hand-off begun at t, its crane stopping
    // at t + 1).
    for (const PlanEvent& e : plan_.events) {
      if (e.t < 0 || e.t >= steps_)
        return fault(PlanFault::event, e.t, {}, "an event outside the plan's steps");
      if (e.type != PlanEvent::stop) continue;
      const RobotTrajectory* r = robot_of(e.robot);
      if (!r) return fault(PlanFault::event, e.t, {e.robot}, "a stop of no robot of the plan");
      if (!stopped_at_.emplace(r->id, e.t).second)
        return fault(PlanFault::event, e.t, {r->id}, "stops twice");
      if (!still(*r, e.t, steps_ - 1))
        return fault(PlanFault::move, e.t, {r->id}, "moves after it stopped");
    }
    for (const PlanEvent& e : plan_.events) {
      if (e.type == PlanEvent::stop) continue;
      PlanVerdict verdict;
      if (e.is_team_event()) {
        verdict = placement(e);
      } else {
        const RobotTrajectory* r = robot_of(e.robot);
        if (!r || r->kind != RobotKind::soll_e)
          return fault(PlanFault::load, e.t, {e.robot},
                       "a load, handoff or unload by a robot that is no SOLL-E");
        if (!running(e.robot, e.t))
          return fault(PlanFault::event, e.t, {e.robot},
                       "acts after it stopped at step " + std::to_string(stopped_at_[e.robot]));
        verdict = e.type == PlanEvent::load      ? load(e, *r)
                  : e.type == PlanEvent::handoff ? handoff(e, *r)
                                                 : unload(e, *r);
      }
      if (!verdict) return verdict;
    }
    // A voxel a crane took is bolted or unloaded at a depot: none may vanish.
    std::erase_if(held_, [&](const auto& held) { return stopped_at_.count(held.first) > 0; });
    if (!held_.empty()) {  // (one a crane held when it stopped is lost with it)
      const auto& [crane, cell] = *held_.begin();
      return fault(PlanFault::placement, steps_ - 1, {crane},
                   "a crane keeps " + geometry::to_string(cell) +
                       (bolt_failed(crane) ? " after its bolt failed: never bolted again"
                                           : " it took at a hand-off: never bolted") +
                       " nor unloaded at a depot");
    }
    return {};
  }

  // A placement, or a bolting that failed (fail): with a team, the team's cargo robot handed this
  // voxel to the team's crane at least hand-off + bolt steps before (and bolt steps after an
  // earlier failed bolting of it); that crane holds it (it may have walked with it since: a
  // relay), holding still while bolting beside the cell (a body cell face-adjacent to it, or a foot
  // it could swing the voxel in with), and the bolter still in an occupied cell beside it while
  // bolting. After a failure the crane holds the voxel until it is bolted again or unloaded at a
  // depot.
  PlanVerdict placement(const PlanEvent& e) {
    const bool failed = e.type == PlanEvent::fail;
    if (!e.cell) return fault(PlanFault::event, e.t, {}, "a place or fail event without a cell");
    if (failed && !e.team) return fault(PlanFault::event, e.t, {}, "a fail event without a team");
    if (!failed) placements_.push_back(*e.cell);
    if (!e.team) return {};
    const std::string what = "team " + std::to_string(*e.team) +
                             (failed ? " fails to bolt " : " places ") +
                             geometry::to_string(*e.cell);
    const auto handed = handed_to_team_.find({*e.team, geometry::pack(*e.cell)});
    if (handed == handed_to_team_.end())
      return fault(PlanFault::placement, e.t, {}, what + " without a hand-off by its cargo robot");
    const Handed& h = handed->second;
    if (h.from + plan_.timings.handoff + plan_.timings.bolt > e.t ||
        (h.last_failure && *h.last_failure + plan_.timings.bolt > e.t))
      return fault(PlanFault::placement, e.t, {},
                   what + " before the hand-off and the bolting are done");
    std::optional<RobotId> crane;
    bool bolter = false;
    const auto holding = held_.find(h.crane);
    const bool holds_it = holding != held_.end() && holding->second == *e.cell;
    for (const RobotTrajectory& r : plan_.robots) {
      if (r.team != e.team) continue;
      if (r.id == h.crane && holds_it && still(r, e.t - plan_.timings.bolt, e.t)) {
        const Stance& s = r.stances[static_cast<std::size_t>(e.t)];
        bool beside_cell = false;
        for (const Cell& c : body(s)) beside_cell = beside_cell || beside(c, *e.cell);
        for (const Direction d : geometry::kDirections) {
          const Face into{geometry::neighbour(*e.cell, geometry::opposite(d)), d};
          if (!structure_.occupied(into.cell, e.t)) continue;
          beside_cell =
              beside_cell || edge_adjacent(s.a, into, model_) || edge_adjacent(s.b, into, model_);
        }
        if (beside_cell) crane = r.id;
      }
      // A bolter that stopped before the bolting ended bolts nothing: that bolting can only fail.
      if (r.role == Role::bolter && r.kind == RobotKind::mmic_i &&
          still(r, e.t - plan_.timings.bolt, e.t) && (failed || running(r.id, e.t)))
        bolter = bolter || beside(r.cells[static_cast<std::size_t>(e.t)], *e.cell);
    }
    if (!crane)
      return fault(PlanFault::placement, e.t, {},
                   what + " without the crane that took it holding it still beside it");
    if (!bolter)
      return fault(PlanFault::placement, e.t, {}, what + " without its bolter still beside it");
    if (failed) {
      handed->second.last_failure = e.t;
    } else {
      held_.erase(*crane);
      handed_to_team_.erase(handed);
    }
    return {};
  }

  // True if robot `id` has not stopped before step t (a stop: from its step on the robot keeps its
  // pose to the end of the plan, does nothing, and need not end at its endpoint).
  bool running(RobotId id, std::int64_t t) const {
    const auto s = stopped_at_.find(id);
    return s == stopped_at_.end() || t <= s->second;
  }

  // An unload, at a depot and holding still: a voxel a crane holds (after its bolt failed, or a
  // stop), or one a cargo robot loaded and never handed off.
  PlanVerdict unload(const PlanEvent& e, const RobotTrajectory& r) {
    if (loaded_[e.robot]) {  // a cargo robot's
      if (!at_a_depot(r.stances[static_cast<std::size_t>(e.t)]))
        return fault(PlanFault::load, e.t, {e.robot}, "unloads away from the depots");
      if (!still(r, e.t, e.t + plan_.timings.load))
        return fault(PlanFault::load, e.t, {e.robot}, "moves while unloading");
      loaded_[e.robot] = false;
      return {};
    }
    const auto held = held_.find(e.robot);
    if (!e.cell || held == held_.end() || !(held->second == *e.cell))
      return fault(PlanFault::load, e.t, {e.robot}, "unloads a voxel it does not hold");
    if (!at_a_depot(r.stances[static_cast<std::size_t>(e.t)]))
      return fault(PlanFault::load, e.t, {e.robot}, "unloads away from the depots");
    if (!still(r, e.t, e.t + plan_.timings.load))
      return fault(PlanFault::load, e.t, {e.robot}, "moves while unloading");
    held_.erase(held);
    handed_to_team_.erase({*r.team, geometry::pack(*e.cell)});
    return {};
  }

  // A load: at a depot, holding still, into an empty backpack.
  PlanVerdict load(const PlanEvent& e, const RobotTrajectory& r) {
    if (!at_a_depot(r.stances[static_cast<std::size_t>(e.t)]))
      return fault(PlanFault::load, e.t, {e.robot}, "loads away from the depots");
    if (!still(r, e.t, e.t + plan_.timings.load))
      return fault(PlanFault::load, e.t, {e.robot}, "moves while loading");
    if (loaded_[e.robot])
      return fault(PlanFault::load, e.t, {e.robot}, "loads a second voxel into a full backpack");
    loaded_[e.robot] = true;
    return {};
  }

  // A hand-off: of a loaded voxel, holding still; a delivery's next to its cell, a construction's
  // to the team's crane standing still beside the cargo robot.
  PlanVerdict handoff(const PlanEvent& e, const RobotTrajectory& r) {
    const Stance& s = r.stances[static_cast<std::size_t>(e.t)];
    if (!loaded_[e.robot])
      return fault(PlanFault::handoff, e.t, {e.robot}, "hands off a voxel it never loaded");
    if (!still(r, e.t, e.t + plan_.timings.handoff))
      return fault(PlanFault::handoff, e.t, {e.robot}, "moves while handing off");
    if (!running(e.robot, e.t + plan_.timings.handoff))
      return fault(PlanFault::handoff, e.t, {e.robot}, "stops before its hand-off is done");
    if (e.cell && (plan_.prebuilt || !r.team)) {
      bool next_to = false;
      for (const Cell& c : body(s)) {
        next_to = next_to || beside(c, *e.cell);
        if (c == *e.cell)
          return fault(PlanFault::handoff, e.t, {e.robot}, "stands in the cell it delivers to");
      }
      if (!next_to)
        return fault(PlanFault::handoff, e.t, {e.robot},
                     "hands off away from " + geometry::to_string(*e.cell));
    } else if (e.cell) {
      bool hands_full = false, failed = false;
      std::optional<RobotId> to_crane;
      for (const RobotTrajectory& k : plan_.robots) {
        if (k.team != r.team || k.role != Role::crane || k.kind != RobotKind::soll_e) continue;
        if (held_.count(k.id)) {  // its hands are full: a voxel not bolted yet
          hands_full = true;
          failed = bolt_failed(k.id);
          continue;
        }
        if (!still(k, e.t, e.t + plan_.timings.handoff)) continue;
        if (!running(k.id, e.t + plan_.timings.handoff)) continue;  // it stops before taking it
        for (const Cell& a : body(s))
          for (const Cell& b : body(k.stances[static_cast<std::size_t>(e.t)]))
            if (!to_crane && beside(a, b)) to_crane = k.id;
      }
      if (!to_crane)
        return fault(PlanFault::handoff, e.t, {e.robot},
                     "hands off " + geometry::to_string(*e.cell) +
                         (!hands_full ? " with no crane of its team holding still beside it"
                          : failed    ? " to a crane still holding a voxel whose bolt failed"
                                      : " to a crane still holding a voxel it has not bolted"));
      handed_to_team_[{*r.team, geometry::pack(*e.cell)}] = {e.t, std::nullopt, *to_crane};
      held_[*to_crane] = *e.cell;
    }
    loaded_[e.robot] = false;
    return {};
  }

  // The placements form a valid order (the graphs' independent order verifier).
  PlanVerdict order() const {
    if (plan_.prebuilt) return {};
    if (const auto verdict = graphs::verify_order(scenario_.target, placements_); !verdict) {
      PlanVerdict result;
      result.fault = PlanFault::order;
      result.message = "placements: " + verdict.message;
      return result;
    }
    return {};
  }

  // True if stance s has a foot on a depot's top face.
  bool at_a_depot(const Stance& s) const {
    return std::any_of(plan_.depots.begin(), plan_.depots.end(), [&](const BaseCell& d) {
      const Face top{{d.x, d.y, 0}, Direction::plus_z};
      return s.a == top || s.b == top;
    });
  }

  const RobotTrajectory* robot_of(RobotId id) const {
    for (const RobotTrajectory& r : plan_.robots)
      if (r.id == id) return &r;
    return nullptr;
  }
  // True if the robot keeps one pose over steps [from, to] (both inside the plan).
  // (Runs are kept canonical — adjacent runs differ — so the run holding `from` must outlast `to`.)
  bool still(const RobotTrajectory& r, std::int64_t from, std::int64_t to) const {
    if (from < 0 || to >= steps_) return false;
    const auto f = static_cast<std::size_t>(from);
    const auto run = r.kind == RobotKind::soll_e ? r.stances.run_bounds(f) : r.cells.run_bounds(f);
    return run.second > to;
  }

  // The steps at which something may change, in order: 0, every step at which a robot's pose
  // changes and the one before it (its move), and every event's step (a placement changes the
  // structure). Between two of them every robot keeps its pose and the structure stays, so a check
  // of poses, moves and conflicts at each of them answers for every step — and a plan of poses as
  // runs that claims a makespan of 10^15 steps is not walked step by step. O(R log R + robots · S)
  // for R runs and S such steps.
  std::vector<std::int64_t> changing_steps() const {
    std::vector<std::int64_t> steps{0}, more, merged;
    // Merged robot by robot, so that what is held is the distinct steps, not every run's.
    auto merge = [&] {
      std::sort(more.begin(), more.end());
      merged.clear();
      std::merge(steps.begin(), steps.end(), more.begin(), more.end(), std::back_inserter(merged));
      merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
      steps.swap(merged);
      more.clear();
    };
    auto add = [&](const auto& poses) {
      for (const auto& run : poses.runs()) {
        if (run.from > 0) more.push_back(run.from - 1);
        more.push_back(run.from);
      }
    };
    for (const RobotTrajectory& r : plan_.robots) {
      if (r.kind == RobotKind::soll_e) {
        add(r.stances);
      } else {
        add(r.cells);
      }
      merge();
    }
    for (const PlanEvent& e : plan_.events)
      if (e.t >= 0 && e.t < steps_) more.push_back(e.t);
    merge();
    while (!steps.empty() && steps.back() >= steps_) steps.pop_back();
    return steps;
  }

  const Scenario& scenario_;
  const Plan& plan_;
  const PlanExpectations& expected_;
  const SolleModel& model_;
  const Occupancy structure_;
  const std::int64_t steps_;
  std::vector<std::int64_t> checked_;  ///< changing_steps(), once the lengths are known good
  // Construction: hand-offs not yet placed, by (team, packed cell).
  struct Handed {
    std::int64_t from = 0;                     // the hand-off's step
    std::optional<std::int64_t> last_failure;  // the last failed bolting of the voxel, if any
    RobotId crane = 0;                         // who took it
  };
  std::map<std::pair<int, std::uint64_t>, Handed> handed_to_team_;
  // Robots that stopped, and the step.
  std::map<RobotId, std::int64_t> stopped_at_;
  // Cranes holding a voxel (from the hand-off to its bolting or unloading), and its cell.
  std::map<RobotId, Cell> held_;
  // True if the voxel crane `crane` holds has had a failed bolting.
  bool bolt_failed(RobotId crane) const {
    const auto held = held_.find(crane);
    if (held == held_.end()) return false;
    for (const auto& [key, h] : handed_to_team_)
      if (h.crane == crane && key.second == geometry::pack(held->second))
        return bool(h.last_failure);
    return false;
  }
  std::map<RobotId, bool> loaded_;
  std::vector<Cell> placements_;
};

}  // namespace

PlanVerdict verify_plan(const Scenario& scenario, const Plan& plan,
                        const PlanExpectations& expected) {
  return PlanChecker(scenario, plan, expected).check();
}

}  // namespace voxplan::planning
