#include "voxplan/graphs/order_verifier.hpp"

#include <algorithm>
#include <random>
#include <unordered_map>

namespace voxplan::graphs {

using geometry::Cell;
using geometry::CellBox;

using geometry::Axis;
using geometry::Direction;
using geometry::to_string;

namespace {

// Cell -> 32-bit value table of the verifier: a flat array over the target's bounding box (grown by
// one cell) when that is compact, a std::unordered_map otherwise. Deliberately its own code, not
// the engine's cell index, so that a fault there cannot hide a fault of the engine.
class CellTable {
 public:
  static constexpr std::uint32_t kAbsent = 0xFFFFFFFFu;

  explicit CellTable(std::span<const Cell> cells) {
    if (cells.empty()) return;
    Cell lo = cells.front(), hi = cells.front();
    for (const Cell& c : cells) {
      lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
      hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
    }
    box_ = CellBox(lo - Cell{1, 1, 1}, hi + Cell{1, 1, 1});
    const std::size_t volume = box_.size();
    if (volume <= 8 * cells.size() + 4096) {
      dense_.assign(volume, kAbsent);
    } else {
      sparse_.reserve(cells.size());
    }
  }

  std::uint32_t get(const Cell& c) const {
    if (!dense_.empty()) return box_.contains(c) ? dense_[box_.index(c)] : kAbsent;
    const auto it = sparse_.find(key(c));
    return it == sparse_.end() ? kAbsent : it->second;
  }
  void set(const Cell& c, std::uint32_t value) {
    if (!dense_.empty()) {
      dense_[box_.index(c)] = value;  // callers only set cells of the target, which lie inside
    } else {
      sparse_[key(c)] = value;
    }
  }

 private:
  static std::uint64_t key(const Cell& c) {
    // Coordinates are within +/-2^20 (the Configuration's limit), neighbours within one more.
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x) & 0x3FFFFF) << 44) ^
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y) & 0x3FFFFF) << 22) ^
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.z) & 0x3FFFFF));
  }

  CellBox box_;
  std::vector<std::uint32_t> dense_;
  std::unordered_map<std::uint64_t, std::uint32_t> sparse_;
};

OrderVerdict fault_at(OrderFault fault, std::size_t step, const Cell& cell,
                      const std::string& what) {
  return {
      {fault, "step " + std::to_string(step) + ": " + to_string(cell) + " " + what}, step, cell};
}

const char* axis_name(Axis a) { return a == Axis::x ? "x" : a == Axis::y ? "y" : "z"; }

}  // namespace

std::string to_string(OrderFault fault) {
  switch (fault) {
    case OrderFault::none:
      return "none";
    case OrderFault::not_in_target:
      return "not_in_target";
    case OrderFault::placed_twice:
      return "placed_twice";
    case OrderFault::missing:
      return "missing";
    case OrderFault::not_attached:
      return "not_attached";
    case OrderFault::tight_gap:
      return "tight_gap";
    case OrderFault::bad_predecessor:
      return "bad_predecessor";
    case OrderFault::cyclic:
      return "cyclic";
  }
  return "unknown";
}

OrderVerdict verify_order(const geometry::Configuration& target, std::span<const Cell> sequence) {
  // step_of[c]: kUnplaced for target cells not placed yet, the step for placed ones, absent
  // otherwise.
  constexpr std::uint32_t kUnplaced = CellTable::kAbsent - 1;
  CellTable step_of(target.cells());
  for (const Cell& c : target.cells()) step_of.set(c, kUnplaced);
  std::size_t placed = 0;
  for (std::size_t step = 0; step < sequence.size(); ++step) {
    const Cell& c = sequence[step];
    const std::uint32_t state = step_of.get(c);
    if (state == CellTable::kAbsent)
      return fault_at(OrderFault::not_in_target, step, c, "is not in the target");
    if (state != kUnplaced) return fault_at(OrderFault::placed_twice, step, c, "is placed twice");
    auto occupied = [&](const Cell& n) { return n.z == 0 || step_of.get(n) < kUnplaced; };
    bool attached = false;
    for (Axis a : geometry::kAxes) {
      const bool low = occupied(geometry::neighbour(c, geometry::direction(a, false)));
      const bool high = occupied(geometry::neighbour(c, geometry::direction(a, true)));
      if (low && high) {
        return fault_at(OrderFault::tight_gap, step, c,
                        std::string("goes into a unit-wide gap along ") + axis_name(a));
      }
      attached = attached || low || high;
    }
    if (!attached) return fault_at(OrderFault::not_attached, step, c, "is attached to nothing");
    step_of.set(c, static_cast<std::uint32_t>(step));
    ++placed;
  }
  if (placed != target.size()) {
    for (const Cell& c : target.cells()) {
      if (step_of.get(c) == kUnplaced)
        return fault_at(OrderFault::missing, sequence.size(), c, "is never placed");
    }
  }
  return {};
}

OrderVerdict verify_all_interleavings(const geometry::Configuration& target,
                                      std::span<const NodeSchedule> nodes) {
  const std::size_t count = nodes.size();
  // Structure: valid predecessor ids, acyclic (Kahn), and the nodes partition the target.
  std::vector<std::vector<std::size_t>> successors(count);
  std::vector<std::size_t> pending(count, 0);
  for (std::size_t v = 0; v < count; ++v) {
    for (const std::size_t p : nodes[v].predecessors) {
      if (p >= count || p == v) {
        return {
            {OrderFault::bad_predecessor, "node " + std::to_string(v) + " lists predecessor " +
                                              std::to_string(p) + ", which is not another node"},
            0,
            {}};
      }
      successors[p].push_back(v);
      ++pending[v];
    }
  }
  std::vector<std::size_t> ready;
  for (std::size_t v = 0; v < count; ++v) {
    if (pending[v] == 0) ready.push_back(v);
  }
  std::size_t sorted = 0;
  while (!ready.empty()) {
    const std::size_t v = ready.back();
    ready.pop_back();
    ++sorted;
    for (const std::size_t w : successors[v]) {
      if (--pending[w] == 0) ready.push_back(w);
    }
  }
  if (sorted != count)
    return {{OrderFault::cyclic, "the node dependencies contain a cycle"}, 0, {}};

  // slot_of[c]: index of c in the concatenation of the nodes' voxel lists.
  std::vector<std::size_t> node_at, position_at;
  std::vector<Cell> concatenated;
  for (std::size_t v = 0; v < count; ++v) {
    for (std::size_t i = 0; i < nodes[v].voxels.size(); ++i) {
      concatenated.push_back(nodes[v].voxels[i]);
      node_at.push_back(v);
      position_at.push_back(i);
    }
  }
  constexpr std::uint32_t kInNoNode = CellTable::kAbsent - 1;
  CellTable slot_of(target.cells());
  for (const Cell& c : target.cells()) slot_of.set(c, kInNoNode);
  for (std::size_t k = 0; k < concatenated.size(); ++k) {
    const Cell& c = concatenated[k];
    const std::uint32_t state = slot_of.get(c);
    if (state == CellTable::kAbsent)
      return fault_at(OrderFault::not_in_target, k, c, "is not in the target");
    if (state != kInNoNode) return fault_at(OrderFault::placed_twice, k, c, "is in two nodes");
    slot_of.set(c, static_cast<std::uint32_t>(k));
  }
  for (const Cell& c : target.cells()) {
    if (slot_of.get(c) == kInNoNode)
      return fault_at(OrderFault::missing, concatenated.size(), c, "is in no node");
  }

  // Relation of every other node to v: ancestor (surely complete), descendant (surely not started),
  // or unrelated (anything). Stamps avoid clearing per node.
  std::vector<std::size_t> ancestor_of(count, SIZE_MAX), descendant_of(count, SIZE_MAX);
  std::vector<std::size_t> stack;
  enum class Occupancy { never, maybe, always };
  std::size_t step = 0;
  for (std::size_t v = 0; v < count; ++v) {
    stack.assign(nodes[v].predecessors.begin(), nodes[v].predecessors.end());
    while (!stack.empty()) {
      const std::size_t u = stack.back();
      stack.pop_back();
      if (ancestor_of[u] == v) continue;
      ancestor_of[u] = v;
      stack.insert(stack.end(), nodes[u].predecessors.begin(), nodes[u].predecessors.end());
    }
    stack.assign(successors[v].begin(), successors[v].end());
    while (!stack.empty()) {
      const std::size_t u = stack.back();
      stack.pop_back();
      if (descendant_of[u] == v) continue;
      descendant_of[u] = v;
      stack.insert(stack.end(), successors[u].begin(), successors[u].end());
    }
    for (std::size_t i = 0; i < nodes[v].voxels.size(); ++i, ++step) {
      const Cell& c = nodes[v].voxels[i];
      auto occupancy = [&](const Cell& n) {
        if (n.z == 0) return Occupancy::always;
        const std::uint32_t slot = slot_of.get(n);
        if (slot >= kInNoNode) return Occupancy::never;
        const std::size_t w = node_at[slot], position = position_at[slot];
        if (w == v) return position < i ? Occupancy::always : Occupancy::never;
        if (ancestor_of[w] == v) return Occupancy::always;
        if (descendant_of[w] == v) return Occupancy::never;
        return Occupancy::maybe;
      };
      bool attached = false;
      for (Axis a : geometry::kAxes) {
        const Occupancy low = occupancy(geometry::neighbour(c, geometry::direction(a, false)));
        const Occupancy high = occupancy(geometry::neighbour(c, geometry::direction(a, true)));
        if (low != Occupancy::never && high != Occupancy::never) {
          return fault_at(OrderFault::tight_gap, step, c,
                          "(node " + std::to_string(v) + ") can go into a unit-wide gap along " +
                              axis_name(a) + " in some interleaving");
        }
        attached = attached || low == Occupancy::always || high == Occupancy::always;
      }
      if (!attached) {
        return fault_at(OrderFault::not_attached, step, c,
                        "(node " + std::to_string(v) + ") is not surely attached when placed");
      }
    }
  }
  return {};
}

std::vector<Cell> random_interleaving(std::span<const NodeSchedule> nodes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::size_t count = nodes.size();
  std::vector<std::vector<std::size_t>> successors(count);
  std::vector<std::size_t> pending(count, 0), next(count, 0);
  std::vector<std::size_t> available;
  for (std::size_t v = 0; v < count; ++v) {
    for (const std::size_t p : nodes[v].predecessors) {
      successors[p].push_back(v);
      ++pending[v];
    }
  }
  for (std::size_t v = 0; v < count; ++v) {
    if (pending[v] == 0) available.push_back(v);
  }
  std::vector<Cell> sequence;
  while (!available.empty()) {
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, available.size() - 1)(rng);
    const std::size_t v = available[k];
    if (next[v] < nodes[v].voxels.size()) sequence.push_back(nodes[v].voxels[next[v]++]);
    if (next[v] == nodes[v].voxels.size()) {
      available[k] = available.back();
      available.pop_back();
      for (const std::size_t w : successors[v]) {
        if (--pending[w] == 0) available.push_back(w);
      }
    }
  }
  return sequence;
}

}  // namespace voxplan::graphs
