// Verifiers of build orders, independent of the algorithms that compute them.
//
// They use nothing of the build-order engine: their own hash sets of cells, their own traversal of
// the node DAG. Tests and the CLI assert through them.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "voxplan/geometry/configuration.hpp"
#include "voxplan/verdict.hpp"

namespace voxplan::graphs {

/// What is wrong with a placement sequence or a node schedule.
enum class OrderFault : std::uint8_t {
  none,
  not_in_target,    ///< a placed cell is not a voxel of the configuration
  placed_twice,     ///< a cell is placed more than once
  missing,          ///< the sequence ends before every voxel is placed
  not_attached,     ///< no face neighbour of the placed cell is occupied (base counts below z = 1)
  tight_gap,        ///< both neighbours along some axis are occupied: a unit-wide gap
  bad_predecessor,  ///< a node lists a predecessor id that does not exist
  cyclic,           ///< the node dependencies contain a cycle
};

/// "tight_gap", ...
std::string to_string(OrderFault fault);

/// The verdict of a verifier: the first fault found, or none. Converts to true when valid.
struct OrderVerdict : Verdict<OrderFault> {
  /// Index of the offending placement in the sequence (for sequence faults).
  std::size_t step = 0;
  /// The offending cell (for cell faults).
  geometry::Cell cell;
};

/// Checks a full placement sequence against the target: it is a permutation of the target's voxels;
/// each placement has an occupied face neighbour (a placed voxel, or the base below z = 1); and no
/// placement has occupied cells on both sides along any axis (no-tight-building). Reports the first
/// fault in sequence order.
/// Complexity: expected O(n).
OrderVerdict verify_order(const geometry::Configuration& target,
                          std::span<const geometry::Cell> sequence);

/// A node of a dependency DAG as the verifier sees it: its voxels in build order and the indices of
/// the nodes that must be complete before it starts.
struct NodeSchedule {
  std::vector<geometry::Cell> voxels;
  std::vector<std::size_t> predecessors;
};

/// Checks every sequence a DAG of nodes allows at once: each node built in its own order, started
/// only when all its predecessors are complete, any number of nodes in progress, interleaved
/// arbitrarily. The nodes must partition the target and form a DAG. A placement of node v is safe
/// in every interleaving iff some neighbour is surely occupied (base, an ancestor's voxel, or an
/// earlier voxel of v) and along no axis are both neighbours possibly occupied (also voxels of
/// nodes that are neither ancestors nor descendants of v, which some interleaving places first).
/// Complexity: O(n + V·(V + E)) for V nodes and E dependencies (one ancestor/descendant search per
/// node).
OrderVerdict verify_all_interleavings(const geometry::Configuration& target,
                                      std::span<const NodeSchedule> nodes);

/// One random sequence the DAG allows: at each step a uniformly random node among those started or
/// startable (all predecessors complete) and unfinished places its next voxel. Deterministic for a
/// given seed. @pre `nodes` form a DAG (see verify_all_interleavings). Complexity: O(n·V) worst
/// case.
std::vector<geometry::Cell> random_interleaving(std::span<const NodeSchedule> nodes,
                                                std::uint64_t seed);

}  // namespace voxplan::graphs
