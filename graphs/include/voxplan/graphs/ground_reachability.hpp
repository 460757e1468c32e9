// Making every slice reachable from the ground by flipping dependencies (paper §III.A, Fig. 3).
#pragma once

#include <vector>

#include "voxplan/graphs/slice_graph.hpp"

namespace voxplan::graphs {

/// An edge reversed by `make_reachable_from_ground`: it ran `to -> from` in the slice graph and now
/// runs `from -> to` (`from` became a predecessor of `to`).
struct FlippedEdge {
  SliceId from;
  SliceId to;
};

/// Turns the slice graph into the layered G_C of §III.A: ground roots are the slices at z = 1; a
/// BFS from them marks the reachable set R. While some slice is unreachable, the loop takes the
/// unreachable slice v of highest z that is a predecessor of a reachable slice, reverses every edge
/// from v into R (so v now hangs from the reachable slices above it), and resumes the BFS from v.
///
/// Tie-breaks: among candidates of equal z, the smallest slice id (ids follow (z, y, x) order).
/// Deviation from the paper's wording, on purpose: the paper flips one edge (v, u); when v has
/// several reachable successors that can close a cycle or sandwich a layer (see docs/algorithms.md
/// and the test `GroundReachability.FlippingOneEdgeOnlyWouldCloseACycle`). Flipping all of v's
/// edges into R keeps G_C acyclic and gives every slice predecessors on one side only (Lemma 1).
///
/// @pre every slice is connected to a ground root through edges in either direction (the voxels are
///      grounded); otherwise the unreachable slices are left in place and the function returns
///      false.
/// @returns true if every slice is reachable afterwards; `flipped` receives the reversed edges.
/// Complexity: O(V + E + E log V) for V slices and E edges (the BFS is resumed, never restarted;
/// candidates wait in a binary heap keyed by z).
bool make_reachable_from_ground(SliceGraph& slices, std::vector<FlippedEdge>& flipped);

}  // namespace voxplan::graphs
