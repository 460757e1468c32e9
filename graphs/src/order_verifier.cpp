#include "voxplan/graphs/order_verifier.hpp"

#include <random>
#include <unordered_map>
#include <unordered_set>

namespace voxplan::graphs {

using geometry::Axis;
using geometry::Direction;
using geometry::to_string;

namespace {

struct CellHash {
  std::size_t operator()(const Cell& c) const noexcept {
    std::uint64_t h = static_cast<std::uint32_t>(c.x);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(c.y);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(c.z);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
using CellSet = std::unordered_set<Cell, CellHash>;

OrderVerdict fault_at(OrderFault fault, std::size_t step, const Cell& cell, const std::string& what) {
  return {fault, step, cell, "step " + std::to_string(step) + ": " + to_string(cell) + " " + what};
}

const char* axis_name(Axis a) { return a == Axis::x ? "x" : a == Axis::y ? "y" : "z"; }

}  // namespace

std::string to_string(OrderFault fault) {
  switch (fault) {
    case OrderFault::none: return "none";
    case OrderFault::not_in_target: return "not_in_target";
    case OrderFault::placed_twice: return "placed_twice";
    case OrderFault::missing: return "missing";
    case OrderFault::not_attached: return "not_attached";
    case OrderFault::tight_gap: return "tight_gap";
    case OrderFault::bad_predecessor: return "bad_predecessor";
    case OrderFault::cyclic: return "cyclic";
  }
  return "unknown";
}

OrderVerdict verify_order(const geometry::Configuration& target, std::span<const Cell> sequence) {
  const CellSet wanted(target.cells().begin(), target.cells().end());
  CellSet placed;
  placed.reserve(sequence.size());
  auto occupied = [&](const Cell& c) { return c.z == 0 || placed.count(c) != 0; };
  for (std::size_t step = 0; step < sequence.size(); ++step) {
    const Cell& c = sequence[step];
    if (wanted.count(c) == 0) return fault_at(OrderFault::not_in_target, step, c, "is not in the target");
    if (placed.count(c) != 0) return fault_at(OrderFault::placed_twice, step, c, "is placed twice");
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
    placed.insert(c);
  }
  if (placed.size() != wanted.size()) {
    for (const Cell& c : target.cells()) {
      if (placed.count(c) == 0) {
        return fault_at(OrderFault::missing, sequence.size(), c, "is never placed");
      }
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
        return {OrderFault::bad_predecessor, 0, {},
                "node " + std::to_string(v) + " lists predecessor " + std::to_string(p) +
                    ", which is not another node"};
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
  if (sorted != count) return {OrderFault::cyclic, 0, {}, "the node dependencies contain a cycle"};

  std::unordered_map<Cell, std::pair<std::size_t, std::size_t>, CellHash> where;  // node, position
  std::vector<Cell> concatenated;
  for (std::size_t v = 0; v < count; ++v) {
    for (std::size_t i = 0; i < nodes[v].voxels.size(); ++i) {
      where.emplace(nodes[v].voxels[i], std::make_pair(v, i));
      concatenated.push_back(nodes[v].voxels[i]);
    }
  }
  // Partition: reuse the sequence checks for membership and duplicates only.
  {
    const CellSet wanted(target.cells().begin(), target.cells().end());
    CellSet seen;
    for (std::size_t k = 0; k < concatenated.size(); ++k) {
      const Cell& c = concatenated[k];
      if (wanted.count(c) == 0) return fault_at(OrderFault::not_in_target, k, c, "is not in the target");
      if (!seen.insert(c).second) return fault_at(OrderFault::placed_twice, k, c, "is in two nodes");
    }
    for (const Cell& c : target.cells()) {
      if (seen.count(c) == 0) return fault_at(OrderFault::missing, concatenated.size(), c, "is in no node");
    }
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
        const auto it = where.find(n);
        if (it == where.end()) return Occupancy::never;
        const auto [w, position] = it->second;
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
