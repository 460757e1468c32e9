#include "voxplan/graphs/node_order.hpp"

#include <algorithm>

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
  SliceOrderer(const Configuration& configuration, const SliceGraph& slices)
      : configuration_(configuration),
        slices_(slices),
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

  // The seed: the first voxel in (y, x) held by a built cell that is braced (is_braced), else the
  // first held at all.
  VoxelId choose_seed(SliceId s, const std::vector<VoxelId>& voxels) const {
    std::vector<Cell> sandwiched;
    VoxelId seed = kNoVoxel, braced = kNoVoxel;
    for (const VoxelId v : voxels) {
      const bool below = is_built_beside(v, s, Direction::minus_z);
      const bool above = is_built_beside(v, s, Direction::plus_z);
      if (below && above) sandwiched.push_back(configuration_.cell(v));
      if ((below || above) && seed == kNoVoxel) seed = v;
      if (braced == kNoVoxel && (below || above) &&
          is_braced(v, below ? Direction::minus_z : Direction::plus_z))
        braced = v;
    }
    if (braced != kNoVoxel) seed = braced;
    if (!sandwiched.empty()) {
      throw UnbuildableConfiguration(
          "no valid order: voxels would have to go between two built cells along z", sandwiched);
    }
    if (seed == kNoVoxel) {
      throw UnbuildableConfiguration("no valid order: a layer is not attached to anything built",
                                     {configuration_.cell(voxels.front())});
    }
    return seed;
  }

  // Bit a of outward_[v] (a = 0 for x, 1 for y) is set when the edge to v's +a neighbour points
  // away from v.
  static constexpr std::uint8_t bit(Axis a) { return static_cast<std::uint8_t>(1u << index(a)); }

  void orient_by_bfs(VoxelId seed) {
    queue_.clear();
    queue_.push_back(seed);
    distance_[seed] = 0;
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
  std::vector<std::uint32_t> distance_;
  std::vector<std::uint8_t> outward_;
  std::vector<std::uint8_t> pending_in_;
  std::vector<SliceId> built_before_;
  std::vector<VoxelId> queue_;
  std::vector<VoxelId> stack_;
};

}  // namespace

void order_node_voxels(const Configuration& configuration, const SliceGraph& slices,
                       DependencyGraph& graph) {
  SliceOrderer orderer(configuration, slices);
  for (NodeId v = 0; v < boost::num_vertices(graph); ++v) {
    DependencyNode& node = graph[v];
    node.voxels.clear();
    for (const SliceId s : node.slices) orderer.order(s, node.voxels);
  }
}

}  // namespace voxplan::graphs
