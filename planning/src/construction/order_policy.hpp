// Order policies of the builder (not API): which voxels a free team may claim, in what order, and
// when a voxel is ready to be claimed. One class per OrderKind; a new order is a new class here and
// a case in make_order_policy (docs/robot-model.md, "Orders").
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "voxplan/graphs/build_order.hpp"
#include "voxplan/planning/construction/orders.hpp"
#include "voxplan/planning/construction/team_assignment.hpp"

namespace voxplan::planning::detail {

/// Positions in a list, as a bitset searched a word at a time: a claim looks for the next ready
/// voxel of its list among these instead of stepping over every voxel that is not (at 10^5 voxels,
/// a node of G_C is a layer of 10^4, and that step-by-step scan was a quarter of the planning
/// time).
class ListPositions {
 public:
  explicit ListPositions(std::size_t size = 0) : words_((size + 63) / 64, 0), size_(size) {}
  void insert(std::size_t i) { words_[i / 64] |= std::uint64_t{1} << (i % 64); }
  void erase(std::size_t i) { words_[i / 64] &= ~(std::uint64_t{1} << (i % 64)); }
  /// The first position >= i in the set, or size() if none. O(words skipped).
  std::size_t next(std::size_t i) const {
    if (i >= size_) return size_;
    std::size_t w = i / 64;
    std::uint64_t bits = words_[w] & (~std::uint64_t{0} << (i % 64));
    while (bits == 0) {
      if (++w == words_.size()) return size_;
      bits = words_[w];
    }
    return std::min(size_, w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
  }

 private:
  std::vector<std::uint64_t> words_;
  std::size_t size_;
};

/// A list of voxels a team may claim, in the order to try them, and where the first unclaimed one
/// is (the builder advances it past claimed voxels). `ready`: positions that hold every ready
/// voxel of the list not claimed (and maybe some claimed since, which a claim may erase).
struct ClaimList {
  std::span<const geometry::VoxelId> voxels;
  std::size_t* first_unclaimed = nullptr;
  ListPositions* ready = nullptr;
};

/// What an order decides for the builder. `placed` (by VoxelId) is the builder's record of the
/// voxels that are part of the structure; the policy reads it, never writes it.
class OrderPolicy {
 public:
  explicit OrderPolicy(const std::vector<char>& placed) : placed_(placed) {}
  virtual ~OrderPolicy() = default;
  /// The voxels team `team` may claim now, or nullopt if there are none for it.
  virtual std::optional<ClaimList> claimable(std::size_t team) = 0;
  /// Appends the face-neighbours of `voxel` the order places before it (in other nodes of G_C they
  /// are complete already, so only those of its own node count).
  virtual void earlier_neighbours(geometry::VoxelId voxel,
                                  std::vector<geometry::VoxelId>& out) const = 0;
  /// True if every earlier face-neighbour of `voxel` is placed. O(1): a count kept up to date by
  /// placed() (see count_earlier_neighbours).
  bool is_ready(geometry::VoxelId voxel) const { return unplaced_earlier_[voxel] == 0; }
  /// Counts, for every voxel of a target of `voxels` voxels, its earlier face-neighbours not placed
  /// yet, and records whose earlier neighbour each voxel is; then indexes the ready voxels of each
  /// list by position (ClaimList::ready). make_order_policy calls it once the order is built.
  /// O(voxels).
  void count_earlier_neighbours(std::size_t voxels);
  /// Team `team` claimed a voxel of its last claimable() list.
  virtual void claimed(std::size_t /*team*/) {}
  /// `voxel`, claimed before, may be claimed again (its bolt failed and it went back to the
  /// depot: docs/robot-model.md, "Faults"): it is offered again by claimable().
  void unclaimed(geometry::VoxelId voxel);
  /// Other lists team `team` could move to, for when it can serve none of its own and the build
  /// would otherwise stall (the paper's order: the other nodes of G_C whose predecessors are
  /// complete and that have unclaimed voxels); move_to(team, i) moves it to the i-th of them.
  virtual std::vector<ClaimList> other_lists(std::size_t /*team*/) { return {}; }
  virtual void move_to(std::size_t /*team*/, std::size_t /*index*/) {}
  /// Team `team` takes no more work (a robot of it stopped): it leaves its node.
  virtual void retire(std::size_t /*team*/) {}
  /// `voxel` became part of the structure: the voxels it is an earlier neighbour of have one
  /// fewer to wait for. O(its later neighbours).
  void placed(geometry::VoxelId voxel);
  /// The paper's order has G_C; others have none.
  virtual const graphs::BuildOrder* build_order() const { return nullptr; }

 protected:
  /// What the order itself does when `voxel` became part of the structure.
  virtual void did_place(geometry::VoxelId /*voxel*/) {}
  /// What the order itself does when `voxel` may be claimed again.
  virtual void did_unclaim(geometry::VoxelId voxel) = 0;
  /// The order's lists (claimable() and other_lists() hand out these, by index), each voxel in
  /// exactly one.
  virtual std::vector<std::span<const geometry::VoxelId>> lists() const = 0;
  /// The ready positions of list `list` (an index into lists()).
  ListPositions* ready_positions(std::size_t list) { return &ready_[list]; }

 private:
  const std::vector<char>& placed_;
  // By VoxelId: how many of its earlier face-neighbours are not placed; and, as offsets into
  // later_, the voxels it is an earlier neighbour of (a claim scans the list for ready voxels,
  // so asking the order for the neighbours each time cost O(n) per claim at 10^5 voxels).
  std::vector<std::uint8_t> unplaced_earlier_;
  std::vector<std::size_t> later_begin_;
  std::vector<geometry::VoxelId> later_;
  // By VoxelId: its list and its position there; by list: the positions of its ready voxels.
  std::vector<std::uint32_t> list_of_;
  std::vector<std::size_t> position_in_list_;
  std::vector<ListPositions> ready_;
  void offer_if_ready(geometry::VoxelId voxel);
};

/// The policy of `kind` for building `target` with `teams` teams; `seed` says where the paper
/// order's BFS starts in each slice (unused by the sorted order).
/// @throws SortedOrderCannotBuild (sorted) or graphs::UnbuildableConfiguration (paper).
std::unique_ptr<OrderPolicy> make_order_policy(OrderKind kind,
                                               const geometry::Configuration& target,
                                               std::size_t teams, const std::vector<char>& placed,
                                               graphs::SliceSeed seed);

}  // namespace voxplan::planning::detail
