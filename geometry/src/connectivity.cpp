#include "voxplan/geometry/connectivity.hpp"

#include <algorithm>

namespace voxplan::geometry {

namespace {

// Marks every voxel reachable from `frontier` (already marked) with `label`, breadth first (which
// walks memory far more sequentially than a depth-first stack on large inputs); clears `frontier`.
// O(size of the component).
void flood(const Configuration& configuration, std::vector<VoxelId>& frontier,
           std::vector<std::uint32_t>& label_of, std::uint32_t label) {
  for (std::size_t head = 0; head < frontier.size(); ++head) {
    const VoxelId v = frontier[head];
    for (Direction d : kDirections) {
      const VoxelId w = configuration.neighbour(v, d);
      if (w != kNoVoxel && label_of[w] == 0) {
        label_of[w] = label;
        frontier.push_back(w);
      }
    }
  }
  frontier.clear();
}

}  // namespace

GroundedConnectivity analyse_grounded_connectivity(const Configuration& configuration) {
  const std::size_t n = configuration.size();
  std::vector<std::uint32_t> label_of(n,
                                      0);  // 0: unvisited, 1: grounded, k > 1: floating component
  std::vector<VoxelId> frontier;
  for (VoxelId v = 0; v < n; ++v) {
    if (configuration.cell(v).z == 1) {
      label_of[v] = 1;
      frontier.push_back(v);
    }
  }
  flood(configuration, frontier, label_of, 1);

  GroundedConnectivity result;
  std::uint32_t next_label = 2;
  for (VoxelId v = 0; v < n; ++v) {
    if (label_of[v] != 0) continue;
    label_of[v] = next_label++;
    frontier.push_back(v);
    flood(configuration, frontier, label_of, label_of[v]);
    ++result.floating_components;
  }
  for (VoxelId v = 0; v < n; ++v) {
    if (label_of[v] != 1) result.floating.push_back(v);
  }
  std::sort(result.floating.begin(), result.floating.end(),
            [&](VoxelId a, VoxelId b) { return configuration.cell(a) < configuration.cell(b); });
  return result;
}

}  // namespace voxplan::geometry
