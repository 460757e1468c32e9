// Voxel files of voxel editors, both ways: Goxel text, binvox and MagicaVoxel .vox.
//
// Cells are read as the file's integer grid coordinates (x, y, z with z up); `target_from_cells`
// then places them on the base. Writers take any cells and store them with the smallest coordinate
// of each axis at the grid's origin, recording that offset where the format can (Goxel: coordinates
// as they are; binvox: `translate`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "voxplan/geometry/lattice.hpp"
#include "voxplan/io/format_error.hpp"

namespace voxplan::io {

/// The voxel formats, chosen by file extension.
enum class VoxelFormat : std::uint8_t {
  goxel_text,   ///< ".txt": lines "X Y Z RRGGBB", '#' comments (Goxel's text export)
  binvox,       ///< ".binvox": ASCII header, run-length encoded occupancy (Min's binvox)
  magicavoxel,  ///< ".vox": RIFF-style chunks SIZE/XYZI (MagicaVoxel), one model, <= 256 per axis
};

/// The format for a path's extension (case-insensitive), or nullopt.
std::optional<VoxelFormat> voxel_format_for(const std::string& path);

/// Largest extent per axis that a MagicaVoxel model can hold.
inline constexpr std::int32_t kMaxVoxExtent = 256;

/// Parses Goxel text. Blank lines and lines starting with '#' are skipped; every other line is
/// "X Y Z RRGGBB" (integers, a 6-digit hex colour). @throws FormatError naming the line. O(size).
std::vector<geometry::Cell> parse_goxel_text(const std::string& text, const std::string& source);
/// Writes Goxel text, one line per cell, all in `colour` (0xRRGGBB). O(n).
void write_goxel_text(std::ostream& out, const std::vector<geometry::Cell>& cells,
                      std::uint32_t colour = 0x7f8c8d);
/// Writes Goxel text with colours[i] (0xRRGGBB) for cells[i]. @pre colours.size() == cells.size().
void write_goxel_text(std::ostream& out, const std::vector<geometry::Cell>& cells,
                      const std::vector<std::uint32_t>& colours);

/// Parses binvox (version 1 or 2): header "#binvox N", "dim D D D" (equal, as the format requires),
/// optional "translate tx ty tz" and "scale s", "data", then (value, count) byte pairs covering D^3
/// voxels, x slowest, then z, then y. Voxel (i, j, k) becomes cell (i, j, k) + translate when
/// scale == D and translate is integral (unit voxels, as `write_binvox` writes them), else (i, j,
/// k).
/// @throws FormatError for a bad header, unequal dims, truncated or overlong data. O(size + D^3).
std::vector<geometry::Cell> parse_binvox(const std::string& bytes, const std::string& source);
/// Writes binvox version 1 with D the largest extent, translate = the smallest coordinates, scale
/// D.
/// @throws FormatError if D^3 would exceed 2^31 voxels. O(n + D^3).
void write_binvox(std::ostream& out, const std::vector<geometry::Cell>& cells,
                  const std::string& destination);

/// Parses MagicaVoxel .vox: "VOX " version, MAIN chunk with SIZE and XYZI children; other chunks
/// (palette, scene graph, materials) are skipped. @throws FormatError for a bad magic, truncated
/// chunks, voxels outside SIZE, or more than one model. O(size).
std::vector<geometry::Cell> parse_vox(const std::string& bytes, const std::string& source);
/// Writes a single-model .vox (version 150, default palette, colour index 1), cells shifted to
/// start at 0. @throws FormatError naming the axis if the model would exceed kMaxVoxExtent. O(n).
void write_vox(std::ostream& out, const std::vector<geometry::Cell>& cells,
               const std::string& destination);
/// The same with colours[i] (0xRRGGBB) for cells[i], in an RGBA palette chunk: the first 255
/// distinct colours get their own entry, later ones reuse entries in turn. O(n log n).
void write_vox(std::ostream& out, const std::vector<geometry::Cell>& cells,
               const std::vector<std::uint32_t>& colours, const std::string& destination);

/// Reads a voxel file of any of the formats, by extension. @throws FormatError (also for an unknown
/// extension or an unreadable file).
std::vector<geometry::Cell> read_voxel_file(const std::string& path);
/// Writes `cells` in `format` (dispatching to the writers above). @throws FormatError.
void write_voxels(std::ostream& out, VoxelFormat format, const std::vector<geometry::Cell>& cells,
                  const std::string& destination);
/// The same with a colour per cell (Goxel and .vox carry them; binvox has none).
void write_voxels(std::ostream& out, VoxelFormat format, const std::vector<geometry::Cell>& cells,
                  const std::vector<std::uint32_t>& colours, const std::string& destination);

}  // namespace voxplan::io
