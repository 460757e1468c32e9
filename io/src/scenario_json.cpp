#include "voxplan/io/scenario_json.hpp"

#include <filesystem>

#include "json_cells.hpp"

namespace voxplan::io {

using detail::Json;

namespace {

planning::BaseCell base_cell(const Json& j, const std::string& path, const std::string& source) {
  const auto [x, y] = detail::coordinates<2>(j, path, source);
  return {x, y};
}

}  // namespace

planning::Scenario parse_scenario(const std::string& text, const std::string& source) {
  const detail::CellDocument document = detail::parse_cell_document(text, source, {"voxels"});
  const Json& doc = document.dom;
  if (!doc.is_object()) throw FormatError(source, "a scenario must be a JSON object");

  std::string name = std::filesystem::path(source).stem().string();
  if (const auto it = doc.find("name"); it != doc.end()) {
    if (!it->is_string()) throw FormatError(source, "\"name\" is not a string");
    name = it->get<std::string>();
  }

  std::vector<geometry::Cell> cells = detail::cell_list(
      document, detail::member(doc, "voxels", "the scenario", source), "\"voxels\"", source);
  if (cells.empty())
    throw FormatError(source, "the configuration is empty (\"voxels\" has no entries)");

  std::optional<planning::BaseRectangle> base;
  if (const auto it = doc.find("base"); it != doc.end()) {
    base = planning::BaseRectangle{
        base_cell(detail::member(*it, "min", "\"base\"", source), "base.min", source),
        base_cell(detail::member(*it, "max", "\"base\"", source), "base.max", source)};
  }
  std::optional<planning::BaseCell> depot;
  if (const auto it = doc.find("depot"); it != doc.end()) depot = base_cell(*it, "depot", source);
  std::vector<planning::BaseCell> endpoints;
  if (const auto it = doc.find("endpoints"); it != doc.end()) {
    detail::array(*it, "\"endpoints\"", source);
    for (std::size_t i = 0; i < it->size(); ++i) {
      endpoints.push_back(base_cell((*it)[i], "endpoints[" + std::to_string(i) + "]", source));
    }
  }

  try {
    return planning::make_scenario(std::move(name), geometry::Configuration(std::move(cells)), base,
                                   depot, std::move(endpoints));
  } catch (const std::invalid_argument& e) {  // InvalidConfiguration, InvalidScenario
    throw FormatError(source, e.what());
  }
}

planning::Scenario read_scenario(const std::string& path) {
  return parse_scenario(read_text_file(path), path);
}

}  // namespace voxplan::io
