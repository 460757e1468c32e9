// Benchmark of the solid voxeliser (issue: >= 10x faster than a per-centre CGAL voxeliser at 256^3
// on a ~75k-triangle mesh, no slower than OpenVDB, cell-for-cell identical to the exact reference).
//
//   bench_voxelize [--csv FILE] [--exact-up-to R] MESH...   (default: CGAL's bunny and armadillo)
//
// For each mesh and resolution 64, 128, 256 it times, in one run on the same grid:
//   ours      voxelize_solid (2 threads, and 1 thread)
//   cgal      one Side_of_triangle_mesh query per cell centre (Epick, double centres)
//   openvdb   meshToVolume with the interior filled, then the interior voxels (when built with it)
// and compares the cell sets: ours against the per-centre CGAL result, against OpenVDB, and — up to
// --exact-up-to (default 64) — against the exact reference (Epeck, exact centres).
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "voxplan/geometry/cgal/kernel.hpp"
#include "voxplan/geometry/solid_voxelizer.hpp"
#include "voxplan/io/mesh_io.hpp"

#if VOXPLAN_HAVE_OPENVDB
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>
#endif

namespace {

using namespace voxplan;
using Clock = std::chrono::steady_clock;
using geometry::Cell;

double seconds(const std::function<void()>& f) {
  const auto start = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<Cell> sorted(std::vector<Cell> cells) {
  std::sort(cells.begin(), cells.end());
  return cells;
}

// Cells in exactly one of two sorted sets.
std::size_t difference(const std::vector<Cell>& a, const std::vector<Cell>& b) {
  std::vector<Cell> d;
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(d));
  return d.size();
}

#if VOXPLAN_HAVE_OPENVDB
// OpenVDB: voxel centres at index coordinates, so the mesh goes to index space u = (x - o) / p -
// 1/2.
std::vector<Cell> openvdb_voxelize(const geometry::TriangleMesh& mesh,
                                   const geometry::VoxelGrid& grid) {
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    points.emplace_back(static_cast<float>((v[0] - grid.origin[0]) / grid.pitch - 0.5),
                        static_cast<float>((v[1] - grid.origin[1]) / grid.pitch - 0.5),
                        static_cast<float>((v[2] - grid.origin[2]) / grid.pitch - 0.5));
  }
  std::vector<openvdb::Vec3I> triangles;
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec3I> adapter(
      points, triangles);
  const auto transform = openvdb::math::Transform::createLinearTransform(1.0);
  const auto sdf = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
      adapter, *transform, 3.0f, std::numeric_limits<float>::max());
  const auto interior = openvdb::tools::sdfInteriorMask(*sdf);
  std::vector<Cell> cells;
  cells.reserve(interior->activeVoxelCount());
  for (auto it = interior->cbeginValueOn(); it; ++it) {
    const openvdb::CoordBBox box = it.getBoundingBox();
    for (auto c = box.begin(); c; ++c) cells.push_back({(*c).x(), (*c).y(), (*c).z()});
  }
  return cells;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  std::string csv;
  double exact_up_to = 64;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv" && i + 1 < argc) {
      csv = argv[++i];
    } else if (a == "--exact-up-to" && i + 1 < argc) {
      exact_up_to = std::atof(argv[++i]);
    } else if (a.rfind("--", 0) == 0) {
      std::cerr << "usage: bench_voxelize [--csv FILE] [--exact-up-to R] MESH...\n";
      return 2;
    } else {
      meshes.push_back(a);
    }
  }
  if (meshes.empty())
    meshes = {VOXPLAN_CGAL_DATA "/bunny00.off", VOXPLAN_CGAL_DATA "/armadillo.off"};
#if VOXPLAN_HAVE_OPENVDB
  openvdb::initialize();
#endif
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "mesh,triangles,resolution,cells,ours_2_threads_s,ours_1_thread_s,cgal_per_centre_s,"
           "openvdb_s,"
           "differ_cgal,differ_openvdb,differ_exact\n";
  }
  for (const std::string& path : meshes) {
    io::LoadedMesh loaded;
    try {
      loaded = io::read_mesh(path);
    } catch (const std::exception& e) {
      std::cerr << "bench_voxelize: " << e.what() << "\n";
      return 2;
    }
    geometry::cgal::Mesh cgal_mesh;
    const double cgal_read =
        seconds([&] { CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(path, cgal_mesh); });
    std::printf(
        "%s: %zu triangles; our read %.3f s + validation %.3f s; CGAL's read_polygon_mesh %.3f s\n",
        path.c_str(), loaded.mesh.triangles.size(), loaded.report.read_seconds,
        loaded.report.validate_seconds, cgal_read);
    std::printf("%6s %10s | %10s %10s | %10s %10s | %8s %8s | %7s %9s %7s\n", "res", "cells",
                "ours 2thr", "ours 1thr", "CGAL p.c.", "OpenVDB", "vs CGAL", "vs VDB",
                "differ:", "CGAL/VDB", "exact");
    for (const double resolution : {64.0, 128.0, 256.0}) {
      const geometry::VoxelGrid grid = geometry::grid_for_resolution(loaded.mesh, resolution);
      std::vector<Cell> ours, ours1, cgal, vdb, exact;
      const double t2 = seconds([&] {
        ours = geometry::voxelize_solid(loaded.mesh, grid, {{}, 2});
      });
      const double t1 = seconds([&] {
        ours1 = geometry::voxelize_solid(loaded.mesh, grid, {{}, 1});
      });
      const double tc =
          seconds([&] { cgal = geometry::voxelize_solid_per_centre_inexact(loaded.mesh, grid); });
      double tv = -1;
#if VOXPLAN_HAVE_OPENVDB
      tv = seconds([&] { vdb = openvdb_voxelize(loaded.mesh, grid); });
#endif
      ours = sorted(std::move(ours));
      if (sorted(ours1) != ours) std::printf("  (thread counts disagree!)\n");
      const std::size_t dc = difference(ours, sorted(cgal));
      const long dv = tv >= 0 ? static_cast<long>(difference(ours, sorted(vdb))) : -1;
      long de = -1;
      if (resolution <= exact_up_to)
        de = static_cast<long>(
            difference(ours, sorted(geometry::voxelize_solid_reference(loaded.mesh, grid))));
      std::printf(
          "%6.0f %10zu | %9.3fs %9.3fs | %9.3fs %9.3fs | %7.1fx %7.1fx | %7s %4zu/%-4ld %7s\n",
          resolution, ours.size(), t2, t1, tc, tv, tc / t2, tv > 0 ? tv / t2 : 0.0, "", dc, dv,
          de >= 0 ? std::to_string(de).c_str() : "-");
      if (out) {
        out << path << "," << loaded.mesh.triangles.size() << "," << resolution << ","
            << ours.size() << "," << t2 << "," << t1 << "," << tc << "," << tv << "," << dc << ","
            << dv << "," << de << "\n";
      }
    }
  }
  return 0;
}
