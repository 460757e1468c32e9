#include "voxplan/io/voxel_formats.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace voxplan::io {

using geometry::Cell;

namespace {

struct Extent {
  Cell min;
  Cell max;
  std::int64_t size(int axis) const {
    return std::int64_t{axis == 0 ? max.x - min.x : axis == 1 ? max.y - min.y : max.z - min.z} + 1;
  }
};

Extent extent_of(const std::vector<Cell>& cells) {
  Extent e{cells.front(), cells.front()};
  for (const Cell& c : cells) {
    e.min = {std::min(e.min.x, c.x), std::min(e.min.y, c.y), std::min(e.min.z, c.z)};
    e.max = {std::max(e.max.x, c.x), std::max(e.max.y, c.y), std::max(e.max.z, c.z)};
  }
  return e;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return s;
}

// Little-endian helpers for .vox.
void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
std::uint32_t get_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return v;
}

bool parse_int(std::string_view token, std::int64_t& value) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

}  // namespace

std::optional<VoxelFormat> voxel_format_for(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".txt") return VoxelFormat::goxel_text;
  if (ext == ".binvox") return VoxelFormat::binvox;
  if (ext == ".vox") return VoxelFormat::magicavoxel;
  return std::nullopt;
}

// ---- Goxel text

std::vector<Cell> parse_goxel_text(const std::string& text, const std::string& source) {
  std::vector<Cell> cells;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::string token[5];
    int count = 0;
    while (count < 5 && fields >> token[count]) ++count;
    std::int64_t xyz[3];
    const std::string where = "line " + std::to_string(number) + ": ";
    if (count != 4) throw FormatError(source, where + "expected \"X Y Z RRGGBB\"");
    for (int i = 0; i < 3; ++i) {
      if (!parse_int(token[i], xyz[i]))
        throw FormatError(source, where + "\"" + token[i] + "\" is not an integer");
      // Not std::abs: |INT64_MIN| overflows (it read as in range, then as 0).
      if (xyz[i] > geometry::kMaxCoordinate || xyz[i] < -geometry::kMaxCoordinate)
        throw FormatError(source, where + token[i] + " is out of range");
    }
    if (token[3].size() != 6 || !std::all_of(token[3].begin(), token[3].end(),
                                             [](unsigned char ch) { return std::isxdigit(ch); })) {
      throw FormatError(source, where + "\"" + token[3] + "\" is not an RRGGBB colour");
    }
    cells.push_back({static_cast<std::int32_t>(xyz[0]), static_cast<std::int32_t>(xyz[1]),
                     static_cast<std::int32_t>(xyz[2])});
  }
  return cells;
}

void write_goxel_text(std::ostream& out, const std::vector<Cell>& cells, std::uint32_t colour) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "%06x", colour & 0xFFFFFFu);
  out << "# Goxel 0.12.0\n# One line per voxel\n# X Y Z RRGGBB\n";
  for (const Cell& c : cells) out << c.x << ' ' << c.y << ' ' << c.z << ' ' << hex << '\n';
}

void write_goxel_text(std::ostream& out, const std::vector<Cell>& cells,
                      const std::vector<std::uint32_t>& colours) {
  out << "# Goxel 0.12.0\n# One line per voxel\n# X Y Z RRGGBB\n";
  char hex[8];
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::snprintf(hex, sizeof hex, "%06x", colours.at(i) & 0xFFFFFFu);
    out << cells[i].x << ' ' << cells[i].y << ' ' << cells[i].z << ' ' << hex << '\n';
  }
}

// ---- binvox

std::vector<Cell> parse_binvox(const std::string& bytes, const std::string& source) {
  std::size_t at = 0;
  auto next_line = [&]() -> std::optional<std::string> {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) return std::nullopt;
    std::string line = bytes.substr(at, end - at);
    at = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  };
  const auto magic = next_line();
  if (!magic || (magic->rfind("#binvox 1", 0) != 0 && magic->rfind("#binvox 2", 0) != 0)) {
    throw FormatError(source,
                      "not a binvox file (the first line must be \"#binvox 1\" or \"#binvox 2\")");
  }
  std::int64_t dim[3] = {0, 0, 0};
  double translate[3] = {0, 0, 0}, scale = 1;
  bool has_dim = false;
  for (;;) {
    const auto line = next_line();
    if (!line) throw FormatError(source, "binvox header ends without a \"data\" line");
    std::istringstream fields(*line);
    std::string key;
    fields >> key;
    if (key == "data") break;
    if (key == "dim") {
      if (!(fields >> dim[0] >> dim[1] >> dim[2]))
        throw FormatError(source, "bad binvox \"dim\" line");
      has_dim = true;
    } else if (key == "translate") {
      if (!(fields >> translate[0] >> translate[1] >> translate[2]))
        throw FormatError(source, "bad binvox \"translate\" line");
    } else if (key == "scale") {
      if (!(fields >> scale)) throw FormatError(source, "bad binvox \"scale\" line");
    } else {
      throw FormatError(source, "unknown binvox header line \"" + line->substr(0, 40) + "\"");
    }
  }
  if (!has_dim) throw FormatError(source, "binvox header has no \"dim\" line");
  if (dim[0] != dim[1] || dim[1] != dim[2])
    throw FormatError(source, "binvox dims must be equal (the format's rule)");
  const std::int64_t d = dim[0];
  if (d < 1 || d > 2048)
    throw FormatError(source, "binvox dim " + std::to_string(d) + " is out of range (1..2048)");

  Cell offset{0, 0, 0};
  const bool unit = std::abs(scale - static_cast<double>(d)) == 0.0 &&
                    std::all_of(translate, translate + 3,
                                [](double t) { return std::floor(t) == t && std::abs(t) < 1e6; });
  if (unit)
    offset = {static_cast<std::int32_t>(translate[0]), static_cast<std::int32_t>(translate[1]),
              static_cast<std::int32_t>(translate[2])};

  const std::int64_t total = d * d * d;
  std::vector<Cell> cells;
  std::int64_t index = 0;
  while (index < total) {
    if (at + 1 >= bytes.size()) break;
    const unsigned value = static_cast<unsigned char>(bytes[at]);
    const unsigned count = static_cast<unsigned char>(bytes[at + 1]);
    at += 2;
    if (count == 0) throw FormatError(source, "binvox data has a run of length 0");
    if (index + count > total)
      throw FormatError(source, "binvox data covers more than dim^3 voxels");
    for (unsigned k = 0; value != 0 && k < count; ++k) {
      const std::int64_t i = index + k, x = i / (d * d), z = (i / d) % d, y = i % d;
      cells.push_back({static_cast<std::int32_t>(x) + offset.x,
                       static_cast<std::int32_t>(y) + offset.y,
                       static_cast<std::int32_t>(z) + offset.z});
    }
    index += count;
  }
  if (index < total)
    throw FormatError(source, "binvox data is truncated (" + std::to_string(index) + " of " +
                                  std::to_string(total) + " voxels)");
  if (at < bytes.size()) throw FormatError(source, "binvox data has trailing bytes");
  return cells;
}

void write_binvox(std::ostream& out, const std::vector<Cell>& cells,
                  const std::string& destination) {
  if (cells.empty()) throw FormatError(destination, "nothing to write (no voxels)");
  const Extent e = extent_of(cells);
  const std::int64_t d = std::max({e.size(0), e.size(1), e.size(2)});
  if (d > 1290)
    throw FormatError(destination,
                      "too large for binvox (extent " + std::to_string(d) + " > 1290)");
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(d * d * d), 0);
  for (const Cell& c : cells) {
    const std::int64_t x = c.x - e.min.x, y = c.y - e.min.y, z = c.z - e.min.z;
    occupied[static_cast<std::size_t>(x * d * d + z * d + y)] = 1;
  }
  out << "#binvox 1\ndim " << d << ' ' << d << ' ' << d << "\ntranslate " << e.min.x << ' '
      << e.min.y << ' ' << e.min.z << "\nscale " << d << "\ndata\n";
  std::string runs;
  for (std::size_t i = 0; i < occupied.size();) {
    std::size_t j = i;
    while (j < occupied.size() && j - i < 255 && occupied[j] == occupied[i]) ++j;
    runs.push_back(static_cast<char>(occupied[i]));
    runs.push_back(static_cast<char>(j - i));
    i = j;
  }
  out.write(runs.data(), static_cast<std::streamsize>(runs.size()));
}

// ---- MagicaVoxel .vox

std::vector<Cell> parse_vox(const std::string& bytes, const std::string& source) {
  if (bytes.size() < 8 || bytes.compare(0, 4, "VOX ") != 0)
    throw FormatError(source, "not a MagicaVoxel file (no \"VOX \" magic)");
  std::vector<Cell> cells;
  int models = 0;
  std::int64_t size[3] = {0, 0, 0};
  bool have_size = false;
  // Chunks are walked flat: MAIN's children follow its (empty) content directly.
  for (std::size_t at = 8; at < bytes.size();) {
    if (at + 12 > bytes.size())
      throw FormatError(source, "truncated chunk header at byte " + std::to_string(at));
    const std::string id = bytes.substr(at, 4);
    const std::uint64_t content = get_u32(bytes, at + 4);
    const std::size_t body = at + 12;
    if (body + content > bytes.size()) throw FormatError(source, "chunk " + id + " is truncated");
    if (id == "MAIN") {
      at = body + content;  // descend into the children
      continue;
    }
    if (id == "SIZE") {
      if (content < 12) throw FormatError(source, "SIZE chunk is too short");
      for (int i = 0; i < 3; ++i) size[i] = get_u32(bytes, body + 4 * static_cast<std::size_t>(i));
      have_size = true;
    } else if (id == "XYZI") {
      if (++models > 1)
        throw FormatError(source, "has more than one model; only single-model files are supported");
      if (!have_size) throw FormatError(source, "XYZI chunk before its SIZE chunk");
      if (content < 4) throw FormatError(source, "XYZI chunk is too short");
      const std::uint64_t count = get_u32(bytes, body);
      if (4 + 4 * count > content) throw FormatError(source, "XYZI chunk is truncated");
      for (std::uint64_t k = 0; k < count; ++k) {
        const std::size_t v = body + 4 + 4 * k;
        const int x = static_cast<unsigned char>(bytes[v]),
                  y = static_cast<unsigned char>(bytes[v + 1]),
                  z = static_cast<unsigned char>(bytes[v + 2]);
        if (x >= size[0] || y >= size[1] || z >= size[2]) {
          throw FormatError(source, "voxel (" + std::to_string(x) + ", " + std::to_string(y) +
                                        ", " + std::to_string(z) + ") lies outside SIZE");
        }
        cells.push_back({x, y, z});
      }
    }
    at = body + content;  // a chunk's children, if any, follow as chunks
  }
  if (models == 0) throw FormatError(source, "has no model (no XYZI chunk)");
  return cells;
}

void write_vox(std::ostream& out, const std::vector<Cell>& cells, const std::string& destination) {
  write_vox(out, cells, {}, destination);
}

void write_vox(std::ostream& out, const std::vector<Cell>& cells,
               const std::vector<std::uint32_t>& colours, const std::string& destination) {
  if (cells.empty()) throw FormatError(destination, "nothing to write (no voxels)");
  const Extent e = extent_of(cells);
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (e.size(a) > kMaxVoxExtent) {
      throw FormatError(destination, std::string("too large for MagicaVoxel: ") + axes[a] +
                                         " extent " + std::to_string(e.size(a)) + " > " +
                                         std::to_string(kMaxVoxExtent));
    }
  }
  std::string size_chunk = "SIZE";
  put_u32(size_chunk, 12);
  put_u32(size_chunk, 0);
  for (int a = 0; a < 3; ++a) put_u32(size_chunk, static_cast<std::uint32_t>(e.size(a)));
  std::string xyzi = "XYZI";
  put_u32(xyzi, static_cast<std::uint32_t>(4 + 4 * cells.size()));
  put_u32(xyzi, 0);
  put_u32(xyzi, static_cast<std::uint32_t>(cells.size()));
  // Palette entries 1..255 (MagicaVoxel's index 0 is empty) for the distinct colours.
  std::map<std::uint32_t, int> entry;
  std::vector<std::uint32_t> palette;
  for (const std::uint32_t c : colours) {
    if (entry.count(c)) continue;
    entry[c] = static_cast<int>(palette.size() % 255) + 1;
    if (palette.size() < 255) palette.push_back(c);
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& c = cells[i];
    xyzi.push_back(static_cast<char>(c.x - e.min.x));
    xyzi.push_back(static_cast<char>(c.y - e.min.y));
    xyzi.push_back(static_cast<char>(c.z - e.min.z));
    xyzi.push_back(static_cast<char>(colours.empty() ? 1 : entry.at(colours.at(i))));
  }
  std::string rgba;
  if (!colours.empty()) {
    rgba = "RGBA";
    put_u32(rgba, 256 * 4);
    put_u32(rgba, 0);
    // Entry k of the chunk is colour index k + 1.
    for (std::size_t k = 0; k < 256; ++k) {
      const std::uint32_t c = k < palette.size() ? palette[k] : 0x808080u;
      rgba.push_back(static_cast<char>((c >> 16) & 255));
      rgba.push_back(static_cast<char>((c >> 8) & 255));
      rgba.push_back(static_cast<char>(c & 255));
      rgba.push_back(static_cast<char>(255));
    }
  }
  std::string file = "VOX ";
  put_u32(file, 150);
  file += "MAIN";
  put_u32(file, 0);
  put_u32(file, static_cast<std::uint32_t>(size_chunk.size() + xyzi.size() + rgba.size()));
  file += size_chunk;
  file += xyzi;
  file += rgba;
  out.write(file.data(), static_cast<std::streamsize>(file.size()));
}

// ---- dispatch

void write_voxels(std::ostream& out, VoxelFormat format, const std::vector<Cell>& cells,
                  const std::vector<std::uint32_t>& colours, const std::string& destination) {
  switch (format) {
    case VoxelFormat::goxel_text:
      if (colours.empty()) {
        write_goxel_text(out, cells);
      } else {
        write_goxel_text(out, cells, colours);
      }
      return;
    case VoxelFormat::binvox:
      write_binvox(out, cells, destination);
      return;
    case VoxelFormat::magicavoxel:
      write_vox(out, cells, colours, destination);
      return;
  }
}

std::vector<Cell> read_voxel_file(const std::string& path) {
  const auto format = voxel_format_for(path);
  if (!format) throw FormatError(path, "unknown voxel file extension (.txt, .binvox, .vox)");
  const std::string bytes = read_text_file(path);
  switch (*format) {
    case VoxelFormat::goxel_text:
      return parse_goxel_text(bytes, path);
    case VoxelFormat::binvox:
      return parse_binvox(bytes, path);
    case VoxelFormat::magicavoxel:
      return parse_vox(bytes, path);
  }
  return {};
}

void write_voxels(std::ostream& out, VoxelFormat format, const std::vector<Cell>& cells,
                  const std::string& destination) {
  write_voxels(out, format, cells, {}, destination);  // no colours: the files as before colours
}

}  // namespace voxplan::io
