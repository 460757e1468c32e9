#include "voxplan/io/scenario_json.hpp"

#include <algorithm>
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
  // "depots": a list of base cells; "depot": one (the paper's single depot). Not both.
  std::vector<planning::BaseCell> depots;
  if (const auto it = doc.find("depot"); it != doc.end())
    depots.push_back(base_cell(*it, "depot", source));
  if (const auto it = doc.find("depots"); it != doc.end()) {
    if (!depots.empty()) throw FormatError(source, "give \"depot\" or \"depots\", not both");
    detail::array(*it, "\"depots\"", source);
    if (it->empty()) throw FormatError(source, "\"depots\" is empty");
    for (std::size_t i = 0; i < it->size(); ++i)
      depots.push_back(base_cell((*it)[i], "depots[" + std::to_string(i) + "]", source));
  }
  std::vector<planning::BaseCell> endpoints;
  if (const auto it = doc.find("endpoints"); it != doc.end()) {
    detail::array(*it, "\"endpoints\"", source);
    for (std::size_t i = 0; i < it->size(); ++i) {
      endpoints.push_back(base_cell((*it)[i], "endpoints[" + std::to_string(i) + "]", source));
    }
  }

  std::optional<planning::GridMapping> grid;
  if (const auto it = doc.find("grid"); it != doc.end()) {
    planning::GridMapping mapping;
    const auto [dx, dy, dz] = detail::coordinates<3>(
        detail::member(*it, "offset", "\"grid\"", source), "grid.offset", source);
    mapping.offset = {dx, dy, dz};
    const Json& pitch = detail::member(*it, "pitch", "\"grid\"", source);
    if (!pitch.is_number() || !(pitch.get<double>() > 0))
      throw FormatError(source, "grid.pitch is not a positive number");
    mapping.pitch = pitch.get<double>();
    const Json& origin = detail::member(*it, "origin", "\"grid\"", source);
    if (!origin.is_array() || origin.size() != 3 ||
        !std::all_of(origin.begin(), origin.end(), [](const Json& v) { return v.is_number(); })) {
      throw FormatError(source, "grid.origin is not an array of 3 numbers");
    }
    for (std::size_t i = 0; i < 3; ++i) mapping.origin[i] = origin[i].get<double>();
    if (const auto up = it->find("up"); up != it->end()) {
      if (!up->is_string() || (*up != "y" && *up != "z"))
        throw FormatError(source, "grid.up is neither \"y\" nor \"z\"");
      mapping.y_up = *up == "y";
    }
    grid = mapping;
  }

  try {
    planning::Scenario scenario =
        planning::make_scenario(std::move(name), geometry::Configuration(std::move(cells)), base,
                                std::move(depots), std::move(endpoints));
    scenario.grid = grid;
    return scenario;
  } catch (const Error& e) {  // InvalidConfiguration, InvalidScenario
    throw FormatError(source, e.what());
  }
}

planning::Scenario read_scenario(const std::string& path) {
  return parse_scenario(read_text_file(path), path);
}

void write_scenario_json(std::ostream& out, const planning::Scenario& scenario) {
  Json doc;
  doc["name"] = scenario.name;
  Json voxels = Json::array();
  for (const geometry::Cell& c : scenario.target.cells()) voxels.push_back({c.x, c.y, c.z});
  doc["voxels"] = std::move(voxels);
  doc["base"] = {{"min", {scenario.base.min.x, scenario.base.min.y}},
                 {"max", {scenario.base.max.x, scenario.base.max.y}}};
  // Defaulted depots are left out, so they stay defaults (they follow the base, and --depots may
  // replace them) when the file is read back.
  if (scenario.depots_given) {
    Json depots = Json::array();
    for (const planning::BaseCell& d : scenario.depots) depots.push_back({d.x, d.y});
    if (scenario.depots.size() == 1) {
      doc["depot"] = depots.front();
    } else {
      doc["depots"] = std::move(depots);
    }
  }
  Json endpoints = Json::array();
  for (const planning::BaseCell& e : scenario.endpoints) endpoints.push_back({e.x, e.y});
  doc["endpoints"] = std::move(endpoints);
  if (scenario.grid) {
    const planning::GridMapping& g = *scenario.grid;
    doc["grid"] = {{"offset", {g.offset.x, g.offset.y, g.offset.z}},
                   {"pitch", g.pitch},
                   {"origin", {g.origin[0], g.origin[1], g.origin[2]}}};
    if (g.y_up) doc["grid"]["up"] = "y";
  }
  out << doc.dump() << "\n";
}

}  // namespace voxplan::io
