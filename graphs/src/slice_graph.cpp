#include "voxplan/graphs/slice_graph.hpp"

#include <algorithm>
#include <numeric>

namespace voxplan::graphs {

using geometry::Configuration;
using geometry::VoxelId;

using geometry::Direction;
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

  // Components per layer in one sequential pass: in (z, y, x) order the -x and -y neighbours of a
  // voxel come before it, so a union-find over those two links finds the 4-connected components.
  // The representative of each set is its earliest voxel in that order (union keeps the smaller
  // position), which fixes the slice ids and keeps each slice's voxels sorted by (y, x).
  std::vector<std::uint32_t> position(n), parent(n);
  for (std::uint32_t i = 0; i < n; ++i) position[sorted[i]] = i;
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    parent[i] = i;
    for (const Direction d : {Direction::minus_x, Direction::minus_y}) {
      const VoxelId w = configuration.neighbour(sorted[i], d);
      if (w == kNoVoxel) continue;
      const std::uint32_t a = find(position[w]), b = find(i);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<SliceId> slice_of_root(n, kUnassigned);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t root = find(i);
    if (slice_of_root[root] == kUnassigned) {
      slice_of_root[root] = static_cast<SliceId>(boost::add_vertex(result.graph));
      result.graph[slice_of_root[root]].z = configuration.cell(sorted[i]).z;
    }
    const SliceId id = slice_of_root[root];
    result.slice_of[sorted[i]] = id;
    result.graph[id].voxels.push_back(sorted[i]);
  }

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
