// GraphViz DOT output of the slice graph and of G_C, through boost::write_graphviz.
#pragma once

#include <ostream>

#include "voxplan/graphs/build_order.hpp"

namespace voxplan::io {

/// Writes G_C: one DOT node per node of G_C labelled with its id, voxel count, z-range and
/// workload, filled with one colour per topological level (a 12-colour scheme, cycling); ground at
/// the bottom. O(V + E).
void write_dependency_dot(std::ostream& out, const graphs::DependencyGraph& graph);

/// Writes the slice graph as it was before flips and contraction: one DOT node per slice (id, z,
/// voxel count), every edge in its original direction; edges that the flip loop reversed are drawn
/// dashed red and labelled "flipped". O(V + E).
void write_slice_dot(std::ostream& out, const graphs::BuildOrder& build);

}  // namespace voxplan::io
