#include "voxplan/planning/construction/team_assignment.hpp"

namespace voxplan::planning {

using graphs::DependencyGraph;
using graphs::NodeId;

namespace {
__extension__ using Wide = unsigned __int128;
}  // namespace

std::optional<NodeId> choose_node_for_team(const DependencyGraph& graph,
                                           std::span<const NodeProgress> progress) {
  std::optional<NodeId> free_node;
  for (NodeId v = 0; v < progress.size(); ++v) {
    const NodeProgress& p = progress[v];
    if (p.teams != 0 || p.unclaimed == 0 || p.complete) continue;
    bool ready = true;
    for (auto [e, end] = boost::in_edges(v, graph); e != end && ready; ++e) {
      ready = progress[boost::source(*e, graph)].complete;
    }
    if (ready && (!free_node || graph[v].workload > graph[*free_node].workload)) free_node = v;
  }
  if (free_node) return free_node;

  // Join the busiest node: compare workload_a / teams_a with workload_b / teams_b exactly, by
  // cross-multiplication in 128 bits.
  std::optional<NodeId> best;
  for (NodeId v = 0; v < progress.size(); ++v) {
    const NodeProgress& p = progress[v];
    if (p.teams == 0 || p.unclaimed == 0) continue;
    if (!best) {
      best = v;
      continue;
    }
    const auto lhs = static_cast<Wide>(graph[v].workload) * progress[*best].teams;
    const auto rhs = static_cast<Wide>(graph[*best].workload) * p.teams;
    if (lhs > rhs) best = v;
  }
  return best;
}

}  // namespace voxplan::planning
