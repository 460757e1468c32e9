#include "voxplan/graphs/node_order.hpp"

#include <algorithm>
#include <utility>

#include "voxplan/graphs/unbuildable.hpp"

namespace voxplan::graphs {

using geometry::Configuration;
using geometry::VoxelId;

using geometry::Axis;
using geometry::Cell;
using geometry::Direction;
using geometry::kNoVoxel;

namespace {

constexpr std::uint32_t kUnvisited = 0xFFFFFFFFu;

// Orders one slice; appends its voxels to `out`. `built_before[t] == s` marks the slices t that
// precede slice s. Scratch arrays are indexed by voxel id and reset for the slice's voxels on exit.
class SliceOrderer {
 public:
  SliceOrderer(const Configuration& configuration, const SliceGraph& slices, SliceSeed seed)
      : configuration_(configuration),
        slices_(slices),
        seed_rule_(seed),
        distance_(configuration.size(), kUnvisited),
        outward_(configuration.size(), 0),
        pending_in_(configuration.size(), 0),
        built_before_(boost::num_vertices(slices.graph), kUnvisited) {}

  void order(SliceId s, std::vector<VoxelId>& out) {
    const SliceDigraph& g = slices_.graph;
    for (auto [e, end] = boost::in_edges(s, g); e != end; ++e) {
      built_before_[boost::source(*e, g)] = s;
    }
    const std::vector<VoxelId>& voxels = g[s].voxels;  // sorted by (y, x)
    const VoxelId seed = choose_seed(s, voxels);
    orient_by_bfs(seed);
    repair(voxels);
    topological_order(seed, voxels, out);
    for (const VoxelId v : voxels) {
      distance_[v] = kUnvisited;
      outward_[v] = 0;
    }
  }

 private:
  // True if the vertical neighbour of v in direction d is built before v's slice s is started.
  bool is_built_beside(VoxelId v, SliceId s, Direction d) const {
    if (d == Direction::minus_z && configuration_.cell(v).z == 1) return true;  // the base
    const VoxelId w = configuration_.neighbour(v, d);
    return w != kNoVoxel && built_before_[slices_.slice_of[w]] == s;
  }

  // True if the cell that holds v up (or from above) is the base or has a face-neighbour in its
  // own layer: not the top of a one-voxel pedestal, where the robots have least to stand on.
  bool is_braced(VoxelId v, Direction support) const {
    if (support == Direction::minus_z && configuration_.cell(v).z == 1) return true;
    const VoxelId w = configuration_.neighbour(v, support);
    for (const Direction d :
         {Direction::plus_x, Direction::minus_x, Direction::plus_y, Direction::minus_y}) {
      if (configuration_.neighbour(w, d) != kNoVoxel) return true;
    }
    return false;
  }

  // The seed: among the voxels held by a built cell, those that are braced (is_braced) if there
  // are any, else all; of them the first in (y, x) or the most central (SliceSeed).
  VoxelId choose_seed(SliceId s, const std::vector<VoxelId>& voxels) {
    std::vector<Cell> sandwiched;
    std::vector<VoxelId> held, braced;
    for (const VoxelId v : voxels) {
      const bool below = is_built_beside(v, s, Direction::minus_z);
      const bool above = is_built_beside(v, s, Direction::plus_z);
      if (below && above) sandwiched.push_back(configuration_.cell(v));
      if (!below && !above) continue;
      held.push_back(v);
      if (is_braced(v, below ? Direction::minus_z : Direction::plus_z)) braced.push_back(v);
    }
    if (!sandwiched.empty()) {
      throw UnbuildableConfiguration(
          "no valid order: voxels would have to go between two built cells along z", sandwiched);
    }
    if (held.empty()) {
      throw UnbuildableConfiguration("no valid order: a layer is not attached to anything built",
                                     {configuration_.cell(voxels.front())});
    }
    const std::vector<VoxelId>& candidates = braced.empty() ? held : braced;
    const bool central = seed_rule_ == SliceSeed::central || (seed_rule_ == SliceSeed::automatic &&
                                                              voxels.size() >= kCentralSeedVoxels);
    return central ? most_central(voxels, candidates) : candidates.front();
  }

  // The candidate whose largest BFS distance to four extreme voxels of the slice is least, ties by
  // the least sum of the four distances, then the first in (y, x). The extremes are farthest-point
  // sweeps: p1 farthest from a candidate, p2 farthest from p1, then p3 and p4 farthest from those
  // found so far (the largest least distance, ties by the largest sum). On a rectangle they are its
  // corners, and the candidate is its centre. Five BFS: O(slice).
  VoxelId most_central(const std::vector<VoxelId>& voxels, const std::vector<VoxelId>& candidates) {
    if (nearest_extreme_.empty()) {  // allocated by the first central seed, not for every order
      nearest_extreme_.resize(configuration_.size());
      farthest_extreme_.resize(configuration_.size());
      extreme_sum_.resize(configuration_.size());
    }
    for (const VoxelId v : voxels) {
      nearest_extreme_[v] = kUnvisited;
      farthest_extreme_[v] = 0;
      extreme_sum_[v] = 0;
    }
    constexpr int kExtremes = 4;
    VoxelId extreme = bfs(candidates.front());
    for (int found = 1;; ++found) {
      bfs(extreme);
      for (const VoxelId v : voxels) {
        nearest_extreme_[v] = std::min(nearest_extreme_[v], distance_[v]);
        farthest_extreme_[v] = std::max(farthest_extreme_[v], distance_[v]);
        extreme_sum_[v] += distance_[v];
      }
      if (found == kExtremes) break;
      for (const VoxelId v : voxels) {
        if (std::pair(nearest_extreme_[v], extreme_sum_[v]) >
            std::pair(nearest_extreme_[extreme], extreme_sum_[extreme]))
          extreme = v;
      }
    }
    VoxelId best = candidates.front();
    for (const VoxelId v : candidates) {
      if (std::pair(farthest_extreme_[v], extreme_sum_[v]) <
          std::pair(farthest_extreme_[best], extreme_sum_[best]))
        best = v;
    }
    return best;
  }

  // BFS over the slice from `from` (4-connectivity): distance_ of its voxels, queue_ in BFS order;
  // returns the last voxel reached (one of the farthest). It clears the previous BFS's distances
  // (those of queue_) first; distance_ is kUnvisited everywhere else.
  VoxelId bfs(VoxelId from) {
    for (const VoxelId v : queue_) distance_[v] = kUnvisited;
    queue_.clear();
    queue_.push_back(from);
    distance_[from] = 0;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const VoxelId v = queue_[head];
      for (Direction d : geometry::kLayerDirections) {
        const VoxelId w = configuration_.neighbour(v, d);
        if (w != kNoVoxel && distance_[w] == kUnvisited) {
          distance_[w] = distance_[v] + 1;
          queue_.push_back(w);
        }
      }
    }
    return queue_.back();
  }

  // Bit a of outward_[v] (a = 0 for x, 1 for y) is set when the edge to v's +a neighbour points
  // away from v.
  static constexpr std::uint8_t bit(Axis a) { return static_cast<std::uint8_t>(1u << index(a)); }

  void orient_by_bfs(VoxelId seed) {
    bfs(seed);
    for (const VoxelId v : queue_) {
      for (Axis a : {Axis::x, Axis::y}) {
        const VoxelId w = configuration_.neighbour(v, geometry::direction(a, true));
        if (w != kNoVoxel && distance_[v] < distance_[w]) outward_[v] |= bit(a);
      }
    }
  }

  bool incoming_from_higher(VoxelId v, Axis a) const {
    return configuration_.neighbour(v, geometry::direction(a, true)) != kNoVoxel &&
           !(outward_[v] & bit(a));
  }
  bool incoming_from_lower(VoxelId v, Axis a) const {
    const VoxelId w = configuration_.neighbour(v, geometry::direction(a, false));
    return w != kNoVoxel && (outward_[w] & bit(a));
  }
  bool violates(VoxelId v) const {
    for (Axis a : {Axis::x, Axis::y}) {
      if (incoming_from_lower(v, a) && incoming_from_higher(v, a)) return true;
    }
    return false;
  }

  void repair(const std::vector<VoxelId>& sorted_voxels) {
    for (const VoxelId start : sorted_voxels) {
      if (!violates(start)) continue;
      stack_.push_back(start);
      while (!stack_.empty()) {
        const VoxelId v = stack_.back();
        stack_.pop_back();
        if (!violates(v)) continue;
        for (Axis a : {Axis::x, Axis::y}) {
          if (!incoming_from_higher(v, a)) continue;
          outward_[v] |= bit(a);
          stack_.push_back(configuration_.neighbour(v, geometry::direction(a, true)));
        }
      }
    }
  }

  // Kahn's algorithm over the repaired orientation, FIFO from the seed. A voxel is marked with
  // kPlaced in pending_in_ once it is in the order.
  void topological_order(VoxelId seed, const std::vector<VoxelId>& voxels,
                         std::vector<VoxelId>& out) {
    constexpr std::uint8_t kPlaced = 0xFF;
    for (const VoxelId v : voxels) {
      pending_in_[v] = 0;
      for (Axis a : {Axis::x, Axis::y}) {
        pending_in_[v] = static_cast<std::uint8_t>(pending_in_[v] + incoming_from_lower(v, a) +
                                                   incoming_from_higher(v, a));
      }
    }
    const std::size_t first = out.size();
    out.push_back(seed);
    pending_in_[seed] = kPlaced;
    auto release = [&](VoxelId w) {
      if (--pending_in_[w] == 0) {
        pending_in_[w] = kPlaced;
        out.push_back(w);
      }
    };
    for (std::size_t head = first; head < out.size(); ++head) {
      const VoxelId v = out[head];
      for (Axis a : {Axis::x, Axis::y}) {
        const VoxelId higher = configuration_.neighbour(v, geometry::direction(a, true));
        const VoxelId lower = configuration_.neighbour(v, geometry::direction(a, false));
        if (higher != kNoVoxel && (outward_[v] & bit(a))) release(higher);
        if (lower != kNoVoxel && !(outward_[lower] & bit(a))) release(lower);
      }
    }
    if (out.size() - first != voxels.size()) {
      std::vector<Cell> unplaced;
      for (const VoxelId v : voxels) {
        if (pending_in_[v] != kPlaced) unplaced.push_back(configuration_.cell(v));
      }
      throw UnbuildableConfiguration("no valid order found inside a layer (cyclic dependencies)",
                                     unplaced);
    }
  }

  const Configuration& configuration_;
  const SliceGraph& slices_;
  SliceSeed seed_rule_;
  std::vector<std::uint32_t> distance_;
  // most_central's scratch, by voxel id (empty until a central seed is chosen): the least, largest
  // and summed distance to the extremes.
  std::vector<std::uint32_t> nearest_extreme_, farthest_extreme_, extreme_sum_;
  std::vector<std::uint8_t> outward_;
  std::vector<std::uint8_t> pending_in_;
  std::vector<SliceId> built_before_;
  std::vector<VoxelId> queue_;
  std::vector<VoxelId> stack_;
};

}  // namespace

std::string_view to_string(SliceSeed seed) {
  switch (seed) {
    case SliceSeed::first:
      return "first";
    case SliceSeed::central:
      return "central";
    case SliceSeed::automatic:
      break;
  }
  return "auto";
}

std::optional<SliceSeed> slice_seed_named(std::string_view name) {
  for (const SliceSeed seed : kSliceSeeds)
    if (to_string(seed) == name) return seed;
  return std::nullopt;
}

void order_node_voxels(const Configuration& configuration, const SliceGraph& slices,
                       DependencyGraph& graph, SliceSeed seed) {
  SliceOrderer orderer(configuration, slices, seed);
  for (NodeId v = 0; v < boost::num_vertices(graph); ++v) {
    DependencyNode& node = graph[v];
    node.voxels.clear();
    for (const SliceId s : node.slices) orderer.order(s, node.voxels);
  }
}

}  // namespace voxplan::graphs
