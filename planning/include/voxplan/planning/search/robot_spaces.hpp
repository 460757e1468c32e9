// The two robot kinds as search spaces for multi_label_astar.
#pragma once

#include <cstdlib>

#include "voxplan/planning/model/pose_graph.hpp"

namespace voxplan::planning {

/// SOLL-E: stances on the structure's footholds; each move swings one foot.
struct SolleSpace {
  using Pose = Stance;
  using PoseHash = StanceHash;
  const Structure& structure;
  SolleModel model;

  /// The same stances as stance_moves, without allocating.
  void neighbours(const Stance& s, std::vector<Stance>& out) const {
    for_each_adjacent_foothold(structure, s.a, model, [&](const geometry::Face& to, Adjacency) {
      if (to != s.b) out.push_back(Stance::of(s.a, to));
    });
    for_each_adjacent_foothold(structure, s.b, model, [&](const geometry::Face& to, Adjacency) {
      if (to != s.a) out.push_back(Stance::of(s.b, to));
    });
  }
  /// Numbers stances by their first foot's face in the structure's box and how the second foot
  /// lies from it (its cell one step or none along each axis, its normal): distinct for every
  /// stance, O(1) (NumberedPoses).
  struct StanceKeys {
    geometry::CellBox box;  // the structure's
    std::uint64_t operator()(const Stance& s) const {
      const geometry::Cell& c = s.a.cell;
      if (!box.contains(c)) return kNoPoseKey;
      const geometry::Cell d = s.b.cell - c;
      if (d.x < -1 || d.x > 1 || d.y < -1 || d.y > 1 || d.z < -1 || d.z > 1) return kNoPoseKey;
      const auto face = static_cast<std::uint64_t>(box.index(c)) * 6 +
                        static_cast<std::uint64_t>(geometry::index(s.a.normal));
      const auto other =
          static_cast<std::uint64_t>(((d.z + 1) * 3 + (d.y + 1)) * 3 + (d.x + 1)) * 6 +
          static_cast<std::uint64_t>(geometry::index(s.b.normal));
      return face * 162 + other;
    }
  };
  StanceKeys pose_keys() const { return {structure.box()}; }
  static void cells(const Stance& s, std::vector<geometry::Cell>& out) {
    const geometry::Cell a = s.a.outside(), b = s.b.outside();
    out.push_back(a);
    if (b != a) out.push_back(b);
  }
  /// The paper's Manhattan distance from the feet to the target's (fewest_moves).
  static int heuristic(const Stance& s, const Stance& g) { return fewest_moves(s, g); }
  /// The same from what it looks at of each stance, computed once (KeyedHeuristic).
  using HeuristicKey = StanceCentres;
  static StanceCentres heuristic_key(const Stance& s) { return stance_centres(s); }
  static int heuristic(const StanceCentres& s, const StanceCentres& g) {
    return fewest_moves(s, g);
  }
};

/// MMIC-I: occupied cells; each move crawls to a face-adjacent occupied cell.
struct CrawlerSpace {
  using Pose = geometry::Cell;
  using PoseHash = geometry::CellHash;
  const Structure& structure;

  void neighbours(const geometry::Cell& c, std::vector<geometry::Cell>& out) const {
    const auto moves = crawler_moves(structure, c);
    out.insert(out.end(), moves.begin(), moves.end());
  }
  static void cells(const geometry::Cell& c, std::vector<geometry::Cell>& out) { out.push_back(c); }
  static int heuristic(const geometry::Cell& a, const geometry::Cell& b) {
    return geometry::manhattan_distance(a, b);
  }
};

}  // namespace voxplan::planning
