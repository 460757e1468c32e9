#include "voxplan/planning/construction/orders.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <utility>

#include "../detail/names.hpp"

namespace voxplan::planning {

using geometry::Cell;
using geometry::Direction;

namespace {

constexpr std::array<std::pair<OrderKind, std::string_view>, 2> kOrderNames{
    {{OrderKind::paper, "paper"}, {OrderKind::sorted, "sorted"}}};
constexpr std::array<std::pair<ClaimRule, std::string_view>, 2> kClaimNames{
    {{ClaimRule::ready, "ready"}, {ClaimRule::in_order, "in-order"}}};

}  // namespace

std::string_view to_string(OrderKind kind) { return detail::name_in(kOrderNames, kind); }
std::optional<OrderKind> order_kind_named(std::string_view name) {
  return detail::value_in(kOrderNames, name);
}
std::string_view to_string(ClaimRule rule) { return detail::name_in(kClaimNames, rule); }
std::optional<ClaimRule> claim_rule_named(std::string_view name) {
  return detail::value_in(kClaimNames, name);
}

namespace {

bool before_in_sorted_order(const Cell& a, const Cell& b) {
  return std::tie(a.z, a.y, a.x) < std::tie(b.z, b.y, b.x);
}

// The face-neighbours of `c` that come before it in (z, y, x) order: below, -y and -x.
constexpr std::array<Direction, 3> kEarlier{Direction::minus_z, Direction::minus_y,
                                            Direction::minus_x};

}  // namespace

std::vector<Cell> sorted_build_order(const geometry::Configuration& target) {
  std::vector<Cell> order(target.cells().begin(), target.cells().end());
  std::sort(order.begin(), order.end(), before_in_sorted_order);
  for (const Cell& c : order) {
    if (c.z == 1) continue;
    const bool attached = std::any_of(kEarlier.begin(), kEarlier.end(), [&](Direction d) {
      return target.contains(geometry::neighbour(c, d));
    });
    if (!attached) {
      throw SortedOrderCannotBuild(
          "the sorted (z, y, x) order cannot build this configuration: voxel " +
              geometry::to_string(c) +
              " has no face-neighbour before it to attach to (an overhang); use the paper's order",
          c);
    }
  }
  return order;
}

}  // namespace voxplan::planning
