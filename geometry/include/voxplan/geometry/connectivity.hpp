// Grounded connectivity: which voxels reach the base plane through face-adjacent voxels.
#pragma once

#include <cstddef>
#include <vector>

#include "voxplan/geometry/configuration.hpp"

namespace voxplan::geometry {

/// Result of `analyse_grounded_connectivity`.
struct GroundedConnectivity {
  /// Voxels with no face-connected path to the base, sorted by cell (z, y, x).
  std::vector<VoxelId> floating;
  /// Number of face-connected components the floating voxels form.
  std::size_t floating_components = 0;
  bool is_grounded() const { return floating.empty(); }
};

/// Finds the voxels that do not reach the base plane z = 0 through face-adjacent voxels. The base
/// connects everything that stands on it, so all voxels at z = 1 are grounded.
/// Method: one BFS over the neighbour table from every voxel at z = 1. Complexity: O(n).
GroundedConnectivity analyse_grounded_connectivity(const Configuration& configuration);

}  // namespace voxplan::geometry
