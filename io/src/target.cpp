#include "voxplan/io/target.hpp"

#include <filesystem>

#include "voxplan/io/scenario_json.hpp"
#include "voxplan/io/voxel_formats.hpp"

namespace voxplan::io {

planning::Scenario read_target(const std::string& path) {
  if (!voxel_format_for(path)) return read_scenario(path);
  std::vector<geometry::Cell> cells = read_voxel_file(path);
  try {
    return planning::scenario_from_grid_cells(std::filesystem::path(path).stem().string(),
                                              std::move(cells));
  } catch (const std::invalid_argument& e) {  // InvalidConfiguration, InvalidScenario
    throw FormatError(path, e.what());
  }
}

}  // namespace voxplan::io
