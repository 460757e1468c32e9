#include "voxplan/graphs/slice_graph.hpp"

#include <algorithm>
#include <numeric>

namespace voxplan::graphs {

using geometry::Direction;
using geometry::kLayerDirections;
using geometry::kNoVoxel;

SliceGraph build_slice_graph(const Configuration& configuration) {
  const std::size_t n = configuration.size();
  constexpr SliceId kUnassigned = 0xFFFFFFFFu;
  SliceGraph result;
  result.slice_of.assign(n, kUnassigned);

  // The voxels in (z, y, x) order: pack() preserves that order numerically. Inputs that are already
  // sorted (as generated files usually are) skip the sort.
  std::vector<VoxelId> sorted(n);
  const auto cells = configuration.cells();
  if (std::is_sorted(cells.begin(), cells.end())) {
    std::iota(sorted.begin(), sorted.end(), VoxelId{0});
  } else {
    std::vector<std::pair<std::uint64_t, VoxelId>> keyed(n);
    for (VoxelId v = 0; v < n; ++v) keyed[v] = {geometry::pack(cells[v]), v};
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < n; ++i) sorted[i] = keyed[i].second;
  }

  // Components per layer: a flood fill over the in-layer neighbours from each unassigned voxel.
  for (const VoxelId start : sorted) {
    if (result.slice_of[start] != kUnassigned) continue;
    const auto id = static_cast<SliceId>(boost::add_vertex(result.graph));
    SliceNode& node = result.graph[id];
    node.z = configuration.cell(start).z;
    result.slice_of[start] = id;
    node.voxels.push_back(start);
    for (std::size_t head = 0; head < node.voxels.size(); ++head) {
      const VoxelId v = node.voxels[head];
      for (Direction d : kLayerDirections) {
        const VoxelId w = configuration.neighbour(v, d);
        if (w != kNoVoxel && result.slice_of[w] == kUnassigned) {
          result.slice_of[w] = id;
          node.voxels.push_back(w);
        }
      }
    }
  }

  // Keep each slice's voxels in (y, x) order: the order the repair of §III.B visits violators in.
  for (SliceId s = 0; s < boost::num_vertices(result.graph); ++s) result.graph[s].voxels.clear();
  for (const VoxelId v : sorted) result.graph[result.slice_of[v]].voxels.push_back(v);

  // Edges upwards, deduplicated with a per-target stamp of the last source that added it.
  const std::size_t slice_count = boost::num_vertices(result.graph);
  std::vector<SliceId> last_source(slice_count, kUnassigned);
  for (SliceId u = 0; u < slice_count; ++u) {
    for (const VoxelId v : result.graph[u].voxels) {
      const VoxelId above = configuration.neighbour(v, Direction::plus_z);
      if (above == kNoVoxel) continue;
      const SliceId w = result.slice_of[above];
      if (last_source[w] == u) continue;
      last_source[w] = u;
      boost::add_edge(u, w, result.graph);
    }
  }
  return result;
}

}  // namespace voxplan::graphs
