#include "voxplan/graphs/ground_reachability.hpp"

#include <queue>
#include <tuple>

namespace voxplan::graphs {

bool make_reachable_from_ground(SliceGraph& slices, std::vector<FlippedEdge>& flipped) {
  SliceDigraph& g = slices.graph;
  const std::size_t count = boost::num_vertices(g);
  std::vector<char> reachable(count, 0);

  // Candidates: (z, -id) so that the heap top is the highest z, then the smallest id.
  using Candidate = std::pair<std::int32_t, std::int64_t>;
  std::priority_queue<Candidate> candidates;
  std::vector<SliceId> frontier;

  auto reach = [&](SliceId start) {
    reachable[start] = 1;
    frontier.push_back(start);
    while (!frontier.empty()) {
      const SliceId u = frontier.back();
      frontier.pop_back();
      for (auto [e, end] = boost::out_edges(u, g); e != end; ++e) {
        const auto w = static_cast<SliceId>(boost::target(*e, g));
        if (!reachable[w]) {
          reachable[w] = 1;
          frontier.push_back(w);
        }
      }
      for (auto [e, end] = boost::in_edges(u, g); e != end; ++e) {
        const auto p = static_cast<SliceId>(boost::source(*e, g));
        if (!reachable[p]) candidates.emplace(g[p].z, -static_cast<std::int64_t>(p));
      }
    }
  };

  for (SliceId s = 0; s < count; ++s) {
    if (g[s].z == 1 && !reachable[s]) reach(s);
  }
  std::vector<SliceId> reachable_successors;
  while (!candidates.empty()) {
    const auto v = static_cast<SliceId>(-candidates.top().second);
    candidates.pop();
    if (reachable[v]) continue;  // stale entry
    reachable_successors.clear();
    for (auto [e, end] = boost::out_edges(v, g); e != end; ++e) {
      const auto w = static_cast<SliceId>(boost::target(*e, g));
      if (reachable[w]) reachable_successors.push_back(w);
    }
    for (const SliceId u : reachable_successors) {
      boost::remove_edge(v, u, g);
      boost::add_edge(u, v, g);
      flipped.push_back({u, v});
    }
    reach(v);
  }
  for (SliceId s = 0; s < count; ++s) {
    if (!reachable[s]) return false;
  }
  return true;
}

}  // namespace voxplan::graphs
