// The orders teams follow (paper §III.C and §IV): G_C, the paper's, and the lexicographic baseline.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "voxplan/error.hpp"
#include "voxplan/geometry/configuration.hpp"

namespace voxplan::planning {

/// Which order the teams follow.
enum class OrderKind : std::uint8_t {
  paper,  ///< G_C: a team takes a node and builds it in its order (§III.C)
  sorted  ///< the lexicographic baseline: voxels sorted by z, then y, then x (§IV)
};

/// Every order kind, for tables of names (the CLI's, a file's).
inline constexpr std::array kOrderKinds{OrderKind::paper, OrderKind::sorted};

/// "paper" or "sorted".
std::string_view to_string(OrderKind kind);

/// The kind named `name` ("paper", "sorted"), or nullopt.
std::optional<OrderKind> order_kind_named(std::string_view name);

/// When a team may claim a voxel of its order (docs/robot-model.md, "Orders").
enum class ClaimRule : std::uint8_t {
  /// The first unclaimed voxel whose earlier face-neighbours in the order are all placed (ours, the
  /// default: a team skips voxels that must wait).
  ready,
  /// Strictly in the order: the first unclaimed voxel, whose hand-off waits until its earlier
  /// face-neighbours are placed (what the paper's evaluation measured, §IV).
  in_order
};

inline constexpr std::array kClaimRules{ClaimRule::ready, ClaimRule::in_order};

/// "ready" or "in-order".
std::string_view to_string(ClaimRule rule);

/// The rule named `name`, or nullopt.
std::optional<ClaimRule> claim_rule_named(std::string_view name);

/// Thrown when the sorted order cannot build a configuration: some voxel above the first layer
/// has no face-neighbour before it in (z, y, x) order, so it could never be attached (an overhang).
class SortedOrderCannotBuild : public Error {
 public:
  SortedOrderCannotBuild(const std::string& message, geometry::Cell cell)
      : Error(message), cell_(cell) {}
  /// The first such voxel in (z, y, x) order.
  const geometry::Cell& cell() const { return cell_; }

 private:
  geometry::Cell cell_;
};

/// The voxels of `target` in (z, y, x) order (§IV).
/// @throws SortedOrderCannotBuild naming the first voxel that order could not attach. O(n log n).
std::vector<geometry::Cell> sorted_build_order(const geometry::Configuration& target);

}  // namespace voxplan::planning
