// Computes a build order with the library and prints it, node by node.
//   print_order [SCENARIO]   (default: the paper's 6x6x6 block)
#include <iostream>

#include "voxplan/graphs/build_order.hpp"
#include "voxplan/io/format_error.hpp"
#include "voxplan/io/scenario_json.hpp"

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : VOXPLAN_EXAMPLES_DIR "/block_6x6x6.json";
  try {
    const voxplan::planning::Scenario scenario = voxplan::io::read_scenario(path);
    const voxplan::graphs::BuildOrder build = voxplan::graphs::compute_build_order(scenario.target);
    for (voxplan::graphs::NodeId v = 0; v < boost::num_vertices(build.graph); ++v) {
      const auto& node = build.graph[v];
      std::cout << "node " << v << " (" << node.voxels.size() << " voxels, workload "
                << node.workload << ", after";
      for (auto [e, end] = boost::in_edges(v, build.graph); e != end; ++e) {
        std::cout << " " << boost::source(*e, build.graph);
      }
      std::cout << "):";
      for (const auto voxel : node.voxels)
        std::cout << " " << voxplan::geometry::to_string(scenario.target.cell(voxel));
      std::cout << "\n";
    }
    std::cout << build.order.size() << " placements in one valid order\n";
    return 0;
  } catch (const std::exception& e) {  // FormatError, UnbuildableConfiguration
    std::cerr << "print_order: " << e.what() << "\n";
    return 2;
  }
}
