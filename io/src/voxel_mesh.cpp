#include "voxplan/io/voxel_mesh.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "voxplan/geometry/lattice.hpp"

namespace voxplan::io {

namespace {

using geometry::Cell;

/// One quad of the surface: its four corners (cell units, counter-clockwise seen from outside),
/// its outward normal and its group.
struct Quad {
  std::array<std::array<double, 3>, 4> corner;
  std::array<double, 3> normal;
  std::uint32_t group;
};

std::vector<Quad> surface(const geometry::Configuration& voxels, const VoxelGroups& groups) {
  std::vector<Quad> quads;
  for (geometry::VoxelId v = 0; v < voxels.size(); ++v) {
    const Cell c = voxels.cell(v);
    for (const geometry::Direction d : geometry::kDirections) {
      if (voxels.contains(geometry::neighbour(c, d))) continue;
      const Cell n = geometry::offset(d);
      const int axis = static_cast<int>(geometry::axis_of(d));
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      const double base[3] = {static_cast<double>(c.x), static_cast<double>(c.y),
                              static_cast<double>(c.z)};
      const double side = geometry::is_positive(d) ? 1.0 : 0.0;
      Quad q{};
      q.normal = {static_cast<double>(n.x), static_cast<double>(n.y), static_cast<double>(n.z)};
      q.group = groups.group.empty() ? 0 : groups.group[v];
      // (u, w) corners in counter-clockwise order about the normal; reversed on the negative side.
      const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        const int j = geometry::is_positive(d) ? k : 3 - k;
        std::array<double, 3> p{base[0], base[1], base[2]};
        p[static_cast<std::size_t>(axis)] += side;
        p[static_cast<std::size_t>(u)] += uv[j][0];
        p[static_cast<std::size_t>(w)] += uv[j][1];
        q.corner[static_cast<std::size_t>(k)] = p;
      }
      quads.push_back(q);
    }
  }
  return quads;
}

/// A point of cell units in the source's coordinates.
std::array<double, 3> to_source(const std::array<double, 3>& p,
                                const std::optional<planning::GridMapping>& grid) {
  if (!grid) return p;
  const double x = grid->origin[0] + (p[0] - grid->offset.x) * grid->pitch;
  const double y = grid->origin[1] + (p[1] - grid->offset.y) * grid->pitch;
  const double z = grid->origin[2] + (p[2] - grid->offset.z) * grid->pitch;
  if (grid->y_up) return {x, z, -y};
  return {x, y, z};
}

std::array<double, 3> normal_to_source(const std::array<double, 3>& n,
                                       const std::optional<planning::GridMapping>& grid) {
  if (grid && grid->y_up) return {n[0], n[2], -n[1]};
  return n;
}

std::uint32_t colour_of(const VoxelGroups& groups, std::uint32_t g) {
  return g < groups.colour.size() ? groups.colour[g] : 0x9aa3aeu;
}

template <class T>
void put(std::ostream& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // little-endian on every platform we build for
  out.write(bytes, sizeof(T));
}

}  // namespace

std::optional<VoxelMeshFormat> voxel_mesh_format_for(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == ".obj") return VoxelMeshFormat::obj;
  if (ext == ".ply") return VoxelMeshFormat::ply;
  if (ext == ".stl") return VoxelMeshFormat::stl;
  return std::nullopt;
}

std::uint32_t category_colour(std::size_t k) {
  static constexpr std::uint32_t kPalette[] = {0x4e79a7, 0xf28e2b, 0xe15759, 0x76b7b2, 0x59a14f,
                                               0xedc948, 0xb07aa1, 0xff9da7, 0x9c755f, 0xbab0ac};
  if (k < std::size(kPalette)) return kPalette[k];
  // Golden-angle hue, saturation 0.55, lightness 0.55 (HSL to RGB).
  const double h = std::fmod(static_cast<double>(k) * 0.618034, 1.0), s = 0.55, l = 0.55;
  const double q = l + s - l * s, p = 2 * l - q;
  auto channel = [&](double t) {
    t = t < 0 ? t + 1 : (t > 1 ? t - 1 : t);
    const double v = t < 1.0 / 6   ? p + (q - p) * 6 * t
                     : t < 0.5     ? q
                     : t < 2.0 / 3 ? p + (q - p) * (2.0 / 3 - t) * 6
                                   : p;
    return static_cast<std::uint32_t>(std::lround(255 * v));
  };
  return channel(h + 1.0 / 3) << 16 | channel(h) << 8 | channel(h - 1.0 / 3);
}

void write_voxel_mesh(std::ostream& out, VoxelMeshFormat format,
                      const geometry::Configuration& voxels, const VoxelGroups& groups,
                      const std::optional<planning::GridMapping>& grid,
                      const std::string& mtl_name) {
  std::vector<Quad> quads = surface(voxels, groups);
  std::stable_sort(quads.begin(), quads.end(),
                   [](const Quad& a, const Quad& b) { return a.group < b.group; });
  out.precision(10);
  switch (format) {
    case VoxelMeshFormat::obj: {
      out << "# voxplan: " << voxels.size() << " voxels, " << quads.size() << " faces\n";
      if (!mtl_name.empty()) out << "mtllib " << mtl_name << "\n";
      for (const Quad& q : quads)
        for (const auto& c : q.corner) {
          const auto p = to_source(c, grid);
          out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
        }
      std::optional<std::uint32_t> current;
      for (std::size_t i = 0; i < quads.size(); ++i) {
        if (current != quads[i].group) {
          current = quads[i].group;
          out << "g " << groups.kind << '_' << *current << "\nusemtl " << groups.kind << '_'
              << *current << '\n';
        }
        const std::size_t v = 4 * i + 1;
        out << "f " << v << ' ' << v + 1 << ' ' << v + 2 << ' ' << v + 3 << '\n';
      }
      break;
    }
    case VoxelMeshFormat::ply: {
      out << "ply\nformat binary_little_endian 1.0\ncomment voxplan voxels\nelement vertex "
          << 4 * quads.size()
          << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
             "property uchar green\nproperty uchar blue\nelement face "
          << quads.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
      for (const Quad& q : quads) {
        const std::uint32_t rgb = colour_of(groups, q.group);
        for (const auto& c : q.corner) {
          const auto p = to_source(c, grid);
          for (const double x : p) put(out, static_cast<float>(x));
          put(out, static_cast<std::uint8_t>(rgb >> 16));
          put(out, static_cast<std::uint8_t>(rgb >> 8));
          put(out, static_cast<std::uint8_t>(rgb));
        }
      }
      for (std::size_t i = 0; i < quads.size(); ++i) {
        put(out, std::uint8_t{4});
        for (std::int32_t k = 0; k < 4; ++k) put(out, static_cast<std::int32_t>(4 * i) + k);
      }
      break;
    }
    case VoxelMeshFormat::stl: {
      char header[80] = "voxplan voxels (binary STL)";
      out.write(header, sizeof header);
      put(out, static_cast<std::uint32_t>(2 * quads.size()));
      for (const Quad& q : quads) {
        const auto n = normal_to_source(q.normal, grid);
        for (const std::array<int, 3> tri : {std::array<int, 3>{0, 1, 2}, {0, 2, 3}}) {
          for (const double x : n) put(out, static_cast<float>(x));
          for (const int k : tri) {
            const auto p = to_source(q.corner[static_cast<std::size_t>(k)], grid);
            for (const double x : p) put(out, static_cast<float>(x));
          }
          put(out, std::uint16_t{0});
        }
      }
      break;
    }
  }
}

VoxelGroups voxel_groups(const geometry::Configuration& voxels, VoxelColouring by,
                         const graphs::BuildOrder* order, const planning::Plan* plan) {
  VoxelGroups groups;
  const std::size_t n = voxels.size();
  switch (by) {
    case VoxelColouring::none:
      groups.kind = "voxels";
      groups.colour = {0x9aa3ae};
      return groups;
    case VoxelColouring::node:
    case VoxelColouring::level: {
      if (order == nullptr) throw std::invalid_argument("colouring by G_C needs the build order");
      groups.kind = by == VoxelColouring::node ? "node" : "level";
      groups.group.assign(n, 0);
      std::size_t count = 0;
      for (std::size_t node = 0; node < boost::num_vertices(order->graph); ++node) {
        const std::uint32_t g = by == VoxelColouring::node ? static_cast<std::uint32_t>(node)
                                                           : order->graph[node].level;
        for (const geometry::VoxelId v : order->graph[node].voxels) groups.group[v] = g;
        count = std::max<std::size_t>(count, g + 1);
      }
      for (std::size_t g = 0; g < count; ++g) groups.colour.push_back(category_colour(g));
      return groups;
    }
    case VoxelColouring::team:
    case VoxelColouring::step: {
      if (plan == nullptr) throw std::invalid_argument("colouring by team or step needs a plan");
      std::vector<std::int64_t> placed(n, -1);
      std::vector<int> team(n, -1);
      std::int64_t last = 0;
      int teams = 0;
      for (const planning::PlanEvent& e : plan->events) {
        if (e.type != planning::PlanEvent::place || !e.cell) continue;
        const geometry::VoxelId v = voxels.find(*e.cell);
        if (v == geometry::kNoVoxel) continue;
        placed[v] = e.t;
        team[v] = e.team.value_or(-1);
        last = std::max(last, e.t);
        teams = std::max(teams, team[v] + 1);
      }
      groups.group.assign(n, 0);
      if (by == VoxelColouring::team) {
        groups.kind = "team";
        for (std::size_t v = 0; v < n; ++v)
          groups.group[v] = static_cast<std::uint32_t>(team[v] >= 0 ? team[v] : teams);
        for (int g = 0; g < teams; ++g)
          groups.colour.push_back(category_colour(static_cast<std::size_t>(g)));
        groups.colour.push_back(0x9aa3ae);  // never placed
        return groups;
      }
      groups.kind = "step";
      constexpr int kBands = 10;
      for (std::size_t v = 0; v < n; ++v) {
        groups.group[v] =
            placed[v] < 0
                ? kBands
                : static_cast<std::uint32_t>(std::min<std::int64_t>(
                      kBands - 1, placed[v] * kBands / std::max<std::int64_t>(1, last + 1)));
      }
      for (int b = 0; b < kBands; ++b) {  // blue to red through the hues, as the viewer
        const double f = static_cast<double>(b) / (kBands - 1);
        const double r = std::clamp(1.5 * f - 0.25, 0.0, 1.0),
                     g = std::clamp(1 - 2 * std::abs(f - 0.5), 0.0, 1.0),
                     bl = std::clamp(1.25 - 1.5 * f, 0.0, 1.0);
        groups.colour.push_back(static_cast<std::uint32_t>(std::lround(255 * r)) << 16 |
                                static_cast<std::uint32_t>(std::lround(255 * g)) << 8 |
                                static_cast<std::uint32_t>(std::lround(255 * bl)));
      }
      groups.colour.push_back(0x9aa3ae);
      return groups;
    }
  }
  return groups;
}

void write_voxel_mtl(std::ostream& out, const VoxelGroups& groups) {
  out << "# voxplan: one material per " << groups.kind << "\n";
  const std::size_t count = std::max<std::size_t>(1, groups.colour.size());
  for (std::size_t g = 0; g < count; ++g) {
    const std::uint32_t rgb = colour_of(groups, static_cast<std::uint32_t>(g));
    out << "newmtl " << groups.kind << '_' << g << "\nKd " << ((rgb >> 16) & 255) / 255.0 << ' '
        << ((rgb >> 8) & 255) / 255.0 << ' ' << (rgb & 255) / 255.0 << "\n";
  }
}

}  // namespace voxplan::io
