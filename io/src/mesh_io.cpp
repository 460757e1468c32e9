#include "voxplan/io/mesh_io.hpp"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "voxplan/geometry/cgal/kernel.hpp"

namespace voxplan::io {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using geometry::cgal::Mesh;
using Point = geometry::cgal::Kernel::Point_3;
using Polygon = std::vector<std::size_t>;

std::size_t count_border_edges(const Mesh& mesh) {
  std::size_t n = 0;
  for (const auto h : mesh.halfedges()) n += mesh.is_border(h);
  return n;
}

bool is_degenerate(const Polygon& p) {
  if (p.size() < 3) return true;
  const std::set<std::size_t> distinct(p.begin(), p.end());
  return distinct.size() != p.size();
}

std::string count_of(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}
std::string count_of(std::size_t n, const std::string& one) { return count_of(n, one, one + "s"); }

}  // namespace

bool is_mesh_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".off" || ext == ".obj" || ext == ".stl" || ext == ".ply";
}

LoadedMesh read_mesh(const std::string& path, const MeshReadOptions& options) {
  if (!is_mesh_file(path))
    throw FormatError(path, "unknown mesh extension (.off, .obj, .stl, .ply)");
  {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw FormatError(path, "cannot read file: it is a directory");
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw FormatError(path, "cannot open file");
  }
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  std::vector<Point> points;
  std::vector<Polygon> polygons;
  if (!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false))) {
    throw FormatError(path, "cannot read the mesh (garbled or truncated file?)");
  }
  MeshArrays arrays;
  arrays.vertices.reserve(points.size());
  for (const Point& p : points) arrays.vertices.push_back({p.x(), p.y(), p.z()});
  points = {};
  arrays.faces = std::move(polygons);
  const double read_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  LoadedMesh result = load_mesh(std::move(arrays), options, path);
  result.report.read_seconds = read_seconds;
  return result;
}

LoadedMesh load_mesh(MeshArrays arrays, const MeshReadOptions& options, const std::string& path) {
  using Clock = std::chrono::steady_clock;
  const auto read = Clock::now();
  LoadedMesh result;
  MeshReport& report = result.report;
  report.input_vertices = arrays.vertices.size();
  report.input_faces = arrays.faces.size();
  if (arrays.faces.empty()) throw FormatError(path, "empty mesh (no faces)");
  std::vector<Point> points;
  points.reserve(arrays.vertices.size());
  for (std::size_t v = 0; v < arrays.vertices.size(); ++v) {
    const auto& c = arrays.vertices[v];
    // Exact predicates on inf or NaN end in GMP's division by zero (SIGFPE): refuse them here.
    if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
      throw FormatError(
          path, "vertex " + std::to_string(v) + " has a coordinate that is not a finite number");
    points.emplace_back(c[0], c[1], c[2]);
  }
  arrays.vertices = {};
  std::vector<Polygon> polygons = std::move(arrays.faces);
  for (const Polygon& p : polygons) {
    if (p.size() < 3) throw FormatError(path, "a face has fewer than three vertices");
    for (const std::size_t v : p) {
      if (v >= points.size())
        throw FormatError(
            path, "a face refers to vertex " + std::to_string(v) + ", which does not exist");
    }
  }

  if (const std::size_t merged = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
      merged > 0) {
    report.notes.push_back("merged " +
                           count_of(merged, "coincident vertex", "coincident vertices"));
  }
  const std::size_t degenerate =
      static_cast<std::size_t>(std::count_if(polygons.begin(), polygons.end(), is_degenerate));
  if (degenerate > 0) {
    if (!options.repair)
      throw MeshDefect(path, count_of(degenerate, "degenerate face") + " (a repeated vertex)",
                       true);
    polygons.erase(std::remove_if(polygons.begin(), polygons.end(), is_degenerate), polygons.end());
    report.repairs.push_back("removed " + count_of(degenerate, "degenerate face"));
  }

  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    std::vector<Point> oriented_points = points;
    std::vector<Polygon> oriented = polygons;
    const bool manifold = PMP::orient_polygon_soup(oriented_points, oriented);
    if (!options.repair) {
      throw MeshDefect(path,
                       manifold ? "inconsistently oriented (neighbouring faces disagree)"
                                : "non-manifold (an edge or vertex joins more than one sheet)",
                       true);
    }
    std::size_t flipped = 0;
    for (std::size_t f = 0; f < polygons.size(); ++f) flipped += polygons[f] != oriented[f];
    report.repairs.push_back("oriented the faces consistently (" + count_of(flipped, "face") +
                             " changed)");
    if (!manifold) {
      report.repairs.push_back("split " + count_of(oriented_points.size() - points.size(),
                                                   "non-manifold vertex", "non-manifold vertices"));
    }
    points = std::move(oriented_points);
    polygons = std::move(oriented);
  }

  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  std::size_t polygonal = 0;
  for (const auto f : mesh.faces()) polygonal += mesh.degree(f) != 3;
  if (polygonal > 0) {
    if (!PMP::triangulate_faces(mesh))
      throw FormatError(path, "a polygonal face cannot be triangulated");
    report.notes.push_back("triangulated " + count_of(polygonal, "polygonal face"));
  }

  if (const std::size_t border = count_border_edges(mesh); border > 0) {
    if (!options.repair)
      throw MeshDefect(path, "not closed: " + count_of(border, "border edge"), true);
    const std::size_t stitched = PMP::stitch_borders(mesh);
    if (const std::size_t left = count_border_edges(mesh); left > 0) {
      throw FormatError(path, "not closed: " + count_of(left, "border edge") +
                                  " left after stitching " + std::to_string(stitched));
    }
    report.repairs.push_back("stitched " + count_of(stitched, "pair") + " of border edges");
  }
  if (options.repair) {
    const std::size_t before = mesh.number_of_faces();
    PMP::remove_degenerate_faces(mesh);
    mesh.collect_garbage();
    if (const std::size_t removed = before - mesh.number_of_faces(); removed > 0) {
      report.repairs.push_back("removed " + count_of(removed, "zero-area face"));
    }
    if (const std::size_t border = count_border_edges(mesh); border > 0) {
      throw FormatError(
          path, "not closed after removing degenerate faces: " + count_of(border, "border edge"));
    }
  }
  if (PMP::does_self_intersect(mesh)) throw MeshDefect(path, "self-intersecting", false);
  if (options.repair && !PMP::is_outward_oriented(mesh)) {
    PMP::orient_to_bound_a_volume(mesh);
    report.repairs.push_back("oriented the mesh to bound a volume");
  }

  mesh.collect_garbage();
  report.validate_seconds = std::chrono::duration<double>(Clock::now() - read).count();
  result.mesh.vertices.reserve(mesh.number_of_vertices());
  for (const auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    result.mesh.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (const auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[static_cast<std::size_t>(k++)] = static_cast<std::uint32_t>(v.idx());
    result.mesh.triangles.push_back(t);
  }
  return result;
}

}  // namespace voxplan::io
