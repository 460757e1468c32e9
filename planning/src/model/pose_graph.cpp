#include "voxplan/planning/model/pose_graph.hpp"

#include <tuple>

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;
using geometry::Face;

std::vector<std::pair<Face, Adjacency>> adjacent_footholds(const Structure& s, const Face& f,
                                                           const SolleModel& model) {
  std::vector<std::pair<Face, Adjacency>> result;
  for_each_adjacent_foothold(s, f, model,
                             [&](const Face& g, Adjacency kind) { result.emplace_back(g, kind); });
  return result;
}

bool is_stance(const Structure& s, const Face& f, const Face& g, const SolleModel& model) {
  if (f == g || !s.is_foothold(f) || !s.is_foothold(g)) return false;
  for (const auto& [h, kind] : adjacent_footholds(s, f, model)) {
    if (h == g) return true;
  }
  return false;
}

std::vector<Cell> stance_cells(const Stance& stance) {
  const StanceCells cells = cells_of(stance);
  return {cells.begin(), cells.end()};
}

std::vector<Stance> stance_moves(const Structure& s, const Stance& stance,
                                 const SolleModel& model) {
  std::vector<Stance> result;
  for (const auto& [fixed, swinging] :
       {std::pair{stance.a, stance.b}, std::pair{stance.b, stance.a}}) {
    for (const auto& [to, kind] : adjacent_footholds(s, fixed, model)) {
      if (to != swinging) result.push_back(Stance::of(fixed, to));
    }
  }
  return result;
}

std::vector<Stance> all_stances(const Structure& s, const SolleModel& model) {
  std::vector<Stance> result;
  for (const Face& f : s.footholds()) {
    for (const auto& [g, kind] : adjacent_footholds(s, f, model)) {
      if (Stance::of(f, g).a == f) result.push_back({f, g});  // each stance once
    }
  }
  return result;
}

std::vector<Cell> crawler_moves(const Structure& s, const Cell& cell) {
  std::vector<Cell> result;
  for (const Direction d : geometry::kDirections) {
    const Cell next = geometry::neighbour(cell, d);
    if (s.is_occupied(next)) result.push_back(next);
  }
  return result;
}

}  // namespace voxplan::planning
