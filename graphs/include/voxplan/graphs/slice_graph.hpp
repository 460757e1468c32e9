// The slice graph of a configuration (paper §III.A, after Sung et al. [21]).
#pragma once

#include <boost/graph/adjacency_list.hpp>
#include <cstdint>
#include <vector>

#include "voxplan/geometry/configuration.hpp"

namespace voxplan::graphs {

/// One node of the slice graph: a 4-connected component of one z-layer.
struct SliceNode {
  std::int32_t z = 0;
  /// The component's voxels, sorted by (y, x).
  std::vector<geometry::VoxelId> voxels;
};

/// Directed graph of slices. An edge (u, v) means u must be complete before v is started.
using SliceDigraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, SliceNode>;
using SliceId = std::uint32_t;

/// The slice graph together with the voxel -> slice map.
struct SliceGraph {
  SliceDigraph graph;
  /// slice_of[v] is the slice containing voxel v.
  std::vector<SliceId> slice_of;
};

/// Builds the slice graph: one node per 4-connected component of each z-layer, and an edge (u, v)
/// iff some voxel of v lies directly above a voxel of u (§III.A, Fig. 3). No parallel edges.
///
/// Node ids follow the cells in (z, y, x) order of each component's lowest voxel, so the graph does
/// not depend on the order the voxels were listed in.
/// Method: one pass in (z, y, x) order with a union-find over the -x and -y links.
/// Complexity: O(n α(n)) for n voxels, plus O(n log n) to sort the voxels into (z, y, x) order
/// (skipped when they are given in that order).
SliceGraph build_slice_graph(const geometry::Configuration& configuration);

}  // namespace voxplan::graphs
