// Shared fixtures of the graphs tests.
#pragma once

#include <algorithm>

#include "support/configurations.hpp"
#include "voxplan/graphs/build_order.hpp"

namespace voxplan::graphs::test {

using geometry::Cell;
using geometry::Configuration;
using geometry::VoxelId;

/// Like the paper's Fig. 3 (examples/fig3_hanging_layers.json): a post carries a beam at z = 4; a
/// layer hangs under the beam at z = 3, and a cell under its end at z = 2.
inline std::vector<Cell> fig3_cells() {
  std::vector<Cell> cells;
  for (int z = 1; z <= 4; ++z) cells.push_back({0, 0, z});
  for (int x = 1; x <= 5; ++x) cells.push_back({x, 0, 4});
  for (int x = 3; x <= 5; ++x) cells.push_back({x, 0, 3});
  cells.push_back({5, 0, 2});
  return cells;
}

/// The slice containing `c`.
inline SliceId slice_at(const Configuration& configuration, const SliceGraph& slices,
                        const Cell& c) {
  return slices.slice_of[configuration.find(c)];
}

inline bool has_edge(const SliceDigraph& g, SliceId u, SliceId v) {
  return boost::edge(u, v, g).second;
}

/// Asserts through the independent verifiers: the total order, every interleaving, and samples.
inline void expect_valid_build(const Configuration& configuration, const BuildOrder& build) {
  std::vector<Cell> sequence;
  for (const VoxelId v : build.order) sequence.push_back(configuration.cell(v));
  const OrderVerdict full = verify_order(configuration, sequence);
  EXPECT_TRUE(full) << full.message;
  const auto nodes = node_schedules(configuration, build.graph);
  const OrderVerdict all = verify_all_interleavings(configuration, nodes);
  EXPECT_TRUE(all) << all.message;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const OrderVerdict one = verify_order(configuration, random_interleaving(nodes, seed));
    EXPECT_TRUE(one) << one.message;
  }
}

/// Position of each cell in the build order.
inline std::size_t position_of(const Configuration& configuration, const BuildOrder& build,
                               const Cell& c) {
  const auto it = std::find(build.order.begin(), build.order.end(), configuration.find(c));
  return static_cast<std::size_t>(it - build.order.begin());
}

}  // namespace voxplan::graphs::test
