// voxplan: the command-line front end. Thin: it parses arguments, calls the library, prints.
//
//   voxplan order SCENARIO [--json FILE] [--dot FILE] [--slice-dot FILE]
//   voxplan verify-order SCENARIO ORDER_JSON [--samples N] [--seed S]
//   voxplan convert SCENARIO -o OUT
//   voxplan voxelize MESH (--resolution R | --pitch P) [grid and transform options] -o OUT
//   voxplan plan SCENARIO --teams N [--order paper|sorted] [--plan FILE] [--dot FILE] [--seed S]
//   voxplan sweep SCENARIO... --teams A..B --csv FILE [--jobs J] [--shard i/n] [--orders LIST]
//   voxplan deliveries SCENARIO --robots K --tasks M [--seed S] [--plan FILE]
//   voxplan verify-plan SCENARIO PLAN_JSON
//
// SCENARIO is a scenario JSON, a voxel file (.txt Goxel, .binvox, .vox) or a mesh (with the grid
// options of voxelize).
//
// Exit codes: 0 success; 1 the verifier found a fault; 2 bad input or usage (one line on stderr).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "voxplan/geometry/shape_analysis.hpp"
#include "voxplan/graphs/build_order.hpp"
#include "voxplan/io/format_error.hpp"
#include "voxplan/io/graphviz.hpp"
#include "voxplan/io/order_json.hpp"
#include "voxplan/io/plan_json.hpp"
#include "voxplan/io/robot_model_json.hpp"
#include "voxplan/io/scenario_json.hpp"
#include "voxplan/io/target.hpp"
#include "voxplan/io/voxel_formats.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/deliveries/deliveries.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"
#include "voxplan/planning/construction/sweep.hpp"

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
    "  voxplan plan SCENARIO --teams N [--order paper|sorted] [--plan FILE] [--dot FILE] [--seed S]\n"
    "      build the target with N teams (cargo, crane, bolter) following G_C (paper) or the\n"
    "      (z, y, x) order (sorted); prints the build time, the paper's baseline, a lower bound,\n"
    "      and per-role utilisation and waiting; the plan file passes verify-plan\n"
    "  voxplan sweep SCENARIO... --teams A..B --csv FILE [--jobs J] [--shard i/n] [--orders LIST]\n"
    "      build every scenario with A..B teams in both orders (LIST: paper,sorted) on J threads;\n"
    "      one CSV row per build; --shard i/n (0 <= i < n) keeps every n-th build from the i-th\n"
    "  voxplan deliveries SCENARIO --robots K --tasks M [--seed S] [--plan FILE] [--depot-lead L]\n"
    "      K SOLL-Es carry M voxels each from the depot to hand-off stances around the prebuilt\n"
    "      structure (Multi-Label A*, dedicated endpoints); prints makespan and planning figures\n"
    "  voxplan verify-plan SCENARIO PLAN_JSON\n"
    "      check a plan with the independent verifier; exit 1 on the first fault\n"
    "  voxplan voxelize MESH (--resolution R | --pitch P) [--origin X,Y,Z] [--scale S] [--rotate "
    "X,Y,Z]\n"
    "                  [--translate X,Y,Z] [--repair] [--keep grounded] [--quiet] [--timings] -o "
    "OUT\n"
    "      voxelise a closed mesh (.off, .obj, .stl, .ply) exactly; OUT: .json, .txt, .binvox or "
    ".vox\n"
    "plan, sweep, deliveries and verify-plan take --robot-model FILE (docs/robot-model.md)\n"
    "SCENARIO is a scenario JSON, a voxel file (.txt Goxel, .binvox, .vox) or a mesh with the "
    "grid\n"
    "options of voxelize, placed on the base\n";

/// A usage error: reported as one line with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Positional arguments and --options of one command.
struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  /// `valued` options take the next argument as their value; `flags` take none.
  static Arguments parse(int argc, char** argv, int first, const std::vector<std::string>& valued,
                         const std::vector<std::string>& flags = {}) {
    Arguments args;
    for (int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.size() < 2 || a[0] != '-') {
        args.positional.push_back(a);
        continue;
      }
      if (std::find(flags.begin(), flags.end(), a) != flags.end()) {
        args.options[a] = "";
        continue;
      }
      if (std::find(valued.begin(), valued.end(), a) == valued.end())
        throw UsageError("unknown option " + a);
      if (i + 1 >= argc) throw UsageError("option " + a + " needs a value");
      args.options[a] = argv[++i];
    }
    return args;
  }
  bool flag(const std::string& name) const { return options.count(name) != 0; }
  double real(const std::string& name) const {
    const std::string value = *option(name);
    try {
      std::size_t used = 0;
      const double v = std::stod(value, &used);
      if (used != value.size() || !std::isfinite(v)) throw std::invalid_argument("");
      return v;
    } catch (const std::exception&) {
      throw UsageError("option " + name + " needs a number, not '" + value + "'");
    }
  }
  std::array<double, 3> triple(const std::string& name) const {
    const std::string value = *option(name);
    std::array<double, 3> v{};
    std::size_t at = 0;
    for (int k = 0; k < 3; ++k) {
      const std::size_t end = k < 2 ? value.find(',', at) : value.size();
      try {
        if (end == std::string::npos) throw std::invalid_argument("");
        std::size_t used = 0;
        const std::string part = value.substr(at, end - at);
        v[static_cast<std::size_t>(k)] = std::stod(part, &used);
        if (used != part.size() || !std::isfinite(v[static_cast<std::size_t>(k)]))
          throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw UsageError("option " + name + " needs three numbers X,Y,Z, not '" + value + "'");
      }
      at = end + 1;
    }
    return v;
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

/// The options that say how a mesh given as SCENARIO becomes a target.
const std::vector<std::string> kMeshOptions = {"--resolution", "--pitch",     "--origin", "--scale",
                                               "--rotate",     "--translate", "--keep"};
const std::vector<std::string> kMeshFlags = {"--repair"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

io::MeshTargetOptions mesh_options(const Arguments& args) {
  io::MeshTargetOptions o;
  if (args.option("--resolution")) o.resolution = args.real("--resolution");
  if (args.option("--pitch")) o.pitch = args.real("--pitch");
  if (args.option("--origin")) o.origin = args.triple("--origin");
  if (args.option("--scale")) o.transform.scale = args.real("--scale");
  if (args.option("--rotate")) o.transform.rotate_degrees = args.triple("--rotate");
  if (args.option("--translate")) o.transform.translate = args.triple("--translate");
  o.read.repair = args.flag("--repair");
  if (const auto keep = args.option("--keep")) {
    if (*keep != "grounded") throw UsageError("--keep takes 'grounded', not '" + *keep + "'");
    o.keep_grounded_only = true;
  }
  return o;
}

/// A progress bar on stderr, drawn only when stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar(const char* label, bool enabled)
      : label_(label), enabled_(enabled && isatty(STDERR_FILENO)) {}
  ~ProgressBar() {
    if (drawn_) std::fputc('\n', stderr);
  }
  void operator()(double fraction) {
    if (!enabled_) return;
    const int filled = static_cast<int>(fraction * 40);
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_, filled,
                 "########################################", 40 - filled, "",
                 static_cast<int>(fraction * 100));
    std::fflush(stderr);
    drawn_ = true;
  }

 private:
  const char* label_;
  bool enabled_;
  bool drawn_ = false;
};

/// Refuses an output path that names the input file, so a typo never overwrites the user's input.
void refuse_overwrite(const std::string& option, const std::optional<std::string>& out,
                      const std::string& input, const char* what) {
  std::error_code ec;
  if (out && std::filesystem::equivalent(*out, input, ec)) {
    throw UsageError(option + " " + *out + " would overwrite the " + what);
  }
}

/// The -o OUT of commands that write a target: a scenario (.json) or a voxel file.
struct TargetOutput {
  std::string path;
  std::optional<io::VoxelFormat> format;  ///< nullopt: scenario JSON

  static TargetOutput of(const Arguments& args, const std::string& command,
                         const std::string& input, const char* what) {
    const auto out = args.option("-o");
    if (!out) throw UsageError(command + " needs -o OUT");
    TargetOutput result{*out, io::voxel_format_for(*out)};
    if (!result.format && std::filesystem::path(*out).extension() != ".json") {
      throw UsageError("-o " + *out + ": unknown extension (.json, .txt, .binvox, .vox)");
    }
    refuse_overwrite("-o", out, input, what);
    return result;
  }
  void write(const planning::Scenario& scenario) const {
    write_file(path, [&](std::ostream& stream) {
      if (format) {
        const std::vector<geometry::Cell> cells(scenario.target.cells().begin(),
                                                scenario.target.cells().end());
        io::write_voxels(stream, *format, cells, path);
      } else {
        io::write_scenario_json(stream, scenario);
      }
    });
  }
};

int run_voxelize(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("voxelize takes one MESH");
  const std::string& mesh_path = args.positional[0];
  const TargetOutput out = TargetOutput::of(args, "voxelize", mesh_path, "mesh");
  if (!io::is_mesh_file(mesh_path))
    throw UsageError(mesh_path + ": not a mesh file (.off, .obj, .stl, .ply)");

  io::MeshTargetOptions options = mesh_options(args);
  ProgressBar bar("voxelise", !args.flag("--quiet"));
  options.progress = [&bar](double f) { bar(f); };
  const io::MeshTarget target = io::voxelize_mesh_file(mesh_path, options);
  const auto write_start = Clock::now();
  out.write(target.scenario);
  const double write_seconds = seconds_since(write_start);

  const io::MeshReport& r = target.report;
  std::cout << "mesh " << mesh_path << ": " << r.input_vertices << " vertices, " << r.input_faces
            << " faces\n";
  for (const std::string& note : r.notes) std::cout << "note: " << note << "\n";
  for (const std::string& repair : r.repairs) std::cout << "repaired: " << repair << "\n";
  const auto& g = target.grid;
  std::printf("grid: pitch %.17g, origin (%.17g, %.17g, %.17g); target shifted by %d along z\n",
              g.pitch, g.origin[0], g.origin[1], g.origin[2], target.scenario.grid->offset.z);
  std::cout << "voxels: " << target.scenario.target.size() << "\n";
  if (target.floating_voxels > 0) {
    std::cout << "floating: " << target.floating_voxels << " voxels in " << target.floating_parts
              << " parts do not reach the base"
              << (target.dropped_voxels > 0
                      ? " (dropped: --keep grounded)"
                      : " (voxplan order refuses them; --keep grounded drops them)")
              << "\n";
  }
  std::cout << "wrote " << out.path << "\n";
  if (args.flag("--timings")) {
    std::fprintf(stderr, "read: %.3f s\nvalidate: %.3f s\nvoxelise: %.3f s\nwrite: %.3f s\n",
                 r.read_seconds, r.validate_seconds, target.voxelise_seconds, write_seconds);
  }
  return 0;
}

int run_order(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("order takes one SCENARIO");
  for (const char* option : {"--json", "--dot", "--slice-dot"}) {
    refuse_overwrite(option, args.option(option), args.positional[0], "scenario");
  }
  const auto start = Clock::now();
  const planning::Scenario scenario = io::read_target(args.positional[0], mesh_options(args));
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
  const planning::Scenario scenario = io::read_target(args.positional[0], mesh_options(args));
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

int run_deliveries(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("deliveries takes one SCENARIO");
  if (!args.option("--robots") || !args.option("--tasks"))
    throw UsageError("deliveries needs --robots K and --tasks M");
  planning::DeliveryOptions options;
  options.robots = args.number("--robots", 0);
  options.tasks_per_robot = args.number("--tasks", 0);
  options.seed = args.number("--seed", 1);
  options.depot_lead = static_cast<std::int64_t>(args.number("--depot-lead", 8));
  if (options.robots == 0) throw UsageError("--robots must be at least 1");
  if (const auto file = args.option("--robot-model")) options.model = io::read_robot_model(*file);
  const planning::Scenario scenario = io::read_target(args.positional[0], mesh_options(args));
  planning::DeliveryStats stats;
  planning::Plan plan;
  try {
    plan = planning::plan_deliveries(scenario, options, &stats);
  } catch (const planning::IllFormedScenario& e) {
    throw io::FormatError(
        args.positional[0],
        std::string("ill-formed for ") + std::to_string(options.robots) + " robots: " + e.what());
  }
  std::printf(
      "deliveries: %zu robots x %zu tasks on %s (base [%d, %d] - [%d, %d], depot [%d, %d])\n",
      options.robots, options.tasks_per_robot, scenario.name.c_str(), plan.base.min.x,
      plan.base.min.y, plan.base.max.x, plan.base.max.y, plan.depot.x, plan.depot.y);
  std::printf("makespan: %lld steps\nplanning: %.3f s, %zu A* expansions (%.0f expansions/s)\n",
              static_cast<long long>(plan.makespan), stats.planning_seconds, stats.expansions,
              static_cast<double>(stats.expansions) / std::max(stats.planning_seconds, 1e-9));
  if (const auto path = args.option("--plan")) {
    write_file(*path, [&](std::ostream& out) { io::write_plan_json(out, plan); });
    std::cout << "wrote " << *path << "\n";
  }
  return 0;
}

planning::OrderKind order_kind(const Arguments& args) {
  const std::string order = args.option("--order").value_or("paper");
  if (order == "paper") return planning::OrderKind::paper;
  if (order == "sorted") return planning::OrderKind::sorted;
  throw UsageError("--order takes 'paper' or 'sorted', not '" + order + "'");
}

/// Runs a build, turning the library's refusals into one-line input errors naming the scenario.
planning::ConstructionResult build(const std::string& source, const planning::Scenario& scenario,
                                   const planning::ConstructionOptions& options) {
  try {
    return planning::plan_construction(scenario, options);
  } catch (const planning::IllFormedScenario& e) {
    throw io::FormatError(source, std::string("ill-formed for ") + std::to_string(options.teams) +
                                      " teams: " + e.what());
  } catch (const planning::SortedOrderCannotBuild& e) {
    throw io::FormatError(source, e.what());
  }
}

int run_plan(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("plan takes one SCENARIO");
  if (!args.option("--teams")) throw UsageError("plan needs --teams N");
  for (const char* option : {"--plan", "--dot"})
    refuse_overwrite(option, args.option(option), args.positional[0], "scenario");
  planning::ConstructionOptions options;
  options.teams = args.number("--teams", 0);
  if (options.teams == 0) throw UsageError("--teams must be at least 1");
  options.order = order_kind(args);
  options.seed = args.number("--seed", 1);
  options.depot_lead = static_cast<std::int64_t>(args.number("--depot-lead", 8));
  if (const auto file = args.option("--robot-model")) options.model = io::read_robot_model(*file);
  const planning::Scenario scenario = io::read_target(args.positional[0], mesh_options(args));
  const auto result = build(args.positional[0], scenario, options);

  // The paper's baseline: one team on the sorted order, its time divided by the teams.
  std::optional<double> baseline;
  std::string no_baseline;
  if (options.order == planning::OrderKind::sorted && options.teams == 1) {
    baseline = static_cast<double>(result.build_time);
  } else {
    planning::ConstructionOptions single = options;
    single.teams = 1;
    single.order = planning::OrderKind::sorted;
    try {
      baseline = static_cast<double>(planning::plan_construction(scenario, single).build_time) /
                 static_cast<double>(options.teams);
    } catch (const planning::SortedOrderCannotBuild& e) {
      no_baseline = e.what();
    }
  }
  const auto usage = planning::role_usage(result.plan, result.build_time);
  const std::int64_t bound = result.bounds.lower();
  std::printf("scenario %s: %zu voxels, %zu teams, %s order (base [%d, %d] - [%d, %d], depot [%d, %d])\n",
              scenario.name.c_str(), scenario.target.size(), options.teams,
              std::string(planning::to_string(options.order)).c_str(), result.site.base.min.x,
              result.site.base.min.y, result.site.base.max.x, result.site.base.max.y,
              result.site.depot.x, result.site.depot.y);
  std::printf("makespan: %lld steps (last voxel placed; all robots home at %lld)\n",
              static_cast<long long>(result.build_time),
              static_cast<long long>(result.plan.makespan));
  if (baseline) {
    std::printf("baseline: %.1f steps (sorted order, one team, divided by %zu); makespan / baseline %.3f\n",
                *baseline, options.teams, static_cast<double>(result.build_time) / *baseline);
  } else {
    std::printf("baseline: none (%s)\n", no_baseline.c_str());
  }
  std::printf("lower bound: %lld steps (depot %lld, work %lld); makespan / bound %.3f\n",
              static_cast<long long>(bound), static_cast<long long>(result.bounds.depot),
              static_cast<long long>(result.bounds.work),
              bound > 0 ? static_cast<double>(result.build_time) / static_cast<double>(bound) : 1.0);
  const char* roles[] = {"cargo", "crane", "bolter"};
  for (std::size_t r = 0; r < 3; ++r) {
    std::printf("%-6s  busy %5.1f%%  waiting %5.1f%%  at endpoint %5.1f%%\n", roles[r],
                100 * usage[r].busy, 100 * usage[r].waiting,
                100 * (1 - usage[r].busy - usage[r].waiting));
  }
  std::printf("planning: %.3f s, %zu searches (%zu gave up), %zu A* expansions, %zu claims undone\n",
              result.planning_seconds, result.searches, result.failed_searches, result.expansions,
              result.undone_claims);
  std::fflush(stdout);
  if (const auto path = args.option("--plan")) {
    write_file(*path, [&](std::ostream& out) { io::write_plan_json(out, result.plan); });
    std::cout << "wrote " << *path << "\n";
  }
  if (const auto path = args.option("--dot")) {
    const graphs::BuildOrder order = graphs::compute_build_order(scenario.target);
    write_file(*path, [&](std::ostream& out) { io::write_dependency_dot(out, order.graph); });
    std::cout << "wrote " << *path << "\n";
  }
  return 0;
}

/// "A..B" or "N" as an inclusive range.
std::pair<std::size_t, std::size_t> team_range(const std::string& text) {
  const auto dots = text.find("..");
  auto parse = [&](const std::string& part) -> std::size_t {
    std::size_t used = 0;
    try {
      const unsigned long long n = std::stoull(part, &used);
      if (used == part.size() && part[0] != '-' && n >= 1) return n;
    } catch (const std::exception&) {
    }
    throw UsageError("--teams takes N or A..B with 1 <= A <= B, not '" + text + "'");
  };
  const std::size_t a = parse(dots == std::string::npos ? text : text.substr(0, dots));
  const std::size_t b = dots == std::string::npos ? a : parse(text.substr(dots + 2));
  if (a > b) throw UsageError("--teams takes N or A..B with 1 <= A <= B, not '" + text + "'");
  return {a, b};
}

int run_sweep(const Arguments& args) {
  if (args.positional.empty()) throw UsageError("sweep takes one or more SCENARIO files");
  const auto teams = team_range(args.option("--teams").value_or("1..16"));
  const auto csv = args.option("--csv");
  if (!csv) throw UsageError("sweep needs --csv FILE");
  for (const std::string& input : args.positional) refuse_overwrite("--csv", csv, input, "scenario");
  std::size_t shard = 0, shards = 1;
  if (const auto text = args.option("--shard")) {
    const auto slash = text->find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("");
      std::size_t used_i = 0, used_n = 0;
      shard = std::stoull(text->substr(0, slash), &used_i);
      shards = std::stoull(text->substr(slash + 1), &used_n);
      if (used_i != slash || used_n != text->size() - slash - 1 || (*text)[0] == '-' ||
          shards == 0 || shard >= shards)
        throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw UsageError("--shard takes i/n with 0 <= i < n, not '" + *text + "'");
    }
  }
  std::vector<planning::OrderKind> orders;
  const std::string list = args.option("--orders").value_or("paper,sorted");
  for (std::size_t at = 0; at <= list.size();) {
    const std::size_t end = std::min(list.find(',', at), list.size());
    const std::string name = list.substr(at, end - at);
    if (name == "paper") {
      orders.push_back(planning::OrderKind::paper);
    } else if (name == "sorted") {
      orders.push_back(planning::OrderKind::sorted);
    } else {
      throw UsageError("--orders takes paper, sorted or paper,sorted, not '" + list + "'");
    }
    at = end + 1;
  }
  const std::size_t jobs = args.number("--jobs", std::max(1u, std::thread::hardware_concurrency()));
  if (jobs == 0) throw UsageError("--jobs must be at least 1");
  planning::ConstructionOptions options;
  options.seed = args.number("--seed", 1);
  if (const auto file = args.option("--robot-model")) options.model = io::read_robot_model(*file);

  std::vector<planning::Scenario> scenarios;
  for (const std::string& input : args.positional)
    scenarios.push_back(io::read_target(input, mesh_options(args)));
  const auto runs = planning::sweep_runs(scenarios.size(), orders, teams.first, teams.second,
                                         shard, shards);
  const auto started = Clock::now();
  std::vector<planning::SweepResult> results;
  {
    ProgressBar bar("sweep", true);
    results = planning::run_sweep(scenarios, runs, options, jobs, [&](std::size_t done,
                                                                       std::size_t total) {
      bar(static_cast<double>(done) / static_cast<double>(total));
    });
  }
  std::size_t written = 0;
  write_file(*csv, [&](std::ostream& out) {
    out << "scenario,order,teams,makespan,baseline,lower_bound,planning_seconds\n";
    char line[512];
    for (const planning::SweepResult& r : results) {
      if (!r.makespan) continue;
      const std::string baseline = r.baseline ? std::to_string(*r.baseline) : "";
      std::snprintf(line, sizeof line, "%s,%s,%zu,%lld,%s,%lld,%.3f\n",
                    scenarios[r.run.scenario].name.c_str(),
                    std::string(planning::to_string(r.run.order)).c_str(), r.run.teams,
                    static_cast<long long>(*r.makespan), baseline.c_str(),
                    static_cast<long long>(r.lower_bound), r.planning_seconds);
      out << line;
      ++written;
    }
  });
  std::size_t stalled = 0;
  for (const planning::SweepResult& r : results) {
    if (!r.makespan) {
      std::fprintf(stderr, "voxplan: %s %s, %s order, %zu teams: %s\n",
                   r.stalled ? "failed" : "skipped", scenarios[r.run.scenario].name.c_str(),
                   std::string(planning::to_string(r.run.order)).c_str(), r.run.teams,
                   r.error.c_str());
      stalled += r.stalled;
    }
  }
  std::printf("sweep: %zu builds (shard %zu/%zu) on %zu threads in %.2f s; wrote %zu rows to %s\n",
              runs.size(), shard, shards, jobs, seconds_since(started), written, csv->c_str());
  // A stalled build is the planner's fault: the other rows are written, the exit code says so.
  return stalled ? kExitFault : 0;
}

int run_verify_plan(const Arguments& args) {
  if (args.positional.size() != 2) throw UsageError("verify-plan takes SCENARIO and PLAN_JSON");
  const planning::Scenario scenario = io::read_target(args.positional[0], mesh_options(args));
  const planning::Plan plan = io::read_plan(args.positional[1]);
  planning::RobotModel model;
  if (const auto file = args.option("--robot-model")) model = io::read_robot_model(*file);
  const planning::PlanVerdict verdict = planning::verify_plan(scenario, plan, model.soll_e);
  std::cout << "plan: " << plan.robots.size() << " robots, makespan " << plan.makespan << ", "
            << plan.events.size() << " events\n";
  std::cout << (verdict ? "verdict: valid\n" : "verdict: INVALID, " + verdict.message + "\n");
  return verdict ? 0 : kExitFault;
}

int run_convert(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("convert takes one SCENARIO");
  const TargetOutput out = TargetOutput::of(args, "convert", args.positional[0], "input");
  const planning::Scenario scenario = io::read_target(args.positional[0], mesh_options(args));
  out.write(scenario);
  std::cout << "wrote " << out.path << " (" << scenario.target.size() << " voxels)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2)
      throw UsageError(
          "missing command (order, plan, sweep, verify-order, convert, voxelize, deliveries, verify-plan)");
    const std::string command = argv[1];
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "order") {
      return run_order(Arguments::parse(
          argc, argv, 2, with({"--json", "--dot", "--slice-dot"}, kMeshOptions), kMeshFlags));
    }
    if (command == "verify-order") {
      return run_verify_order(
          Arguments::parse(argc, argv, 2, with({"--samples", "--seed"}, kMeshOptions), kMeshFlags));
    }
    if (command == "convert")
      return run_convert(Arguments::parse(argc, argv, 2, with({"-o"}, kMeshOptions), kMeshFlags));
    if (command == "deliveries") {
      return run_deliveries(Arguments::parse(
          argc, argv, 2,
          with({"--robots", "--tasks", "--seed", "--plan", "--depot-lead", "--robot-model"},
               kMeshOptions),
          kMeshFlags));
    }
    if (command == "plan") {
      return run_plan(Arguments::parse(
          argc, argv, 2,
          with({"--teams", "--order", "--seed", "--plan", "--dot", "--depot-lead", "--robot-model"},
               kMeshOptions),
          kMeshFlags));
    }
    if (command == "sweep") {
      return run_sweep(Arguments::parse(
          argc, argv, 2, with({"--teams", "--csv", "--jobs", "--shard", "--orders", "--seed", "--robot-model"},
               kMeshOptions),
          kMeshFlags));
    }
    if (command == "verify-plan")
      return run_verify_plan(
          Arguments::parse(argc, argv, 2, with({"--robot-model"}, kMeshOptions), kMeshFlags));
    if (command == "voxelize") {
      return run_voxelize(Arguments::parse(argc, argv, 2, with({"-o"}, kMeshOptions),
                                           with({"--quiet", "--timings"}, kMeshFlags)));
    }
    throw UsageError("unknown command '" + command +
                     "' (order, plan, sweep, verify-order, convert, voxelize, deliveries, verify-plan)");
  } catch (const UsageError& e) {
    std::cerr << "voxplan: " << e.what() << " (see voxplan --help)\n";
  } catch (const io::FormatError& e) {
    std::cerr << "voxplan: " << e.what() << "\n";
  } catch (const graphs::UnbuildableConfiguration& e) {
    std::cerr << "voxplan: " << e.what() << "\n";
  } catch (const planning::BuildStalled& e) {
    std::cerr << "voxplan: error: " << e.what() << "\n";
    return kExitFault;  // the planner's limitation, not bad input
  } catch (const std::bad_alloc&) {
    std::cerr << "voxplan: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "voxplan: error: " << e.what() << "\n";
  }
  return kExitBadInput;
}
