// Benchmark of the build-order pipeline (§III.A–B) on solid blocks of 10^4, 10^5 and 10^6 voxels,
// phase by phase, and of reading the same blocks as scenario JSON (what the CLI adds).
//
//   bench_build_order [--repeat R] [--csv FILE]
//
// Prints a table; with --csv also writes one row per block and phase (best of R runs, seconds), and
// the first run's full pipeline as `full_cold`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "voxplan/geometry/connectivity.hpp"
#include "voxplan/graphs/build_order.hpp"
#include "voxplan/graphs/node_order.hpp"
#include "voxplan/graphs/topological_order.hpp"
#include "voxplan/graphs/workload.hpp"
#include "voxplan/io/scenario_json.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

using namespace voxplan;
using Clock = std::chrono::steady_clock;

struct Block {
  int sx, sy, sz;
  std::size_t size() const { return static_cast<std::size_t>(sx) * sy * sz; }
  std::string name() const {
    return std::to_string(sx) + "x" + std::to_string(sy) + "x" + std::to_string(sz);
  }
};

std::vector<geometry::Cell> cells_of(const Block& b) {
  std::vector<geometry::Cell> cells;
  cells.reserve(b.size());
  for (int z = 1; z <= b.sz; ++z)
    for (int y = 0; y < b.sy; ++y)
      for (int x = 0; x < b.sx; ++x) cells.push_back({x, y, z});
  return cells;
}

std::string scenario_json(const std::vector<geometry::Cell>& cells) {
  std::ostringstream out;
  out << "{\"name\": \"block\", \"voxels\": [";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    out << (i ? "," : "") << "[" << cells[i].x << "," << cells[i].y << "," << cells[i].z << "]";
  }
  out << "]}";
  return out.str();
}

double seconds(const std::function<void()>& f) {
  const auto start = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Phases {
  double index = 0, grounding = 0, slices = 0, flips = 0, contraction = 0, node_orders = 0,
         workloads = 0, total_order = 0, verify = 0, read_json = 0;
  double full = 0;           // Configuration + compute_build_order without self-verification
  double full_verified = 0;  // Configuration + compute_build_order as the CLI runs it (verified)
};

Phases measure(const Block& block) {
  Phases p;
  const std::vector<geometry::Cell> cells = cells_of(block);
  geometry::Configuration c;
  p.index = seconds([&] { c = geometry::Configuration(cells); });
  p.grounding = seconds([&] { (void)geometry::analyse_grounded_connectivity(c); });
  graphs::SliceGraph s;
  p.slices = seconds([&] { s = graphs::build_slice_graph(c); });
  std::vector<graphs::FlippedEdge> flipped;
  p.flips = seconds([&] { graphs::make_reachable_from_ground(s, flipped); });
  std::vector<graphs::NodeId> node_of_slice;
  graphs::DependencyGraph g;
  p.contraction = seconds([&] { g = graphs::contract_pillars(s, node_of_slice); });
  p.node_orders = seconds([&] { graphs::order_node_voxels(c, s, g); });
  p.workloads = seconds([&] {
    graphs::compute_workloads(g);
    graphs::compute_levels(g);
  });
  std::vector<geometry::VoxelId> order;
  p.total_order = seconds([&] { order = graphs::total_voxel_order(g); });
  p.full = seconds([&] {
    (void)graphs::compute_build_order(geometry::Configuration(cells), {.verify = false});
  });
  p.full_verified =
      seconds([&] { (void)graphs::compute_build_order(geometry::Configuration(cells)); });
  std::vector<geometry::Cell> sequence;
  for (const auto v : order) sequence.push_back(c.cell(v));
  p.verify = seconds([&] {
    if (!graphs::verify_order(c, sequence)) throw std::runtime_error("benchmark order is invalid");
  });
  const std::string text = scenario_json(cells);
  p.read_json = seconds([&] { (void)io::parse_scenario(text, "block.json"); });
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--repeat")
      repeat = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--csv")
      csv = argv[i + 1];
    else {
      std::cerr << "usage: bench_build_order [--repeat R] [--csv FILE]\n";
      return 2;
    }
  }
  // Keep freed memory in the process, so that repeated runs measure the algorithms and not the
  // kernel's first touch of fresh pages (about 10 us per 4 KiB page on the VMs we run on). The
  // first run of each block is reported separately as the cold figure.
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  const std::vector<Block> blocks = {{25, 20, 20}, {50, 50, 40}, {100, 100, 100}};
  std::vector<Phases> best, cold;
  for (const Block& b : blocks) {
    Phases m;
    for (int r = 0; r < repeat; ++r) {
      const Phases p = measure(b);
      if (r == 0) cold.push_back(p);
      if (r == 0 || p.full < m.full) m = p;
    }
    best.push_back(m);
  }

  std::printf(
      "best of %d runs (warm memory), milliseconds; 'full' = Configuration (index) + "
      "compute_build_order\n\n",
      repeat);
  std::printf("%-12s %8s | %7s %7s %7s %7s %7s %7s %7s %7s | %8s %8s %8s | %8s %9s\n", "block",
              "voxels", "index", "ground", "slices", "flips", "contr", "nodeord", "work", "total",
              "full", "ns/voxel", "+verify", "verify", "read JSON");
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "block,voxels,repeat,phase,seconds\n";
  }
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Phases& p = best[i];
    const double n = static_cast<double>(blocks[i].size());
    std::printf(
        "%-12s %8zu | %7.2f %7.2f %7.2f %7.3f %7.3f %7.2f %7.3f %7.2f | %8.2f %8.1f %8.2f | %8.2f "
        "%9.2f\n",
        blocks[i].name().c_str(), blocks[i].size(), p.index * 1e3, p.grounding * 1e3,
        p.slices * 1e3, p.flips * 1e3, p.contraction * 1e3, p.node_orders * 1e3, p.workloads * 1e3,
        p.total_order * 1e3, p.full * 1e3, p.full / n * 1e9, p.full_verified * 1e3, p.verify * 1e3,
        p.read_json * 1e3);
    if (out) {
      const std::pair<const char*, double> rows[] = {{"index", p.index},
                                                     {"grounding", p.grounding},
                                                     {"slice_graph", p.slices},
                                                     {"flips", p.flips},
                                                     {"contraction", p.contraction},
                                                     {"node_orders", p.node_orders},
                                                     {"workloads", p.workloads},
                                                     {"total_order", p.total_order},
                                                     {"full", p.full},
                                                     {"full_verified", p.full_verified},
                                                     {"verify", p.verify},
                                                     {"read_json", p.read_json}};
      for (const auto& [phase, s] : rows) {
        out << blocks[i].name() << "," << blocks[i].size() << "," << repeat << "," << phase << ","
            << s << "\n";
      }
      out << blocks[i].name() << "," << blocks[i].size() << ",1,full_cold," << cold[i].full << "\n";
    }
  }
  std::printf(
      "\nfull pipeline, 10^6 / 10^5 voxels: %.2fx (linear would be 10x; goal: <= 12x); verified: "
      "%.2fx\n",
      best[2].full / best[1].full, best[2].full_verified / best[1].full_verified);
  std::printf("full pipeline for 10^6 voxels: %.3f s, verified %.3f s (goal: <= 1 s on one core)\n",
              best[2].full, best[2].full_verified);
  std::printf("first (cold-memory) run of the full pipeline:");
  for (std::size_t i = 0; i < blocks.size(); ++i)
    std::printf(" %s %.2f ms;", blocks[i].name().c_str(), cold[i].full * 1e3);
  std::printf("\n");
  return 0;
}
