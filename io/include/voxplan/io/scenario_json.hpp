// Scenario JSON (docs/formats.md): the target configuration and its site.
#pragma once

#include <ostream>
#include <string>

#include "voxplan/io/format_error.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::io {

/// Parses a scenario:
/// `{"name": str, "voxels": [[x,y,z], ...], "base": {"min": [x,y], "max": [x,y]}, "depot": [x,y],
///   "endpoints": [[x,y], ...], "grid": {"offset": [x,y,z], "pitch": p, "origin": [x,y,z]}}` — only
/// "voxels" is required; defaults as in
///   planning::make_scenario
/// (name: the source's file name without extension).
/// @throws FormatError naming `source` and the problem: malformed JSON (with its byte offset), a
///         missing or mistyped field (with its JSON path), a non-integer or out-of-range
///         coordinate, a duplicate voxel, z < 1, an empty voxel list, or an inconsistent site.
///         O(n).
planning::Scenario parse_scenario(const std::string& text, const std::string& source);

/// Reads and parses a scenario file. @throws FormatError as parse_scenario, or if unreadable.
planning::Scenario read_scenario(const std::string& path);

/// Writes a scenario with every field, defaults made explicit, and "grid" (offset, pitch, origin)
/// when the scenario records where its cells came from. `parse_scenario` reads it back. O(n).
void write_scenario_json(std::ostream& out, const planning::Scenario& scenario);

}  // namespace voxplan::io
