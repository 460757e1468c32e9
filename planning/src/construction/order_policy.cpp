#include "order_policy.hpp"

#include <algorithm>
#include <array>

namespace voxplan::planning::detail {

namespace {

using geometry::Direction;
using geometry::VoxelId;

/// The lexicographic baseline (§IV): the (z, y, x) order; a voxel is ready once its earlier
/// face-neighbours (-z, -y, -x) are placed.
class SortedOrder final : public OrderPolicy {
 public:
  SortedOrder(const geometry::Configuration& target, const std::vector<char>& placed)
      : OrderPolicy(placed), target_(target) {
    for (const geometry::Cell& c : sorted_build_order(target)) order_.push_back(target.find(c));
    position_.resize(order_.size());
    for (std::size_t i = 0; i < order_.size(); ++i) position_[order_[i]] = i;
  }
  std::optional<ClaimList> claimable(std::size_t) override {
    return ClaimList{order_, &first_unclaimed_, ready_positions(0)};
  }
  void earlier_neighbours(VoxelId v, std::vector<VoxelId>& out) const override {
    for (const Direction d : {Direction::minus_z, Direction::minus_y, Direction::minus_x}) {
      const VoxelId u = target_.find(geometry::neighbour(target_.cell(v), d));
      if (u != geometry::kNoVoxel) out.push_back(u);
    }
  }

 protected:
  void did_unclaim(VoxelId v) override {
    first_unclaimed_ = std::min(first_unclaimed_, position_[v]);
  }
  std::vector<std::span<const VoxelId>> lists() const override { return {order_}; }

 private:
  const geometry::Configuration& target_;
  std::vector<VoxelId> order_;
  std::vector<std::size_t> position_;  // by VoxelId: its index in order_
  std::size_t first_unclaimed_ = 0;
};

/// The paper's order (§III.C): a team stays on its node of G_C while it has unclaimed voxels, then
/// takes the node choose_node_for_team gives it; in a node, a voxel is ready once its
/// face-neighbours earlier in the node's order are placed (neighbours in other nodes are in
/// complete predecessors or in successors not yet started). Every placement sequence that respects
/// this is valid — docs/algorithms.md, "Teams sharing a node".
class PaperOrder final : public OrderPolicy {
 public:
  PaperOrder(const geometry::Configuration& target, std::size_t teams,
             const std::vector<char>& placed, graphs::SliceSeed seed)
      : OrderPolicy(placed),
        target_(target),
        order_(graphs::compute_build_order(target, {.seed = seed})),
        node_of_team_(teams) {
    const auto nodes = boost::num_vertices(order_.graph);
    progress_.resize(nodes);
    first_unclaimed_in_node_.assign(nodes, 0);
    placed_in_node_.assign(nodes, 0);
    rank_in_node_.assign(target.size(), 0);
    node_of_voxel_.assign(target.size(), 0);
    for (graphs::NodeId v = 0; v < nodes; ++v) {
      const auto& voxels = order_.graph[v].voxels;
      progress_[v].unclaimed = voxels.size();
      for (std::size_t i = 0; i < voxels.size(); ++i) {
        node_of_voxel_[voxels[i]] = v;
        rank_in_node_[voxels[i]] = i;
      }
    }
  }

  std::optional<ClaimList> claimable(std::size_t team) override {
    std::optional<graphs::NodeId>& node = node_of_team_[team];
    if (node && progress_[*node].unclaimed == 0) {
      --progress_[*node].teams;
      node.reset();
    }
    if (!node) {
      node = choose_node_for_team(order_.graph, progress_);
      if (!node) return std::nullopt;
      ++progress_[*node].teams;
    }
    return ClaimList{order_.graph[*node].voxels, &first_unclaimed_in_node_[*node],
                     ready_positions(*node)};
  }

  void earlier_neighbours(VoxelId v, std::vector<VoxelId>& out) const override {
    const graphs::NodeId node = node_of_voxel_[v];
    for (const Direction d : geometry::kDirections) {
      const VoxelId u = target_.find(geometry::neighbour(target_.cell(v), d));
      if (u != geometry::kNoVoxel && node_of_voxel_[u] == node &&
          rank_in_node_[u] < rank_in_node_[v])
        out.push_back(u);
    }
  }

  void claimed(std::size_t team) override { --progress_[*node_of_team_[team]].unclaimed; }
  std::vector<ClaimList> other_lists(std::size_t team) override {
    others_.clear();
    std::vector<ClaimList> lists;
    for (graphs::NodeId v = 0; v < progress_.size(); ++v) {
      if (progress_[v].unclaimed == 0 || progress_[v].complete || node_of_team_[team] == v)
        continue;
      bool ready = true;
      for (auto [e, end] = boost::in_edges(v, order_.graph); e != end && ready; ++e)
        ready = progress_[boost::source(*e, order_.graph)].complete;
      if (!ready) continue;
      others_.push_back(v);
      lists.push_back({order_.graph[v].voxels, &first_unclaimed_in_node_[v], ready_positions(v)});
    }
    return lists;
  }
  void move_to(std::size_t team, std::size_t index) override {
    retire(team);
    node_of_team_[team] = others_[index];
    ++progress_[others_[index]].teams;
  }
  void retire(std::size_t team) override {
    if (std::optional<graphs::NodeId>& node = node_of_team_[team]) {
      --progress_[*node].teams;
      node.reset();
    }
  }
  const graphs::BuildOrder* build_order() const override { return &order_; }

 protected:
  void did_unclaim(VoxelId v) override {
    const graphs::NodeId node = node_of_voxel_[v];
    ++progress_[node].unclaimed;
    first_unclaimed_in_node_[node] = std::min(first_unclaimed_in_node_[node], rank_in_node_[v]);
  }
  void did_place(VoxelId v) override {
    const graphs::NodeId node = node_of_voxel_[v];
    if (++placed_in_node_[node] == order_.graph[node].voxels.size())
      progress_[node].complete = true;
  }
  // The nodes' lists, by NodeId.
  std::vector<std::span<const VoxelId>> lists() const override {
    std::vector<std::span<const VoxelId>> all;
    for (graphs::NodeId v = 0; v < progress_.size(); ++v) all.emplace_back(order_.graph[v].voxels);
    return all;
  }

 private:
  const geometry::Configuration& target_;
  graphs::BuildOrder order_;
  std::vector<NodeProgress> progress_;
  std::vector<std::optional<graphs::NodeId>> node_of_team_;
  std::vector<std::size_t> first_unclaimed_in_node_, placed_in_node_, rank_in_node_;
  std::vector<graphs::NodeId> node_of_voxel_;
  std::vector<graphs::NodeId> others_;  // the nodes of the last other_lists()
};

}  // namespace

void OrderPolicy::count_earlier_neighbours(std::size_t voxels) {
  unplaced_earlier_.assign(voxels, 0);
  later_begin_.assign(voxels + 1, 0);
  std::vector<VoxelId> earlier;
  for (VoxelId v = 0; v < voxels; ++v) {
    earlier.clear();
    earlier_neighbours(v, earlier);
    for (const VoxelId u : earlier) {
      if (!placed_[u]) ++unplaced_earlier_[v];
      ++later_begin_[u + 1];
    }
  }
  for (std::size_t v = 0; v < voxels; ++v) later_begin_[v + 1] += later_begin_[v];
  later_.resize(later_begin_[voxels]);
  std::vector<std::size_t> fill(later_begin_.begin(), later_begin_.end() - 1);
  for (VoxelId v = 0; v < voxels; ++v) {
    earlier.clear();
    earlier_neighbours(v, earlier);
    for (const VoxelId u : earlier) later_[fill[u]++] = v;
  }
  const auto all = lists();
  list_of_.assign(voxels, 0);
  position_in_list_.assign(voxels, 0);
  ready_.clear();
  for (std::size_t l = 0; l < all.size(); ++l) {
    ready_.emplace_back(all[l].size());
    for (std::size_t i = 0; i < all[l].size(); ++i) {
      list_of_[all[l][i]] = static_cast<std::uint32_t>(l);
      position_in_list_[all[l][i]] = i;
    }
  }
  for (VoxelId v = 0; v < voxels; ++v)
    if (!placed_[v]) offer_if_ready(v);
}

void OrderPolicy::offer_if_ready(VoxelId voxel) {
  if (is_ready(voxel)) ready_[list_of_[voxel]].insert(position_in_list_[voxel]);
}

void OrderPolicy::placed(VoxelId voxel) {
  for (std::size_t i = later_begin_[voxel]; i < later_begin_[voxel + 1]; ++i)
    if (--unplaced_earlier_[later_[i]] == 0) offer_if_ready(later_[i]);
  did_place(voxel);
}

void OrderPolicy::unclaimed(VoxelId voxel) {
  offer_if_ready(voxel);
  did_unclaim(voxel);
}

std::unique_ptr<OrderPolicy> make_order_policy(OrderKind kind,
                                               const geometry::Configuration& target,
                                               std::size_t teams, const std::vector<char>& placed,
                                               graphs::SliceSeed seed) {
  std::unique_ptr<OrderPolicy> order;
  if (kind == OrderKind::sorted) {
    order = std::make_unique<SortedOrder>(target, placed);
  } else {
    order = std::make_unique<PaperOrder>(target, teams, placed, seed);
  }
  order->count_earlier_neighbours(target.size());
  return order;
}

}  // namespace voxplan::planning::detail
