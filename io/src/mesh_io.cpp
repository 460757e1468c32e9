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
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ply_check.hpp"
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

/// The file name's extension, in lower case (".off").
std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Skips what comes before every item of an OFF file: white space, line breaks included, and lines
/// from a `#` on (as CGAL 5.5's `skip_comment_OFF`).
void skip_off_comments(std::istream& in) {
  char c;
  while (in >> c && c == '#') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  if (in) in.putback(c);
}

/// Reads an ASCII OFF file (Geomview's format): the keyword `[ST][C][N][4][n]OFF`, the vertex,
/// face and edge counts, then one item per vertex (x y z, and w for `4OFF`; normals, colours and
/// texture coordinates after them are ignored) and one per face (its vertex count, the indices;
/// a colour after them is ignored). An item is the rest of a line after white space and comments
/// (skip_off_comments), so it can start on the counts' own line, as in CGAL 5.5's scanner; every
/// file that scanner read is read the same. voxplan reads OFF itself because that scanner trusts
/// the file: found by fuzz/mesh_off, it converted out-of-range face counts and negative indices to
/// unsigned with undefined behaviour, allocated a face's count before reading it (1.7 GB for 159
/// bytes), overflowed a binary header's counts and read past its arrays on a vertex with two
/// colour numbers. Counts are checked against the file's `size` before anything is allocated.
/// O(file size). @throws FormatError naming the problem (binary OFF, a dimension other than 3, a
/// count the file cannot hold, a short vertex, a face index that does not exist, ...).
MeshArrays read_off(const std::string& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  auto garbled = [&](const std::string& what) {
    return FormatError(path, "cannot read the mesh: " + what);
  };
  char c;
  while (in >> c && c == '#') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  if (!in) throw garbled("no OFF keyword");
  std::string keyword(1, c);
  while (in.get(c) && std::isalnum(static_cast<unsigned char>(c))) keyword += c;
  std::string_view rest = keyword;
  auto prefix = [&](std::string_view p) {
    if (rest.substr(0, p.size()) != p) return false;
    rest.remove_prefix(p.size());
    return true;
  };
  prefix("ST");
  prefix("C");
  prefix("N");
  const bool homogeneous = prefix("4");
  const bool dimensional = prefix("n");
  if (rest != "OFF") throw garbled("no OFF keyword (the file starts with \"" + keyword + "\")");
  skip_off_comments(in);
  if (in.peek() != EOF && std::isalpha(in.peek())) {
    std::string word;
    while (in.get(c) && std::isalnum(static_cast<unsigned char>(c))) word += c;
    if (word == "BINARY")
      throw FormatError(path, "binary OFF is not supported: write ASCII OFF, or STL, PLY or OBJ");
    throw garbled("\"" + word + "\" where the counts should be");
  }
  auto count = [&](const char* what) {
    long long n = 0;
    if (!(in >> n)) throw garbled(std::string("no ") + what + " count in the header");
    if (n < 0)
      throw FormatError(path, std::string("the header has a negative ") + what + " count (" +
                                  std::to_string(n) + ")");
    return static_cast<unsigned long long>(n);
  };
  if (dimensional) {
    if (const auto dimension = count("dimension"); dimension != 3)
      throw FormatError(path, "an OFF file of dimension " + std::to_string(dimension) +
                                  ": only 3-dimensional meshes can be voxelised");
  }
  const unsigned long long vertices = count("vertex"), faces = count("face");
  count("edge");
  auto too_many = [&](const std::string& what, unsigned long long n, unsigned long long bytes) {
    if (n > size / bytes)
      throw FormatError(path, "the header promises " + std::to_string(n) + " " + what +
                                  ", more than its " + std::to_string(size) + " bytes can hold");
  };
  too_many("vertices", vertices, 6);  // "0 0 0\n" at the least
  too_many("faces", faces, 8);        // "3 0 1 2\n"
  std::string item;
  std::vector<double> numbers;
  // The next item's numbers, up to the first that is not one (or a comment); false at the end.
  auto next_item = [&] {
    skip_off_comments(in);
    if (!std::getline(in, item)) return false;
    std::istringstream line(item.substr(0, item.find('#')));
    numbers.clear();
    for (double x; line >> x;) numbers.push_back(x);
    return true;
  };
  MeshArrays mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(vertices));
  const std::size_t coordinates = homogeneous ? 4 : 3;
  for (unsigned long long v = 0; v < vertices; ++v) {
    if (!next_item())
      throw garbled("the file ends after " + std::to_string(v) + " of its " +
                    std::to_string(vertices) + " vertices");
    if (numbers.size() < coordinates)
      throw garbled("vertex " + std::to_string(v) + " does not start with " +
                    std::to_string(coordinates) + " numbers");
    const double w = homogeneous ? numbers[3] : 1.0;
    if (w == 0) throw garbled("vertex " + std::to_string(v) + " has w = 0 (a point at infinity)");
    mesh.vertices.push_back({numbers[0] / w, numbers[1] / w, numbers[2] / w});
  }
  mesh.faces.reserve(static_cast<std::size_t>(faces));
  for (unsigned long long f = 0; f < faces; ++f) {
    if (!next_item())
      throw garbled("the file ends after " + std::to_string(f) + " of its " +
                    std::to_string(faces) + " faces");
    auto refuse = [&](const std::string& what, double x) {
      std::ostringstream number;
      number << x;
      throw FormatError(path, "face " + std::to_string(f) + " " + what + " " + number.str());
    };
    if (numbers.empty()) throw garbled("face " + std::to_string(f) + " has no vertex count");
    if (!(numbers[0] >= 0 && numbers[0] < 1e9 && std::floor(numbers[0]) == numbers[0]))
      refuse("has a vertex count of", numbers[0]);
    if (numbers[0] > static_cast<double>(numbers.size() - 1))
      refuse("lists fewer vertices than its count of", numbers[0]);
    std::vector<std::size_t>& face = mesh.faces.emplace_back();
    face.reserve(static_cast<std::size_t>(numbers[0]));
    for (std::size_t k = 1; k <= static_cast<std::size_t>(numbers[0]); ++k) {
      const double index = numbers[k];
      if (!(index >= 0 && index < static_cast<double>(vertices)))
        refuse("refers to a vertex that does not exist:", index);
      if (std::floor(index) != index) refuse("has a vertex index that is no integer:", index);
      face.push_back(static_cast<std::size_t>(index));
    }
  }
  return mesh;
}

}  // namespace

bool is_mesh_file(const std::string& path) {
  const std::string ext = extension_of(path);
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
  if (extension_of(path) == ".off") {
    const auto started = Clock::now();
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw FormatError(path, "cannot read file: " + ec.message());
    MeshArrays arrays = read_off(path, size);
    const double read_seconds = std::chrono::duration<double>(Clock::now() - started).count();
    LoadedMesh result = load_mesh(std::move(arrays), options, path);
    result.report.read_seconds = read_seconds;
    return result;
  }
  if (extension_of(path) == ".ply") detail::check_ply_file(path);
  const auto started = Clock::now();
  std::vector<Point> points;
  std::vector<Polygon> polygons;
  bool read = false;
  try {
    read = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::length_error&) {
    // CGAL 5.5's PLY reader sizes a face by the count it reads: a signed count type (`list short
    // int`) with a negative count asks std::vector for ~2^64 entries (found by the fuzzer).
    throw FormatError(path, "a face's vertex count is negative or too large (garbled file?)");
  }
  if (!read) throw FormatError(path, "cannot read the mesh (garbled or truncated file?)");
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
    // By hole filling, not CGAL's 2D constrained triangulation, which crashed (SIGSEGV in
    // Constrained_triangulation_2) on a non-planar pentagon found by fuzz/mesh_obj; quads are
    // split along a diagonal either way.
    if (!PMP::triangulate_faces(mesh, CGAL::parameters::use_delaunay_triangulation(false)))
      throw FormatError(path, "a polygonal face cannot be triangulated");
    report.notes.push_back("triangulated " + count_of(polygonal, "polygonal face"));
  }

  if (const std::size_t border = count_border_edges(mesh); border > 0) {
    if (!options.repair)
      throw MeshDefect(path, "not closed: " + count_of(border, "border edge"), true);
    // On an invalid halfedge structure (one CGAL's orientation repair can leave) stitching loops
    // for ever (found by fuzz/mesh_obj).
    if (!CGAL::is_valid_polygon_mesh(mesh)) {
      throw FormatError(path,
                        "not closed: " + count_of(border, "border edge") +
                            ", and the faces do not form a mesh whose borders can be stitched");
    }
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
    // Removing degenerate faces can leave a halfedge structure that is not a valid mesh, on which
    // CGAL's orientation repair reads past its arrays (SIGSEGV in volume_connected_components,
    // found by fuzz/mesh_obj).
    if (!CGAL::is_valid_polygon_mesh(mesh)) {
      throw FormatError(path,
                        "the faces left after removing degenerate faces do not form a valid mesh");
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
