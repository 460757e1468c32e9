// The two robot kinds as search spaces for multi_label_astar.
#pragma once

#include <cstdlib>

#include "voxplan/planning/pose_graph.hpp"

namespace voxplan::planning {

/// SOLL-E: stances on the structure's footholds; each move swings one foot.
struct SolleSpace {
  using Pose = Stance;
  using PoseHash = StanceHash;
  const Structure& structure;
  SolleModel model;

  /// The same stances as stance_moves, without allocating.
  void neighbours(const Stance& s, std::vector<Stance>& out) const {
    for_each_adjacent_foothold(structure, s.a, model, [&](const Face& to, Adjacency) {
      if (to != s.b) out.push_back(Stance::of(s.a, to));
    });
    for_each_adjacent_foothold(structure, s.b, model, [&](const Face& to, Adjacency) {
      if (to != s.a) out.push_back(Stance::of(s.b, to));
    });
  }
  static void cells(const Stance& s, std::vector<Cell>& out) {
    const Cell a = s.a.outside(), b = s.b.outside();
    out.push_back(a);
    if (b != a) out.push_back(b);
  }
  /// The paper's Manhattan distance from the feet to the target's, as a lower bound on the moves.
  /// A move keeps one foot and swings the other to a foothold edge-adjacent to the kept one, so the
  /// swung face centre travels at most 2 cells (4 half cells): the sum of both feet's centres, and
  /// each foot's distance to its match, change by at most 4 half cells per move. The larger of the
  /// two bounds, divided by 4 and rounded up, never overestimates and changes by at most one.
  static int heuristic(const Stance& s, const Stance& g) {
    const int straight = face_distance(s.a, g.a) + face_distance(s.b, g.b);
    const int crossed = face_distance(s.a, g.b) + face_distance(s.b, g.a);
    const Cell mid = centre(s.a) + centre(s.b), goal = centre(g.a) + centre(g.b);
    const int midpoint = geometry::manhattan_distance(mid, goal);
    return (std::max(std::min(straight, crossed), midpoint) + 3) / 4;
  }
  /// A face centre in half cells (up to a common offset).
  static Cell centre(const Face& f) { return f.cell + f.cell + geometry::offset(f.normal); }
  /// Manhattan distance between face centres, in half cells.
  static int face_distance(const Face& f, const Face& g) {
    return geometry::manhattan_distance(centre(f), centre(g));
  }
};

/// MMIC-I: occupied cells; each move crawls to a face-adjacent occupied cell.
struct CrawlerSpace {
  using Pose = Cell;
  struct PoseHash {
    std::size_t operator()(const Cell& c) const noexcept {
      return static_cast<std::size_t>(geometry::pack(c) * 0x9E3779B97F4A7C15ULL);
    }
  };
  const Structure& structure;

  void neighbours(const Cell& c, std::vector<Cell>& out) const {
    const auto moves = crawler_moves(structure, c);
    out.insert(out.end(), moves.begin(), moves.end());
  }
  static void cells(const Cell& c, std::vector<Cell>& out) { out.push_back(c); }
  static int heuristic(const Cell& a, const Cell& b) { return geometry::manhattan_distance(a, b); }
};

}  // namespace voxplan::planning
