// Pose graphs of the two robot kinds over the current structure (paper §II). Both are implicit:
// neighbours are computed from the structure's occupancy, so a placement updates them in O(1) by
// updating the structure (see Structure::place), with no graph to rebuild.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <span>
#include <vector>

#include "voxplan/planning/model/robot_model.hpp"
#include "voxplan/planning/model/structure.hpp"

namespace voxplan::planning {

/// A SOLL-E stance: two distinct, edge-adjacent footholds, stored in a canonical order.
struct Stance {
  geometry::Face a;
  geometry::Face b;
  friend bool operator==(const Stance&, const Stance&) = default;
  /// The stance of two feet in canonical order (the smaller face first: by cell, then normal).
  /// O(1); inline, as the searches make one for every move they generate.
  static Stance of(const geometry::Face& f, const geometry::Face& g) {
    const bool f_first =
        f.cell != g.cell ? f.cell < g.cell : geometry::index(f.normal) < geometry::index(g.normal);
    return f_first ? Stance{f, g} : Stance{g, f};
  }
};

/// Hash of a stance.
struct StanceHash {
  std::size_t operator()(const Stance& s) const noexcept {
    return FaceHash{}(s.a) * 31 + FaceHash{}(s.b);
  }
};

/// How two footholds are edge-adjacent: in one plane (flat), around a convex edge of one cell, or
/// across a concave corner.
enum class Adjacency : std::uint8_t { flat, convex, concave };

/// Calls visit(face, adjacency) for every foothold edge-adjacent to foothold `f` (see
/// adjacent_footholds), in the order of the directions and then flat, convex, concave, without
/// allocating, from the structure's adjacency masks (Structure::adjacent_foothold_mask). O(1).
template <class Visit>
void for_each_adjacent_foothold(const Structure& s, const geometry::Face& f,
                                const SolleModel& model, Visit&& visit) {
  constexpr std::uint32_t kFlat = 0b001'001'001'001'001'001, kConvex = kFlat << 1,
                          kConcave = kFlat << 2;
  const std::uint32_t kinds =
      (model.flat ? kFlat : 0) | (model.convex ? kConvex : 0) | (model.concave ? kConcave : 0);
  std::uint32_t mask = s.adjacent_foothold_mask(f);
  for (mask &= kinds; mask != 0; mask &= mask - 1) {
    const auto bit = static_cast<unsigned>(std::countr_zero(mask));
    const auto d = static_cast<geometry::Direction>(bit / 3);
    visit(Structure::adjacent_candidate(f, d, bit % 3), static_cast<Adjacency>(bit % 3));
  }
}

/// Appends to `out` the stances with a foot on a foothold face of the voxel at `cell`. Called
/// right after Structure::place(cell), these are all the stances the placement made: it makes
/// footholds of the new voxel's free faces only (the faces it covers stop being ones), and two
/// footholds are a stance whenever they are edge-adjacent. So every move the placement made has
/// one of them at an end (LandmarkDistances::lower). O(1) (at most 6 · 12 stances).
inline void append_stances_on(const Structure& s, const geometry::Cell& cell,
                              const SolleModel& model, std::vector<Stance>& out) {
  for (const geometry::Direction d : geometry::kDirections) {
    const geometry::Face f{cell, d};
    if (!s.is_foothold(f)) continue;
    for_each_adjacent_foothold(s, f, model, [&](const geometry::Face& g, Adjacency) {
      out.push_back(Stance::of(f, g));
    });
  }
}

/// The footholds edge-adjacent to foothold `f`, with how, for the stance kinds `model` allows:
/// for each d perpendicular to the normal n of f = (c, n): flat (c + d, n), convex (c, d), concave
/// (c + n + d, -d), whichever are footholds. @pre f is a foothold. O(1) (at most 12 candidates).
std::vector<std::pair<geometry::Face, Adjacency>> adjacent_footholds(const Structure& s,
                                                                     const geometry::Face& f,
                                                                     const SolleModel& model);

/// True if the two faces form a stance on `s`: both footholds, distinct, edge-adjacent. O(1).
bool is_stance(const Structure& s, const geometry::Face& f, const geometry::Face& g,
               const SolleModel& model);

/// The cells a stance occupies, without allocating: the outside cell of its first foot, then that
/// of the second if it is another.
struct StanceCells {
  std::array<geometry::Cell, 2> cells{};
  std::size_t count = 0;  ///< 0 (no stance), 1 or 2
  const geometry::Cell* begin() const { return cells.data(); }
  const geometry::Cell* end() const { return cells.data() + count; }
  bool contains(const geometry::Cell& c) const {
    return (count > 0 && cells[0] == c) || (count == 2 && cells[1] == c);
  }
};
/// The cells of `stance` as a StanceCells. O(1).
inline StanceCells cells_of(const Stance& stance) {
  const geometry::Cell a = stance.a.outside(), b = stance.b.outside();
  return {{a, b}, a == b ? std::size_t{1} : std::size_t{2}};
}
/// The cells a stance occupies: the outside cells of its two feet (one or two cells).
std::vector<geometry::Cell> stance_cells(const Stance& stance);

/// The stances one SOLL-E move away: one foot stays, the other swings to another foothold
/// edge-adjacent to the fixed one. O(1).
std::vector<Stance> stance_moves(const Structure& s, const Stance& stance, const SolleModel& model);

/// Every stance on `s`. O(footholds).
std::vector<Stance> all_stances(const Structure& s, const SolleModel& model);

/// The cells one MMIC-I move away from `cell`: face-adjacent occupied cells. O(1).
std::vector<geometry::Cell> crawler_moves(const Structure& s, const geometry::Cell& cell);

/// A face centre in half cells (up to a common offset).
inline geometry::Cell face_centre(const geometry::Face& f) {
  return f.cell + f.cell + geometry::offset(f.normal);
}

/// Manhattan distance between face centres, in half cells.
inline int face_distance(const geometry::Face& f, const geometry::Face& g) {
  return geometry::manhattan_distance(face_centre(f), face_centre(g));
}

/// What fewest_moves looks at of a stance: its feet's face centres and their sum. A search
/// computes them once per goal and per pose it reaches instead of once per pair. O(1).
struct StanceCentres {
  geometry::Cell a, b, sum;
};
inline StanceCentres stance_centres(const Stance& s) {
  const geometry::Cell a = face_centre(s.a), b = face_centre(s.b);
  return {a, b, a + b};
}

/// A lower bound on the SOLL-E moves from stance s to stance g: the paper's Manhattan distance from
/// the feet to the target's (§II). A move keeps one foot and swings the other to a foothold
/// edge-adjacent to the kept one, so the swung face centre travels at most 2 cells (4 half cells):
/// the sum of both feet's centres, and each foot's distance to its match, change by at most 4 half
/// cells per move. The larger of the two bounds, divided by 4 and rounded up, never overestimates
/// and changes by at most one per move (consistent). O(1).
inline int fewest_moves(const StanceCentres& s, const StanceCentres& g) {
  using geometry::manhattan_distance;
  const int straight = manhattan_distance(s.a, g.a) + manhattan_distance(s.b, g.b);
  const int crossed = manhattan_distance(s.a, g.b) + manhattan_distance(s.b, g.a);
  const int midpoint = manhattan_distance(s.sum, g.sum);
  return (std::max(std::min(straight, crossed), midpoint) + 3) / 4;
}
/// The same, from the stances. O(1).
inline int fewest_moves(const Stance& s, const Stance& g) {
  return fewest_moves(stance_centres(s), stance_centres(g));
}

/// fewest_moves from any stance of `from` to any of `to`. O(|from| · |to|).
inline std::int64_t fewest_moves(std::span<const Stance> from, std::span<const Stance> to) {
  int best = std::numeric_limits<int>::max();
  for (const Stance& a : from)
    for (const Stance& b : to) best = std::min(best, fewest_moves(a, b));
  return best;
}

}  // namespace voxplan::planning
