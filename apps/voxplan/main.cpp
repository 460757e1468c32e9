// voxplan: the command-line front end. Thin: it parses arguments, calls the library, prints.
//
//   voxplan order SCENARIO [--json FILE] [--dot FILE] [--slice-dot FILE]
//   voxplan verify-order SCENARIO ORDER_JSON [--samples N] [--seed S]
//   voxplan convert SCENARIO -o OUT
//
// SCENARIO is a scenario JSON or a voxel file (.txt Goxel, .binvox, .vox).
//
// Exit codes: 0 success; 1 the verifier found a fault; 2 bad input or usage (one line on stderr).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "voxplan/geometry/shape_analysis.hpp"
#include "voxplan/graphs/build_order.hpp"
#include "voxplan/io/format_error.hpp"
#include "voxplan/io/graphviz.hpp"
#include "voxplan/io/order_json.hpp"
#include "voxplan/io/scenario_json.hpp"
#include "voxplan/io/target.hpp"
#include "voxplan/io/voxel_formats.hpp"

namespace {

using namespace voxplan;
using Clock = std::chrono::steady_clock;

constexpr int kExitFault = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kUsage =
    "usage:\n"
    "  voxplan order SCENARIO [--json FILE] [--dot FILE] [--slice-dot FILE]\n"
    "      compute G_C and a build order; print a summary; write the order JSON and DOT files\n"
    "  voxplan verify-order SCENARIO ORDER_JSON [--samples N] [--seed S]\n"
    "      check an order file: its full order, and when it has nodes, every interleaving they\n"
    "      allow (exactly) plus N random interleavings (default 100, seed 1)\n"
    "  voxplan convert SCENARIO -o OUT\n"
    "      write the target as OUT: .json scenario, .txt Goxel, .binvox or .vox\n"
    "SCENARIO is a scenario JSON or a voxel file (.txt Goxel, .binvox, .vox), placed on the base\n";

/// A usage error: reported as one line with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Positional arguments and --options of one command.
struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  static Arguments parse(int argc, char** argv, int first, const std::vector<std::string>& known) {
    Arguments args;
    for (int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.size() < 2 || a[0] != '-') {
        args.positional.push_back(a);
        continue;
      }
      if (std::find(known.begin(), known.end(), a) == known.end())
        throw UsageError("unknown option " + a);
      if (i + 1 >= argc) throw UsageError("option " + a + " needs a value");
      args.options[a] = argv[++i];
    }
    return args;
  }
  std::optional<std::string> option(const std::string& name) const {
    const auto it = options.find(name);
    return it == options.end() ? std::nullopt : std::optional(it->second);
  }
  std::uint64_t number(const std::string& name, std::uint64_t fallback) const {
    const auto value = option(name);
    if (!value) return fallback;
    try {
      std::size_t used = 0;
      const unsigned long long n = std::stoull(*value, &used);
      if (used != value->size() || (*value)[0] == '-') throw std::invalid_argument("");
      return n;
    } catch (const std::exception&) {
      throw UsageError("option " + name + " needs a non-negative integer, not '" + *value + "'");
    }
  }
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Writes a file atomically: to a temporary beside it, then renamed, so a failure never leaves a
/// truncated file in place of a good one. @throws io::FormatError if it cannot be written.
void write_file(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temporary = path + ".tmp";
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw io::FormatError(path, "cannot open for writing");
    write(out);
    out.flush();
    if (!out) throw io::FormatError(path, "cannot write");
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw io::FormatError(path, "cannot write: " + ec.message());
  }
}

int run_order(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("order takes one SCENARIO");
  for (const char* option : {"--json", "--dot", "--slice-dot"}) {
    std::error_code ec;
    const auto path = args.option(option);
    if (path && std::filesystem::equivalent(*path, args.positional[0], ec)) {
      throw UsageError(std::string(option) + " " + *path + " would overwrite the scenario");
    }
  }
  const auto start = Clock::now();
  const planning::Scenario scenario = io::read_target(args.positional[0]);
  const double read_seconds = seconds_since(start);

  const auto plan_start = Clock::now();
  const graphs::BuildOrder build = graphs::compute_build_order(scenario.target);
  const double order_seconds = seconds_since(plan_start);
  const auto shape_start = Clock::now();
  const geometry::ShapeAnalysis shape = geometry::analyse_shape(scenario.target);
  const double shape_seconds = seconds_since(shape_start);

  std::cout << "scenario " << scenario.name << ": " << scenario.target.size() << " voxels\n"
            << "slice graph: " << boost::num_vertices(build.slices.graph) << " nodes, "
            << boost::num_edges(build.slices.graph) << " edges; flips: " << build.flipped.size()
            << "\n"
            << "G_C: " << boost::num_vertices(build.graph) << " nodes, "
            << boost::num_edges(build.graph) << " edges\n"
            << "holes: " << shape.sealed_cavities << " sealed cavities (" << shape.cavity_cells
            << " cells), " << shape.through_holes
            << " through-holes; overhangs: " << shape.overhangs.size() << "\n";
  std::printf(
      "time: %.3f ms to order (verified), %.3f ms to analyse holes, %.3f ms to read the scenario\n",
      order_seconds * 1e3, shape_seconds * 1e3, read_seconds * 1e3);
  std::fflush(stdout);

  if (const auto path = args.option("--json")) {
    write_file(*path,
               [&](std::ostream& out) { io::write_order_json(out, scenario.target, build); });
    std::cout << "wrote " << *path << "\n";
  }
  if (const auto path = args.option("--dot")) {
    write_file(*path, [&](std::ostream& out) { io::write_dependency_dot(out, build.graph); });
    std::cout << "wrote " << *path << "\n";
  }
  if (const auto path = args.option("--slice-dot")) {
    write_file(*path, [&](std::ostream& out) { io::write_slice_dot(out, build); });
    std::cout << "wrote " << *path << "\n";
  }
  return 0;
}

int run_verify_order(const Arguments& args) {
  if (args.positional.size() != 2) throw UsageError("verify-order takes SCENARIO and ORDER_JSON");
  const std::uint64_t samples = args.number("--samples", 100);
  const std::uint64_t seed = args.number("--seed", 1);
  const planning::Scenario scenario = io::read_target(args.positional[0]);
  const io::OrderFile file = io::read_order(args.positional[1]);

  auto report = [](const std::string& what, const graphs::OrderVerdict& verdict) {
    if (verdict) {
      std::cout << what << ": valid\n";
    } else {
      std::cout << what << ": INVALID, " << graphs::to_string(verdict.fault) << " at "
                << verdict.message << "\n";
    }
    return static_cast<bool>(verdict);
  };
  bool valid = report("order (" + std::to_string(file.order.size()) + " placements)",
                      graphs::verify_order(scenario.target, file.order));
  if (file.has_nodes) {
    const bool dag = report("nodes (" + std::to_string(file.nodes.size()) + ", every interleaving)",
                            graphs::verify_all_interleavings(scenario.target, file.nodes));
    valid = valid && dag;
    if (dag) {
      for (std::uint64_t k = 0; k < samples && valid; ++k) {
        const auto sequence = graphs::random_interleaving(file.nodes, seed + k);
        if (const auto verdict = graphs::verify_order(scenario.target, sequence); !verdict) {
          valid = report("random interleaving " + std::to_string(k), verdict);
        }
      }
      if (valid) std::cout << samples << " random interleavings (seed " << seed << "): valid\n";
    }
  }
  std::cout << (valid ? "verdict: valid\n" : "verdict: INVALID\n");
  return valid ? 0 : kExitFault;
}

int run_convert(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("convert takes one SCENARIO");
  const auto out = args.option("-o");
  if (!out) throw UsageError("convert needs -o OUT");
  const auto format = io::voxel_format_for(*out);
  if (!format && std::filesystem::path(*out).extension() != ".json") {
    throw UsageError("-o " + *out + ": unknown extension (.json, .txt, .binvox, .vox)");
  }
  std::error_code ec;
  if (std::filesystem::equivalent(*out, args.positional[0], ec)) {
    throw UsageError("-o " + *out + " would overwrite the input");
  }
  const planning::Scenario scenario = io::read_target(args.positional[0]);
  const std::vector<geometry::Cell> cells(scenario.target.cells().begin(),
                                          scenario.target.cells().end());
  write_file(*out, [&](std::ostream& stream) {
    if (format) {
      io::write_voxels(stream, *format, cells, *out);
    } else {
      io::write_scenario_json(stream, scenario);
    }
  });
  std::cout << "wrote " << *out << " (" << cells.size() << " voxels)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw UsageError("missing command (order, verify-order, convert)");
    const std::string command = argv[1];
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "order") {
      return run_order(Arguments::parse(argc, argv, 2, {"--json", "--dot", "--slice-dot"}));
    }
    if (command == "verify-order") {
      return run_verify_order(Arguments::parse(argc, argv, 2, {"--samples", "--seed"}));
    }
    if (command == "convert") return run_convert(Arguments::parse(argc, argv, 2, {"-o"}));
    throw UsageError("unknown command '" + command + "' (order, verify-order, convert)");
  } catch (const UsageError& e) {
    std::cerr << "voxplan: " << e.what() << " (see voxplan --help)\n";
  } catch (const io::FormatError& e) {
    std::cerr << "voxplan: " << e.what() << "\n";
  } catch (const graphs::UnbuildableConfiguration& e) {
    std::cerr << "voxplan: " << e.what() << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << "voxplan: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "voxplan: error: " << e.what() << "\n";
  }
  return kExitBadInput;
}
