// voxplan: the command-line front end. Thin: it parses arguments (CLI11), calls the library,
// prints. `voxplan --help` and `voxplan COMMAND --help` print the usage; there is no other copy of
// it.
//
// Exit codes: 0 success; 1 the verifier found a fault, or the planner could not finish a build;
// 2 bad input or usage (one line on stderr).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "voxplan/geometry/shape_analysis.hpp"
#include "voxplan/graphs/build_order.hpp"
#include "voxplan/io/faults_json.hpp"
#include "voxplan/io/format_error.hpp"
#include "voxplan/io/graphviz.hpp"
#include "voxplan/io/order_json.hpp"
#include "voxplan/io/plan_json.hpp"
#include "voxplan/io/plan_view.hpp"
#include "voxplan/io/robot_model_json.hpp"
#include "voxplan/io/scenario_json.hpp"
#include "voxplan/io/sweep_csv.hpp"
#include "voxplan/io/target.hpp"
#include "voxplan/io/voxel_formats.hpp"
#include "voxplan/io/voxel_mesh.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/construction/sweep.hpp"
#include "voxplan/planning/deliveries/deliveries.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace {

using namespace voxplan;
using Clock = std::chrono::steady_clock;

constexpr int kExitFault = 1;
constexpr int kExitBadInput = 2;

/// A usage error found after parsing: reported as one line with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// --- Validators -----------------------------------------------------------------------------

/// A finite number (CLI11 would take "inf" and "nan").
const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      double value = 0;
      if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value))
        return "needs a finite number, not '" + text + "'";
      return {};
    },
    "FINITE");

/// A positive finite number.
const CLI::Validator kPositive(
    [](std::string& text) -> std::string {
      double value = 0;
      if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || !(value > 0))
        return "needs a positive number, not '" + text + "'";
      return {};
    },
    "POSITIVE");

/// "N" or "A..B" with 1 <= A <= B <= `max`, or nullopt.
std::optional<std::pair<std::size_t, std::size_t>> parse_range(const std::string& text,
                                                               std::size_t max) {
  const auto dots = text.find("..");
  auto number = [&](const std::string& part) -> std::optional<std::size_t> {
    std::size_t value = 0;
    if (part.empty() || part[0] == '-' || !CLI::detail::lexical_cast(part, value) || value < 1 ||
        value > max)
      return std::nullopt;
    return value;
  };
  const auto a = number(dots == std::string::npos ? text : text.substr(0, dots));
  const auto b = dots == std::string::npos ? a : number(text.substr(dots + 2));
  if (!a || !b || *a > *b) return std::nullopt;
  return std::pair{*a, *b};
}

/// "i/n" with 0 <= i < n, or nullopt.
std::optional<std::pair<std::size_t, std::size_t>> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t i = 0, n = 0;
  if (slash == std::string::npos || text[0] == '-' ||
      !CLI::detail::lexical_cast(text.substr(0, slash), i) ||
      !CLI::detail::lexical_cast(text.substr(slash + 1), n) || n == 0 || i >= n)
    return std::nullopt;
  return std::pair{i, n};
}

// Limits of what the options may ask for: beyond them the numbers mean a typo, not a plan.
constexpr std::size_t kMaxTeams = 1000;
constexpr std::size_t kMaxRobots = 3000;
constexpr std::size_t kMaxJobs = 256;

// --- Files ----------------------------------------------------------------------------------

/// Writes a file atomically: to a temporary beside it, then renamed, so a failure never leaves a
/// truncated file in place of a good one. @throws io::FormatError if it cannot be written.
void write_file(const std::string& path, const std::function<void(std::ostream&)>& write) {
  // The file is replaced by a rename: a symlink, a FIFO or a device there would be replaced by a
  // regular file, so anything but a regular file (or nothing) is refused before any work.
  std::error_code status_error;
  const auto status = std::filesystem::symlink_status(path, status_error);
  if (!status_error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw io::FormatError(path, std::filesystem::is_symlink(status)
                                    ? "is a symbolic link; give the file it points to"
                                    : "is not a regular file; refusing to replace it");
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

/// Refuses an output path that names an input file, so a typo never overwrites the user's input.
void refuse_overwrite(const std::string& option, const std::string& out, const std::string& input,
                      const char* what) {
  std::error_code ec;
  if (!out.empty() && std::filesystem::equivalent(out, input, ec))
    throw UsageError(option + " " + out + " would overwrite the " + what);
}

/// The built viewer page (viewer/, docs/viewer.md): $VOXPLAN_VIEWER if set, else the one
/// installed beside this program (PREFIX/share/voxplan/viewer/index.html for PREFIX/bin/voxplan),
/// else the build tree's. Read before any planning, so a missing viewer costs no work.
/// @throws UsageError if there is none.
struct ViewerPage {
  std::string path;
  std::string text;

  static ViewerPage find() {
    std::vector<std::filesystem::path> candidates;
    if (const char* given = std::getenv("VOXPLAN_VIEWER"); given != nullptr && *given != '\0') {
      candidates.emplace_back(given);
    } else {
      std::error_code ec;
      const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
      if (!ec)
        candidates.push_back(self.parent_path().parent_path() / "share" / "voxplan" / "viewer" /
                             "index.html");
#ifdef VOXPLAN_VIEWER_BUILD_PAGE
      candidates.emplace_back(VOXPLAN_VIEWER_BUILD_PAGE);
#endif
    }
    for (const auto& candidate : candidates) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(candidate, ec))
        return {candidate.string(), io::read_text_file(candidate.string())};
    }
    std::string tried;
    for (const auto& candidate : candidates)
      tried += (tried.empty() ? "" : ", ") + candidate.string();
    throw UsageError("the viewer page is not built or installed (looked for " + tried +
                     "; build it with npm in viewer/, see README, or set VOXPLAN_VIEWER)");
  }
};

// --- Ctrl-C ----------------------------------------------------------------------------------

/// Set by the first Ctrl-C: long calls stop at their next progress report (voxplan::Cancelled),
/// before anything is written; a second Ctrl-C ends the program at once.
std::atomic<bool> interrupted{false};

extern "C" void on_interrupt(int) {
  if (interrupted.exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

/// Throws voxplan::Cancelled once Ctrl-C was pressed.
void stop_if_interrupted() {
  if (interrupted) throw Cancelled("interrupted (Ctrl-C); nothing was written");
}

/// Progress on stderr. On a terminal, a bar redrawn at most ten times a second; otherwise (a log
/// file, a batch job's output) one line every `log_every` seconds once a call has run that long,
/// so short calls print nothing. Both give the time elapsed and the time to go, estimated from the
/// fraction done so far.
class ProgressBar {
 public:
  static constexpr double kProgressLogSeconds = 30;
  ProgressBar(const char* label, bool enabled, double log_every = kProgressLogSeconds)
      : label_(label),
        enabled_(enabled),
        log_every_(log_every),
        terminal_(isatty(STDERR_FILENO) != 0),
        started_(std::chrono::steady_clock::now()) {}
  ~ProgressBar() { finish(); }
  /// Ends the bar's line (the next output starts on a line of its own).
  void finish() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  /// `done` of `total` (voxels claimed, builds run); also the point where a long call notices
  /// Ctrl-C (stop_if_interrupted).
  void operator()(std::size_t done, std::size_t total, const char* unit) {
    report(static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(1, total)), done,
           total, unit);
  }
  void operator()(double fraction) { report(fraction, 0, 0, nullptr); }

 private:
  void report(double fraction, std::size_t done, std::size_t total, const char* unit) {
    stop_if_interrupted();
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    if (terminal_) {
      if (drawn_ && fraction < 1 && now - last_ < std::chrono::milliseconds(100)) return;
      last_ = now;
    } else {
      if (elapsed < logged_ + log_every_ || fraction >= 1) return;
      logged_ = elapsed;
    }
    char to_go[64] = "";
    if (fraction > 0.02 && fraction < 1)
      std::snprintf(to_go, sizeof to_go, ", about %.0f s to go",
                    elapsed * (1 - fraction) / fraction);
    if (terminal_) {
      const int filled = static_cast<int>(fraction * 40);
      std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%  %.0f s%s ", label_, filled,
                   "########################################", 40 - filled, "",
                   static_cast<int>(fraction * 100), elapsed, to_go);
      drawn_ = true;
    } else {
      char counts[96] = "";
      if (unit) std::snprintf(counts, sizeof counts, " (%zu of %zu %s)", done, total, unit);
      std::fprintf(stderr, "%s: %d%%%s, %.0f s%s\n", label_, static_cast<int>(fraction * 100),
                   counts, elapsed, to_go);
    }
    std::fflush(stderr);
  }

  const char* label_;
  bool enabled_;
  double log_every_;
  bool terminal_;
  bool drawn_ = false;
  double logged_ = 0;  // elapsed seconds at the last line written (not on a terminal)
  std::chrono::steady_clock::time_point started_, last_;
};

// --- Option groups shared by several commands -----------------------------------------------

/// The names (to_string, found by the value's namespace) of every value in `values`, for CLI11's
/// IsMember.
template <class Values>
std::vector<std::string> names_of(const Values& values) {
  std::vector<std::string> names;
  for (const auto value : values) names.emplace_back(to_string(value));
  return names;
}

/// Where and how a command writes its plan JSON: `--plan FILE` and `--plan-poses`.
struct PlanFileOptions {
  std::string path;
  std::string poses = std::string(io::to_string(io::PoseEncoding::automatic));

  void add_to(CLI::App& command, const std::string& what) {
    command.add_option("--plan", path, what);
    command
        .add_option("--plan-poses", poses,
                    "steps: a pose per robot and step; runs: a pose per change (\"pose_runs\"); "
                    "auto: runs above " +
                        std::to_string(io::kPoseStepsWrittenEveryStep) +
                        " robot steps (docs/robot-model.md, \"Plan JSON\")")
        ->check(CLI::IsMember(names_of(io::kPoseEncodings)))
        ->capture_default_str();
  }
  /// Writes `plan` to `path` (if given) and says so, naming the encoding when it is runs.
  void write(const planning::Plan& plan) const {
    if (path.empty()) return;
    const io::PoseEncoding encoding =
        io::resolve(io::pose_encoding_named(poses).value_or(io::PoseEncoding::automatic), plan);
    write_file(path, [&](std::ostream& out) { io::write_plan_json(out, plan, encoding); });
    std::cout << "wrote " << path
              << (encoding == io::PoseEncoding::runs ? " (poses as runs: \"pose_runs\")" : "")
              << "\n";
  }
};

/// How a mesh given as SCENARIO (or MESH) becomes a target: the grid and the transform.
struct MeshOptions {
  double resolution = 0, pitch = 0, scale = 1;
  std::uint64_t max_grid_cells = geometry::VoxelizeOptions{}.max_grid_cells;
  std::vector<double> origin, rotate, translate;
  bool repair = false;
  std::string keep, up = "z";
  CLI::Option* resolution_option = nullptr;
  CLI::Option* pitch_option = nullptr;

  void add_to(CLI::App& command) {
    CLI::Option_group* group = command.add_option_group(
        "mesh grid", "how a mesh (.off, .obj, .stl, .ply) becomes a target (docs/formats.md)");
    resolution_option =
        group
            ->add_option("--resolution", resolution,
                         "cells along the mesh's longest side: pitch = longest side / R")
            ->check(kPositive);
    pitch_option = group->add_option("--pitch", pitch, "the grid's cell size, in mesh units")
                       ->check(kPositive)
                       ->excludes(resolution_option);
    group->add_option("--origin", origin, "grid origin X,Y,Z (default: the mesh's minimum corner)")
        ->delimiter(',')
        ->expected(3)
        ->check(kFinite);
    group
        ->add_option("--up", up,
                     "the mesh's up axis: y turns a y-up mesh (CGAL's and Stanford's meshes, many "
                     "game formats) to stand on the base, before the transforms below")
        ->check(CLI::IsMember({"y", "z"}))
        ->capture_default_str();
    group->add_option("--scale", scale, "scale the mesh by S first")->check(kFinite);
    group->add_option("--rotate", rotate, "then rotate it by X,Y,Z degrees about the axes")
        ->delimiter(',')
        ->expected(3)
        ->check(kFinite);
    group->add_option("--translate", translate, "then translate it by X,Y,Z")
        ->delimiter(',')
        ->expected(3)
        ->check(kFinite);
    group
        ->add_option("--max-grid-cells", max_grid_cells,
                     "refuse a grid over the mesh with more cells than this (columns x layers)")
        ->capture_default_str()
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
    group->add_flag("--repair", repair,
                    "repair what CGAL can (borders, orientation, degenerate faces) and list it");
    group->add_option("--keep", keep, "'grounded': drop voxels not connected to the base")
        ->check(CLI::IsMember({"grounded"}));
  }

  io::MeshTargetOptions options() const {
    io::MeshTargetOptions o;
    if (resolution_option->count() > 0) o.resolution = resolution;
    if (pitch_option->count() > 0) o.pitch = pitch;
    if (!origin.empty()) o.origin = {origin[0], origin[1], origin[2]};
    o.up = up == "y" ? io::UpAxis::y : io::UpAxis::z;
    o.max_grid_cells = max_grid_cells;
    o.transform.scale = scale;
    if (!rotate.empty()) o.transform.rotate_degrees = {rotate[0], rotate[1], rotate[2]};
    if (!translate.empty()) o.transform.translate = {translate[0], translate[1], translate[2]};
    o.read.repair = repair;
    o.keep_grounded_only = keep == "grounded";
    return o;
  }

  /// Reads SCENARIO with these options; a mesh's missing grid option is named by its flags.
  planning::Scenario read(const std::string& path) const {
    if (io::is_mesh_file(path) && resolution_option->count() + pitch_option->count() == 0)
      throw UsageError(path + ": a mesh needs --resolution R or --pitch P");
    return io::read_target(path, options());
  }
};

/// --robot-model FILE.
struct ModelOption {
  std::string path;
  void add_to(CLI::App& command) {
    command
        .add_option("--robot-model", path,
                    "robot timings and stance kinds (JSON, docs/robot-model.md; default: the "
                    "built-in model, as in examples/robot_model.json)")
        ->check(CLI::ExistingFile);
  }
  planning::RobotModel read() const {
    return path.empty() ? planning::RobotModel{} : io::read_robot_model(path);
  }
};

/// The planner refusing a scenario, as a one-line input error naming the file.
template <class Run>
auto refusing_as_input_error(const std::string& source, const std::string& robots, Run&& run) {
  try {
    return run();
  } catch (const planning::IllFormedScenario& e) {
    throw io::FormatError(source, "ill-formed for " + robots + ": " + e.what());
  } catch (const planning::SortedOrderCannotBuild& e) {
    throw io::FormatError(source, e.what());
  }
}

/// "[x, y]" or "[x, y], [x, y], ..." for the summaries.
std::string depots_text(const std::vector<planning::BaseCell>& depots) {
  std::string text;
  for (const planning::BaseCell& d : depots)
    text += (text.empty() ? "[" : ", [") + std::to_string(d.x) + ", " + std::to_string(d.y) + "]";
  return text;
}

/// The SCENARIO positional of every command.
constexpr const char* kScenarioHelp =
    "a scenario JSON, a voxel file (.txt Goxel, .binvox, .vox) or a mesh (.off, .obj, .stl, .ply, "
    "with the mesh grid options)";

// --- Commands -------------------------------------------------------------------------------

/// `--slice-seed`: where the paper order's BFS starts in each slice.
void add_slice_seed_option(CLI::App& command, std::string& slice_seed) {
  command
      .add_option("--slice-seed", slice_seed,
                  "where the paper order's BFS starts in each slice: first (the lowest in (y, x), "
                  "a corner), central (its centre, longer fronts for more teams) or auto: central "
                  "for slices of " +
                      std::to_string(graphs::kCentralSeedVoxels) +
                      " voxels or more, and for a build only with 2 depots or more "
                      "(docs/algorithms.md, \"Where a slice's BFS starts\")")
      ->check(CLI::IsMember(names_of(graphs::kSliceSeeds)))
      ->capture_default_str();
}

struct OrderCommand {
  std::string scenario, json, dot, slice_dot;
  std::string slice_seed{to_string(graphs::SliceSeed::automatic)};
  MeshOptions mesh;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c =
        app.add_subcommand("order", "compute G_C and a build order (§III.A-B); write JSON and DOT");
    c->add_option("SCENARIO", scenario, kScenarioHelp)->required();
    c->add_option("--json", json, "write the order JSON (docs/formats.md)");
    c->add_option("--dot", dot, "write G_C as GraphViz DOT");
    c->add_option("--slice-dot", slice_dot, "write the slice graph (before flips) as DOT");
    add_slice_seed_option(*c, slice_seed);
    mesh.add_to(*c);
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() const {
    for (const auto& [option, path] :
         {std::pair{"--json", json}, {"--dot", dot}, {"--slice-dot", slice_dot}})
      refuse_overwrite(option, path, scenario, "scenario");
    const auto start = Clock::now();
    const planning::Scenario target = mesh.read(scenario);
    const double read_seconds = seconds_since(start);

    const auto plan_start = Clock::now();
    const graphs::BuildOrder build =
        graphs::compute_build_order(target.target, {.seed = *graphs::slice_seed_named(slice_seed)});
    const double order_seconds = seconds_since(plan_start);
    const auto shape_start = Clock::now();
    const geometry::ShapeAnalysis shape = geometry::analyse_shape(target.target);
    const double shape_seconds = seconds_since(shape_start);

    std::cout << "scenario " << target.name << ": " << target.target.size() << " voxels\n"
              << "slice graph: " << boost::num_vertices(build.slices.graph) << " nodes, "
              << boost::num_edges(build.slices.graph) << " edges; flips: " << build.flipped.size()
              << "\n"
              << "G_C: " << boost::num_vertices(build.graph) << " nodes, "
              << boost::num_edges(build.graph) << " edges\n"
              << "holes: " << shape.sealed_cavities << " sealed cavities (" << shape.cavity_cells
              << " cells), " << shape.through_holes
              << " through-holes; overhangs: " << shape.overhangs.size() << "\n";
    std::printf(
        "time: %.3f ms to order (verified), %.3f ms to analyse holes, %.3f ms to read the "
        "scenario\n",
        order_seconds * 1e3, shape_seconds * 1e3, read_seconds * 1e3);
    std::fflush(stdout);
    write_if(json, [&](std::ostream& out) { io::write_order_json(out, target.target, build); });
    write_if(dot, [&](std::ostream& out) { io::write_dependency_dot(out, build.graph); });
    write_if(slice_dot, [&](std::ostream& out) { io::write_slice_dot(out, build); });
    return 0;
  }

  static void write_if(const std::string& path, const std::function<void(std::ostream&)>& write) {
    if (path.empty()) return;
    write_file(path, write);
    std::cout << "wrote " << path << "\n";
  }
};

struct VerifyOrderCommand {
  std::string scenario, order;
  std::uint64_t samples = 100, seed = 1;
  MeshOptions mesh;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c =
        app.add_subcommand("verify-order", "check an order file with the independent verifier");
    c->add_option("SCENARIO", scenario, kScenarioHelp)->required();
    c->add_option("ORDER_JSON", order, "the order file (voxplan order --json)")->required();
    c->add_option("--samples", samples, "random interleavings to check")
        ->capture_default_str()
        ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{10'000'000}));
    c->add_option("--seed", seed, "seed of the first random interleaving")->capture_default_str();
    mesh.add_to(*c);
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() const {
    const planning::Scenario target = mesh.read(scenario);
    const io::OrderFile file = io::read_order(order);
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
                        graphs::verify_order(target.target, file.order));
    if (file.has_nodes) {
      const bool dag =
          report("nodes (" + std::to_string(file.nodes.size()) + ", every interleaving)",
                 graphs::verify_all_interleavings(target.target, file.nodes));
      valid = valid && dag;
      if (dag) {
        for (std::uint64_t k = 0; k < samples && valid; ++k) {
          const auto sequence = graphs::random_interleaving(file.nodes, seed + k);
          if (const auto verdict = graphs::verify_order(target.target, sequence); !verdict)
            valid = report("random interleaving " + std::to_string(k), verdict);
        }
        if (valid) std::cout << samples << " random interleavings (seed " << seed << "): valid\n";
      }
    }
    std::cout << (valid ? "verdict: valid\n" : "verdict: INVALID\n");
    return valid ? 0 : kExitFault;
  }
};

/// The -o OUT of commands that write a target: a scenario (.json) or a voxel file.
struct TargetOutput {
  std::string path;

  void add_to(CLI::App& command) {
    command
        .add_option("-o,--output", path,
                    "the file to write: .json scenario, .txt Goxel, "
                    ".binvox or .vox")
        ->required()
        ->check(CLI::Validator(
            [](std::string& out) -> std::string {
              if (io::voxel_format_for(out) || std::filesystem::path(out).extension() == ".json")
                return {};
              return "unknown extension (.json, .txt, .binvox, .vox)";
            },
            "FILE"));
  }
  void write(const planning::Scenario& scenario) const {
    const auto format = io::voxel_format_for(path);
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

struct ConvertCommand {
  std::string scenario, out, colour = "none", plan_path;
  MeshOptions mesh;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c = app.add_subcommand(
        "convert", "write the target as a scenario JSON, a voxel file or a mesh (back into CAD)");
    c->add_option("SCENARIO", scenario, kScenarioHelp)->required();
    c->add_option("-o,--output", out,
                  "the file to write: .json scenario, .txt Goxel, .binvox, .vox, or a mesh of the "
                  "voxels' surface: .obj (+ .mtl, a material per group), .ply (vertex colours), "
                  ".stl; meshes are in the units of the mesh the target came from")
        ->required()
        ->check(CLI::Validator(
            [](std::string& path) -> std::string {
              if (io::voxel_format_for(path) || io::voxel_mesh_format_for(path) ||
                  std::filesystem::path(path).extension() == ".json")
                return {};
              return "unknown extension (.json, .txt, .binvox, .vox, .obj, .ply, .stl)";
            },
            "FILE"));
    c->add_option("--colour", colour,
                  "colour the voxels by G_C node or level, or by the team or build step of "
                  "--plan (meshes, Goxel and .vox carry colours)")
        ->check(CLI::IsMember({"none", "node", "level", "team", "step"}))
        ->capture_default_str();
    c->add_option("--plan", plan_path, "the plan whose teams and steps --colour team|step shows");
    mesh.add_to(*c);
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() const {
    refuse_overwrite("-o", out, scenario, "input");
    const bool by_plan = colour == "team" || colour == "step";
    if (by_plan && plan_path.empty()) throw UsageError("--colour " + colour + " needs --plan");
    const planning::Scenario target = mesh.read(scenario);
    std::optional<graphs::BuildOrder> order;
    if (colour == "node" || colour == "level") order = graphs::compute_build_order(target.target);
    std::optional<planning::Plan> plan;
    if (by_plan) plan = io::read_plan(plan_path);
    const io::VoxelColouring by = colour == "node"    ? io::VoxelColouring::node
                                  : colour == "level" ? io::VoxelColouring::level
                                  : colour == "team"  ? io::VoxelColouring::team
                                  : colour == "step"  ? io::VoxelColouring::step
                                                      : io::VoxelColouring::none;
    const io::VoxelGroups groups =
        io::voxel_groups(target.target, by, order ? &*order : nullptr, plan ? &*plan : nullptr);
    const std::vector<geometry::Cell> cells(target.target.cells().begin(),
                                            target.target.cells().end());
    if (const auto format = io::voxel_mesh_format_for(out)) {
      std::string mtl;
      if (*format == io::VoxelMeshFormat::obj) {
        const std::filesystem::path mtl_path = std::filesystem::path(out).replace_extension(".mtl");
        mtl = mtl_path.filename().string();
        write_file(mtl_path.string(), [&](std::ostream& s) { io::write_voxel_mtl(s, groups); });
      }
      write_file(out, [&](std::ostream& s) {
        io::write_voxel_mesh(s, *format, target.target, groups, target.grid, mtl);
      });
    } else if (const auto voxel_format = io::voxel_format_for(out)) {
      write_file(out, [&](std::ostream& s) {
        if (by == io::VoxelColouring::none) {
          io::write_voxels(s, *voxel_format, cells, out);
        } else {
          std::vector<std::uint32_t> colours;
          for (geometry::VoxelId v = 0; v < cells.size(); ++v)
            colours.push_back(groups.colour.at(groups.group.at(v)));
          io::write_voxels(s, *voxel_format, cells, colours, out);
        }
      });
    } else {
      write_file(out, [&](std::ostream& s) { io::write_scenario_json(s, target); });
    }
    std::cout << "wrote " << out << " (" << target.target.size() << " voxels"
              << (by == io::VoxelColouring::none ? "" : ", coloured by " + colour) << ")\n";
    return 0;
  }
};

struct VoxelizeCommand {
  std::string mesh_path;
  TargetOutput out;
  MeshOptions mesh;
  bool quiet = false, timings = false;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c = app.add_subcommand("voxelize", "voxelise a closed mesh exactly into a target");
    c->add_option("MESH", mesh_path, "a closed mesh: .off, .obj, .stl or .ply")->required();
    out.add_to(*c);
    mesh.add_to(*c);
    c->add_flag("--quiet", quiet,
                "no progress (a bar on a terminal, else a line on stderr now and then)");
    c->add_flag("--timings", timings, "print the time of each phase on stderr");
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() const {
    if (!io::is_mesh_file(mesh_path))
      throw UsageError(mesh_path + ": not a mesh file (.off, .obj, .stl, .ply)");
    refuse_overwrite("-o", out.path, mesh_path, "mesh");
    if (mesh.resolution_option->count() + mesh.pitch_option->count() == 0)
      throw UsageError("voxelize needs --resolution R or --pitch P");
    io::MeshTargetOptions options = mesh.options();
    ProgressBar bar("voxelise", !quiet);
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
    if (timings) {
      std::fprintf(stderr, "read: %.3f s\nvalidate: %.3f s\nvoxelise: %.3f s\nwrite: %.3f s\n",
                   r.read_seconds, r.validate_seconds, target.voxelise_seconds, write_seconds);
    }
    return 0;
  }
};

/// The options every build shares: order, seed, depot lead, robot model.
struct BuildOptions {
  std::string order = "paper";
  std::string claims = "ready";
  std::uint64_t seed = 1;
  std::int64_t depot_lead = 8;
  std::int64_t claim_ahead = 0;
  std::int64_t relay_moves = 0;
  std::int64_t yield_hold = planning::kDefaultYieldHold;
  std::optional<std::int64_t> claim_spacing;  ///< nullopt: automatic (claim_spacing_for)
  std::string way_home{to_string(planning::ConstructionOptions{}.way_home)};
  std::string slice_seed{to_string(planning::ConstructionOptions{}.slice_seed)};
  double search_weight = 1.0;
  double fault_rate = 0;
  std::vector<std::string> stops;  // "ROBOT@STEP"
  std::string faults_file;
  bool fault_rate_given = false;
  ModelOption model;

  /// The order and claim-rule names, from the library's tables.
  static std::vector<std::string> order_names() { return names_of(planning::kOrderKinds); }
  static std::vector<std::string> claim_names() { return names_of(planning::kClaimRules); }
  void add_to(CLI::App& command, bool one_build) {
    if (one_build) {
      command
          .add_option("--claims", claims,
                      "ready: a team claims the first voxel whose earlier neighbours are placed; "
                      "in-order: strictly the next one, its hand-off waiting for them (the paper's "
                      "evaluation)")
          ->check(CLI::IsMember(claim_names()))
          ->capture_default_str();
      command
          .add_option("--order", order, "paper: G_C (§III.C); sorted: the (z, y, x) order (§IV)")
          ->check(CLI::IsMember(order_names()))
          ->capture_default_str();
    }
    if (one_build) {
      command.add_option("--seed", seed, "draws the robots' endpoints on the rim (and the faults)")
          ->capture_default_str();
      command
          .add_option("--fault-rate", fault_rate,
                      "each bolting fails with this probability: the crane carries the voxel "
                      "back to a depot and it is placed again later (docs/robot-model.md, "
                      "\"Faults\")")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 0.9))
          ->each([this](const std::string&) { fault_rate_given = true; });
      command.add_option("--faults", faults_file,
                         "a faults file: placement_failure_rate and robot_stops (docs/formats.md, "
                         "\"Faults JSON\"); --fault-rate and --stop add to it");
      command
          .add_option("--stop", stops,
                      "ROBOT@STEP: that robot stops for good at that step; its team takes no "
                      "more work and the others take its work (repeatable; docs/robot-model.md, "
                      "\"Faults\")")
          ->check([](const std::string& text) -> std::string {
            return parse_stop(text) ? "" : "expected ROBOT@STEP, two integers";
          });
    }
    add_slice_seed_option(command, slice_seed);
    command
        .add_option("--depot-lead", depot_lead,
                    "steps ahead of the depot freeing up that a cargo robot may set out")
        ->capture_default_str()
        ->check(CLI::Range(std::int64_t{0}, planning::kMaxPacingSteps));
    command
        .add_option("--claim-ahead", claim_ahead,
                    "with --claims ready: a team may also claim a voxel whose earlier neighbours "
                    "are claimed and all placed within this many steps, its hand-off waiting for "
                    "them (0: only voxels ready now)")
        ->capture_default_str()
        ->check(CLI::Range(std::int64_t{0}, planning::kMaxPacingSteps));
    command
        .add_option("--relay-moves", relay_moves,
                    "relays by choice: a crane takes a voxel up to this many moves nearer the "
                    "depots and carries it the rest of the way (0: only where no hand-off is "
                    "possible beside the voxel)")
        ->capture_default_str()
        ->check(CLI::Range(std::int64_t{0}, planning::kMaxRelayMoves));
    command
        .add_option("--claim-spacing", claim_spacing,
                    "with --claims ready: a team claims no voxel within R cells (Chebyshev) of "
                    "one claimed and not yet placed, so sites do not crowd each other (0: none; "
                    "default: 1 from " +
                        std::to_string(planning::kSpacedTeams) +
                        " teams on, else 0; docs/robot-model.md, \"Claim spacing\")")
        ->check(CLI::Range(std::int64_t{0}, planning::kMaxClaimSpacing));
    command
        .add_option("--way-home", way_home,
                    "separate: a cargo robot's way home is planned by a search of its own from "
                    "the end of the hand-off; yield: so, and ways home that pass a placement's "
                    "cell or crane stances are planned again around it; joint: in the search of "
                    "its trip (the planner before 2026-12-22); auto (the default): yield for "
                    "targets of " +
                        std::to_string(planning::kYieldingVoxels) +
                        " voxels or more, else separate (docs/robot-model.md, \"The way home\")")
        ->check(CLI::IsMember(names_of(planning::kWayHomes)))
        ->capture_default_str();
    command
        .add_option("--yield-hold", yield_hold,
                    "with ways home that yield: a robot whose way home gives way stands where it "
                    "is this many steps, so the placement's paths do not walk into it before it "
                    "can step aside (docs/robot-model.md, \"Ways home give way\")")
        ->capture_default_str()
        ->check(CLI::Range(std::int64_t{0}, planning::kMaxPacingSteps));
    command
        .add_option("--search-weight", search_weight,
                    "weighted A*: paths at most W times the shortest, found with fewer expansions "
                    "(docs/robot-model.md)")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 10.0));
    model.add_to(command);
  }
  /// "ROBOT@STEP" as a stop, or nullopt.
  static std::optional<planning::RobotStop> parse_stop(const std::string& text) {
    const auto at = text.find('@');
    if (at == std::string::npos) return std::nullopt;
    planning::RobotStop stop;
    const char* end = text.data() + text.size();
    const auto robot = std::from_chars(text.data(), text.data() + at, stop.robot);
    const auto step = std::from_chars(text.data() + at + 1, end, stop.t);
    if (robot.ec != std::errc() || robot.ptr != text.data() + at || step.ec != std::errc() ||
        step.ptr != end || stop.t < 0)
      return std::nullopt;
    return stop;
  }
  planning::ConstructionOptions construction(std::size_t teams) const {
    planning::ConstructionOptions o;
    o.teams = teams;
    o.order = *planning::order_kind_named(order);
    o.claims = *planning::claim_rule_named(claims);
    o.seed = seed;
    o.depot_lead = depot_lead;
    o.claim_ahead = claim_ahead;
    o.relay_moves = relay_moves;
    o.claim_spacing = claim_spacing;
    o.way_home = *planning::way_home_named(way_home);
    o.slice_seed = *graphs::slice_seed_named(slice_seed);
    o.yield_hold = yield_hold;
    if (!faults_file.empty()) {
      const io::FaultModel faults = io::read_fault_model(faults_file);
      o.placement_failure_rate = faults.placement_failure_rate;
      o.robot_stops = faults.robot_stops;
    }
    if (fault_rate_given || faults_file.empty()) o.placement_failure_rate = fault_rate;
    for (const std::string& text : stops) o.robot_stops.push_back(*parse_stop(text));
    o.limits.heuristic_weight = o.trip_limits.heuristic_weight = search_weight;
    o.model = model.read();
    return o;
  }
};

/// --depots D: D default depots spread around the target (docs/robot-model.md, "Several depots").
constexpr std::size_t kMaxDepots = 64;
struct DepotsOption {
  std::size_t count = 0;  ///< 0: the scenario's own depots
  void add_to(CLI::App& command) {
    command
        .add_option("--depots", count,
                    "D default depots spread around the target (default: the scenario's)")
        ->check(CLI::Range(std::size_t{1}, kMaxDepots));
  }
  /// The scenario read from `path`, with the depots asked for.
  planning::Scenario apply(const std::string& path, planning::Scenario scenario) const {
    if (count == 0) return scenario;
    try {
      return planning::with_default_depots(std::move(scenario), count);
    } catch (const planning::InvalidScenario& e) {
      throw io::FormatError(path, std::string(e.what()) + " (--depots)");
    }
  }
};

struct PlanCommand {
  std::string scenario, dot, html;
  PlanFileOptions plan_file;
  std::size_t teams = 0;
  bool all_teams = false, no_baseline = false, quiet = false;
  double progress_every = ProgressBar::kProgressLogSeconds;
  DepotsOption depots;
  BuildOptions build;
  MeshOptions mesh;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c = app.add_subcommand(
        "plan", "build the target with N teams; print the figures, write the plan");
    c->add_option("SCENARIO", scenario, kScenarioHelp)->required();
    c->add_option("--teams", teams, "teams of three robots")
        ->required()
        ->check(CLI::Range(std::size_t{1}, kMaxTeams));
    c->add_flag("--all-teams", all_teams,
                "use every team asked for, even beyond about 3 k* (docs/robot-model.md, \"How many "
                "teams\"); a given base still holds only as many as its rim has endpoints for");
    c->add_flag("--quiet", quiet,
                "no progress (a bar on a terminal, else a line on stderr now and then)");
    c->add_option("--progress-every", progress_every,
                  "seconds between progress lines when stderr is not a terminal (a log, a batch "
                  "job); the first comes after as long")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1e6));
    c->add_flag("--no-baseline", no_baseline,
                "skip the paper's baseline (a one-team build in the sorted order, run after the "
                "plan)");
    build.add_to(*c, true);
    depots.add_to(*c);
    plan_file.add_to(*c, "write the plan JSON (docs/robot-model.md)");
    c->add_option("--dot", dot, "write G_C as GraphViz DOT");
    c->add_option("--html", html,
                  "write a page that animates the build (one self-contained HTML file, "
                  "docs/viewer.md)");
    mesh.add_to(*c);
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() const {
    refuse_overwrite("--plan", plan_file.path, scenario, "scenario");
    refuse_overwrite("--dot", dot, scenario, "scenario");
    refuse_overwrite("--html", html, scenario, "scenario");
    const std::optional<ViewerPage> viewer =
        html.empty() ? std::nullopt : std::optional(ViewerPage::find());
    planning::ConstructionOptions options = build.construction(teams);
    const planning::Scenario target = depots.apply(scenario, mesh.read(scenario));
    ProgressBar bar("plan", !quiet, progress_every);
    options.progress = [&bar](std::size_t placed, std::size_t total) {
      bar(placed, total, "voxels claimed");
    };
    // Named members, not a structured binding: lambdas below capture them (clang 14 cannot).
    const auto built_and_baseline =
        refusing_as_input_error(scenario, std::to_string(options.teams) + " teams", [&] {
          auto [choice, built] = planning::plan_as_asked(
              target, options, all_teams ? 0.0 : planning::kUsefulTeamsFactor);
          options.progress = [](std::size_t, std::size_t) { stop_if_interrupted(); };
          options.teams = built.teams;
          bar.finish();
          if (choice.teams < teams) {
            std::printf("teams: %zu of the %zu asked for: %s%s\n", choice.teams, teams,
                        choice.held_back.c_str(),
                        choice.limit == planning::TeamChoice::Limit::depots
                            ? " (--all-teams uses more)"
                            : "");
          }
          for (const std::size_t stalled : built.stalled_team_counts)
            std::printf("teams: the build with %zu teams stalled; planning with fewer\n", stalled);
          if (options.relay_moves == 0 && built.site.depots.size() == 1 &&
              static_cast<double>(built.teams) <= choice.depot_binds_from) {
            std::printf(
                "hint: with %zu teams the teams, not the depots, bind the build (k* = %.1f); "
                "--relay-moves 8 lets cranes carry voxels part of the way (docs/robot-model.md, "
                "\"Relays by choice\")\n",
                built.teams, choice.depot_binds_from);
          }
          planning::PaperBaseline base;
          if (no_baseline) {
            base.unavailable = "--no-baseline";
          } else {
            base = planning::paper_baseline(target, options, built);
          }
          return std::pair{std::move(built), std::move(base)};
        });
    const planning::ConstructionResult& result = built_and_baseline.first;
    const planning::PaperBaseline& baseline = built_and_baseline.second;
    print_summary(target, options, result, baseline);
    plan_file.write(result.plan);
    if (!dot.empty()) {
      // The sorted order has no G_C of its own: draw the one the paper's order would follow.
      const graphs::BuildOrder order =
          result.build_order ? *result.build_order : graphs::compute_build_order(target.target);
      write_file(dot, [&](std::ostream& out) { io::write_dependency_dot(out, order.graph); });
      std::cout << "wrote " << dot << "\n";
    }
    if (viewer) {
      // Voxels are coloured by the node of G_C the paper's order would follow, as in --dot.
      const graphs::BuildOrder order = result.build_order
                                           ? *result.build_order
                                           : graphs::compute_build_order(result.site.target);
      io::PlanViewFigures figures{baseline.steps, result.bounds,
                                  std::string(planning::to_string(options.order))};
      write_file(html, [&](std::ostream& out) {
        io::write_plan_view_html(out, viewer->text, viewer->path, result.site, result.plan, &order,
                                 figures);
      });
      std::cout << "wrote " << html << "\n";
    }
    return 0;
  }

  // The depots' idle steps between their first and last loads (no robot in the depot's cell), in
  // all and per depot.
  static void print_depot_usage(const std::vector<planning::DepotUsage>& depots) {
    std::int64_t idle = 0, span = 0;
    for (const planning::DepotUsage& d : depots) {
      idle += d.idle();
      span += d.end - d.first;
    }
    std::printf(
        "depots  idle %lld of %lld steps between first and last loads (in use %.1f%%)\n",
        static_cast<long long>(idle), static_cast<long long>(span),
        span > 0 ? 100.0 * static_cast<double>(span - idle) / static_cast<double>(span) : 0.0);
    if (depots.size() < 2) return;
    for (const planning::DepotUsage& d : depots)
      std::printf("  [%d, %d]  %zu loads, idle %lld of %lld steps (in use %.1f%%)\n", d.depot.x,
                  d.depot.y, d.loads, static_cast<long long>(d.idle()),
                  static_cast<long long>(d.end - d.first), 100 * d.utilisation());
  }

  static void print_summary(const planning::Scenario& target,
                            const planning::ConstructionOptions& options,
                            const planning::ConstructionResult& result,
                            const planning::PaperBaseline& baseline) {
    const auto usage = planning::role_usage(result.plan, result.build_time);
    const std::int64_t bound = result.bounds.lower();
    const auto& site = result.site;
    std::printf("scenario %s: %zu voxels, %zu teams, %s order (base [%d, %d] - [%d, %d], %s %s)\n",
                target.name.c_str(), target.target.size(), options.teams,
                std::string(planning::to_string(options.order)).c_str(), site.base.min.x,
                site.base.min.y, site.base.max.x, site.base.max.y,
                site.depots.size() == 1 ? "depot" : "depots", depots_text(site.depots).c_str());
    std::printf("makespan: %lld steps (last voxel placed; all robots home at %lld)\n",
                static_cast<long long>(result.build_time),
                static_cast<long long>(result.plan.makespan));
    if (baseline.steps) {
      std::printf(
          "baseline: %.1f steps (sorted order, one team, divided by %zu); makespan / baseline "
          "%.3f\n",
          *baseline.steps, options.teams, static_cast<double>(result.build_time) / *baseline.steps);
    } else {
      std::printf("baseline: none (%s)\n", baseline.unavailable.c_str());
    }
    std::printf(
        "lower bound: %lld steps (depot %lld, work %lld: the %s binds); makespan / bound %.3f\n",
        static_cast<long long>(bound), static_cast<long long>(result.bounds.depot),
        static_cast<long long>(result.bounds.work),
        result.bounds.depot >= result.bounds.work ? "depot" : "work",
        bound > 0 ? static_cast<double>(result.build_time) / static_cast<double>(bound) : 1.0);
    for (const planning::Role role :
         {planning::Role::cargo, planning::Role::crane, planning::Role::bolter}) {
      const auto& u = usage[static_cast<std::size_t>(role)];
      std::printf("%-6s  busy %5.1f%%  waiting %5.1f%%  at endpoint %5.1f%%\n",
                  std::string(planning::to_string(role)).c_str(), 100 * u.busy, 100 * u.waiting,
                  100 * std::max(0.0, 1 - u.busy - u.waiting));  // never "-0.0%"
    }
    const auto moves = planning::role_moves(result.plan);
    const std::size_t all_moves = moves[0] + moves[1] + moves[2];
    std::printf("moves   %zu (cargo %zu, crane %zu, bolter %zu; %.1f per voxel)\n", all_moves,
                moves[0], moves[1], moves[2],
                static_cast<double>(all_moves) /
                    static_cast<double>(std::max<std::size_t>(1, target.target.size())));
    print_depot_usage(planning::depot_usage(result.plan));
    std::printf(
        "planning: %.3f s, %zu searches (%zu gave up), %zu A* expansions "
        "(%zu in searches that gave up), %zu claims undone\n",
        result.planning_seconds, result.searches, result.failed_searches, result.expansions,
        result.failed_expansions, result.undone_claims);
    if (result.claim_spacing > 0 && options.claims == planning::ClaimRule::ready) {
      const std::string why = options.claim_spacing
                                  ? "--claim-spacing"
                                  : "automatic from " + std::to_string(planning::kSpacedTeams) +
                                        " teams on; --claim-spacing 0 turns it off";
      std::printf(
          "claims: spacing %lld (no team claims a voxel within %lld of one still being placed; "
          "%s)\n",
          static_cast<long long>(result.claim_spacing),
          static_cast<long long>(result.claim_spacing), why.c_str());
    }
    if (result.relaxed_claims > 0) {
      std::printf(
          "claims in order: %zu relaxed (no team could serve its next voxel and nothing "
          "would change)\n",
          result.relaxed_claims);
    }
    if (options.relay_moves > 0) {
      std::printf(
          "relays: %zu of %zu voxels taken by their crane up to %lld moves nearer the depots "
          "(--relay-moves)\n",
          result.relays_by_choice, result.site.target.size(),
          static_cast<long long>(options.relay_moves));
    }
    for (const planning::RobotStop& s : result.stops)
      std::printf("fault: robot %u stopped for good at step %lld; its team took no more work\n",
                  static_cast<unsigned>(s.robot), static_cast<long long>(s.t));
    if (result.failed_placements > 0 || result.returned_voxels > 0) {
      std::printf(
          "faults: %zu boltings failed; %zu voxels carried back to a depot (after a failed bolt "
          "or a stop) and placed again\n",
          result.failed_placements, result.returned_voxels);
    }
    if (result.way_home == planning::WayHome::yield) {
      const std::string why = options.way_home == planning::WayHome::automatic
                                  ? " (automatic from " +
                                        std::to_string(planning::kYieldingVoxels) +
                                        " voxels on; --way-home separate turns it off)"
                                  : "";
      std::printf(
          "ways home: yield%s, %zu planned again to give way to a placement (%zu placements "
          "planned without, where one could not be)\n",
          why.c_str(), result.ways_home_yielded, result.yields_undone);
    }
    if (options.order == planning::OrderKind::paper &&
        result.slice_seed != graphs::SliceSeed::first &&
        result.site.target.size() >= graphs::kCentralSeedVoxels) {
      const std::string which = result.slice_seed == graphs::SliceSeed::central
                                    ? "central"
                                    : "central in slices of " +
                                          std::to_string(graphs::kCentralSeedVoxels) +
                                          " voxels or more";
      const std::string why = options.slice_seed == graphs::SliceSeed::automatic
                                  ? " (automatic with 2 depots or more; --slice-seed first turns "
                                    "it off)"
                                  : "";
      std::printf("slice seeds: %s%s\n", which.c_str(), why.c_str());
    }
    if (result.fresh_looks > 0) {
      std::printf(
          "stall avoided %zu times: every team was waiting with voxels left, and looked again "
          "with larger search budgets once every robot was done\n",
          result.fresh_looks);
    }
    std::fflush(stdout);
  }
};

struct SweepCommand {
  std::vector<std::string> scenarios;
  std::string teams = "1..16", csv, shard;
  std::vector<std::string> orders{"paper", "sorted"};
  std::vector<std::size_t> depots;
  std::vector<std::uint64_t> seeds{1};
  std::vector<std::string> claims{"ready"};
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  BuildOptions build;
  MeshOptions mesh;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c = app.add_subcommand(
        "sweep", "build scenarios for a range of team counts in each order; write a CSV");
    c->add_option("SCENARIO", scenarios, kScenarioHelp)->required();
    c->add_option("--teams", teams, "team counts N or A..B")
        ->capture_default_str()
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
              if (parse_range(text, kMaxTeams)) return {};
              return "takes N or A..B with 1 <= A <= B <= " + std::to_string(kMaxTeams) +
                     ", not '" + text + "'";
            },
            "A..B"));
    c->add_option("--csv", csv, "the CSV to write (docs/formats.md)")->required();
    c->add_option("--orders", orders, "orders to build, comma-separated")
        ->delimiter(',')
        ->check(CLI::IsMember(BuildOptions::order_names()))
        ->default_str("paper,sorted");
    c->add_option("--depots", depots,
                  "default depot counts, comma-separated (default: the scenarios' own depots)")
        ->delimiter(',')
        ->check(CLI::Range(std::size_t{1}, kMaxDepots));
    c->add_option("--seeds", seeds, "seeds, comma-separated (each build is repeated per seed)")
        ->delimiter(',')
        ->capture_default_str();
    c->add_option("--claims", claims, "claim rules, comma-separated (ready, in-order)")
        ->delimiter(',')
        ->check(CLI::IsMember(BuildOptions::claim_names()))
        ->default_str("ready");
    c->add_option("--jobs", jobs, "worker threads (default: the cores)")
        ->check(CLI::Range(std::size_t{1}, kMaxJobs));
    c->add_option("--shard", shard,
                  "i/n: keep every n-th build from the i-th (0 <= i < n), e.g. one Slurm array "
                  "task's share; the shards' CSVs concatenate to the whole sweep")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
              if (parse_shard(text)) return {};
              return "takes i/n with 0 <= i < n, not '" + text + "'";
            },
            "i/n"));
    build.add_to(*c, false);
    mesh.add_to(*c);
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() const {
    for (const std::string& input : scenarios) refuse_overwrite("--csv", csv, input, "scenario");
    const auto [teams_min, teams_max] = *parse_range(teams, kMaxTeams);  // validated
    const auto [shard_index, shard_count] =
        shard.empty() ? std::pair<std::size_t, std::size_t>{0, 1} : *parse_shard(shard);
    std::vector<planning::OrderKind> kinds;
    for (const std::string& name : orders) kinds.push_back(*planning::order_kind_named(name));
    const planning::ConstructionOptions options = build.construction(1);
    std::vector<planning::Scenario> targets;
    for (const std::string& input : scenarios) targets.push_back(mesh.read(input));
    planning::SweepAxes axes{kinds, teams_min, teams_max, {0}, seeds, {}};
    for (const std::string& name : claims) axes.claims.push_back(*planning::claim_rule_named(name));
    if (!depots.empty()) axes.depots = depots;
    const auto runs = planning::sweep_runs(targets.size(), axes, shard_index, shard_count);
    const auto started = Clock::now();
    std::vector<planning::SweepResult> results;
    {
      ProgressBar bar("sweep", true);
      results = planning::run_sweep(
          targets, runs, options, jobs,
          [&](std::size_t done, std::size_t total) { bar(done, total, "builds"); });
    }
    std::size_t written = 0;
    write_file(csv,
               [&](std::ostream& out) { written = io::write_sweep_csv(out, targets, results); });
    std::size_t stalled = 0;
    for (const planning::SweepResult& r : results) {
      if (r.makespan) continue;
      std::fprintf(stderr, "voxplan: %s %s, %s order, %zu teams: %s\n",
                   r.stalled ? "failed" : "skipped", targets[r.run.scenario].name.c_str(),
                   std::string(planning::to_string(r.run.order)).c_str(), r.run.teams,
                   r.error.c_str());
      stalled += r.stalled;
    }
    std::printf(
        "sweep: %zu builds (shard %zu/%zu) on %zu threads in %.2f s; wrote %zu rows to %s\n",
        runs.size(), shard_index, shard_count, jobs, seconds_since(started), written, csv.c_str());
    // A stalled build is the planner's fault: the other rows are written, the exit code says so.
    return stalled ? kExitFault : 0;
  }
};

struct ViewCommand {
  std::string scenario, plan_path, html;
  MeshOptions mesh;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c = app.add_subcommand(
        "view", "write a page that animates a plan file (self-contained HTML, docs/viewer.md)");
    c->add_option("SCENARIO", scenario, kScenarioHelp)->required();
    c->add_option("PLAN_JSON", plan_path, "the plan (voxplan plan --plan, deliveries --plan)")
        ->required();
    c->add_option("-o,--output", html, "the HTML file to write")->required();
    mesh.add_to(*c);
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() const {
    refuse_overwrite("--output", html, scenario, "scenario");
    refuse_overwrite("--output", html, plan_path, "plan");
    const ViewerPage viewer = ViewerPage::find();
    planning::Scenario site = mesh.read(scenario);
    const planning::Plan plan = io::read_plan(plan_path);
    // The plan's site: the base and depots it was built on (plan grows a default base).
    site.base = plan.base;
    site.depots = plan.depots;
    std::vector<planning::Stance> cargo_endpoints;
    for (const planning::RobotTrajectory& r : plan.robots)
      if (r.role == planning::Role::cargo && !r.stances.empty())
        cargo_endpoints.push_back(r.stances.front());
    io::PlanViewFigures figures;
    if (!plan.prebuilt && !cargo_endpoints.empty())
      figures.bounds =
          planning::build_time_bounds(site, cargo_endpoints, cargo_endpoints.size(), plan.timings,
                                      planning::may_relay(plan) ? planning::kAnyRelay : 0);
    // Colours by G_C node where the target has an order (a prebuilt structure may not).
    std::optional<graphs::BuildOrder> order;
    try {
      order = graphs::compute_build_order(site.target);
    } catch (const graphs::UnbuildableConfiguration&) {
    }
    write_file(html, [&](std::ostream& out) {
      io::write_plan_view_html(out, viewer.text, viewer.path, site, plan, order ? &*order : nullptr,
                               figures);
    });
    std::cout << "plan: " << plan.robots.size() << " robots, makespan " << plan.makespan
              << "\nwrote " << html << "\n";
    return 0;
  }
};

struct DeliveriesCommand {
  std::string scenario;
  PlanFileOptions plan_file;
  DepotsOption depots;
  planning::DeliveryOptions options;
  ModelOption model;
  MeshOptions mesh;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c = app.add_subcommand(
        "deliveries", "K SOLL-Es deliver M voxels each around the prebuilt structure");
    c->add_option("SCENARIO", scenario, kScenarioHelp)->required();
    c->add_option("--robots", options.robots, "SOLL-Es")
        ->required()
        ->check(CLI::Range(std::size_t{1}, kMaxRobots));
    c->add_option("--tasks", options.tasks_per_robot, "deliveries per robot")
        ->required()
        ->check(CLI::Range(std::size_t{0}, std::size_t{100'000}));
    c->add_option("--seed", options.seed, "draws the delivery cells")->capture_default_str();
    c->add_option("--depot-lead", options.depot_lead,
                  "steps ahead of the depot freeing up that a robot may set out")
        ->capture_default_str()
        ->check(CLI::Range(std::int64_t{0}, planning::kMaxPacingSteps));
    depots.add_to(*c);
    plan_file.add_to(*c, "write the plan JSON");
    model.add_to(*c);
    mesh.add_to(*c);
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() {
    refuse_overwrite("--plan", plan_file.path, scenario, "scenario");
    options.model = model.read();
    const planning::Scenario target = depots.apply(scenario, mesh.read(scenario));
    planning::DeliveryStats stats;
    const planning::Plan plan =
        refusing_as_input_error(scenario, std::to_string(options.robots) + " robots",
                                [&] { return planning::plan_deliveries(target, options, &stats); });
    std::printf("deliveries: %zu robots x %zu tasks on %s (base [%d, %d] - [%d, %d], %s %s)\n",
                options.robots, options.tasks_per_robot, target.name.c_str(), plan.base.min.x,
                plan.base.min.y, plan.base.max.x, plan.base.max.y,
                plan.depots.size() == 1 ? "depot" : "depots", depots_text(plan.depots).c_str());
    std::printf("makespan: %lld steps\nplanning: %.3f s, %zu A* expansions (%.0f expansions/s)\n",
                static_cast<long long>(plan.makespan), stats.planning_seconds, stats.expansions,
                static_cast<double>(stats.expansions) / std::max(stats.planning_seconds, 1e-9));
    plan_file.write(plan);
    return 0;
  }
};

struct VerifyPlanCommand {
  std::string scenario, plan_path;
  bool deliveries = false;
  ModelOption model;
  MeshOptions mesh;

  void add_to(CLI::App& app, std::function<int()>& run) {
    CLI::App* c = app.add_subcommand("verify-plan", "check a plan with the independent verifier");
    c->add_option("SCENARIO", scenario, kScenarioHelp)->required();
    c->add_option("PLAN_JSON", plan_path, "the plan (voxplan plan --plan, deliveries --plan)")
        ->required();
    c->add_flag("--deliveries", deliveries,
                "the plan is a delivery run (voxplan deliveries), not a construction");
    model.add_to(*c);
    mesh.add_to(*c);
    c->final_callback([this, &run] { run = [this] { return this->run(); }; });
  }

  int run() const {
    const planning::Scenario target = mesh.read(scenario);
    const planning::Plan plan = io::read_plan(plan_path);
    // The model and the mode are the caller's: nothing the plan says about itself is trusted.
    const planning::PlanExpectations expected{model.read(), deliveries
                                                                ? planning::PlanMode::deliveries
                                                                : planning::PlanMode::construction};
    const planning::PlanVerdict verdict = planning::verify_plan(target, plan, expected);
    std::cout << "plan: " << plan.robots.size() << " robots, makespan " << plan.makespan << ", "
              << plan.events.size() << " events\n";
    std::cout << (verdict ? "verdict: valid\n"
                          : "verdict: INVALID (" + planning::to_string(verdict.fault) + "), " +
                                verdict.message + "\n");
    return verdict ? 0 : kExitFault;
  }
};

/// The message of a library error, with the flag that fixes it where there is one.
std::string with_flags(const std::exception& e) {
  std::string message = e.what();
  if (const auto* defect = dynamic_cast<const io::MeshDefect*>(&e))
    message += defect->repairable() ? " (--repair may fix it)" : " (--repair cannot fix it)";
  return message;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "voxplan: the order in which teams of robots assemble a voxel structure, and their paths\n"
      "(Peters, Cheung, Kostitsyna: Assembly Order Planning for Modular Structures by\n"
      "Autonomous Multi-Robot Systems)",
      "voxplan"};
  app.set_version_flag("--version", std::string("voxplan ") + VOXPLAN_VERSION);
  app.require_subcommand(1);
  app.footer(
      "SCENARIO: a scenario JSON, a voxel file (.txt, .binvox, .vox) or a mesh (.off, .obj, .stl,\n"
      "  .ply) with the mesh grid options. `voxplan COMMAND --help` lists a command's options.\n"
      "Exit codes: 0 success; 1 the verifier found a fault, or the planner could not finish a\n"
      "  build; 2 bad input (one line on stderr).");
  std::function<int()> run;
  OrderCommand order;
  VerifyOrderCommand verify_order;
  ConvertCommand convert;
  VoxelizeCommand voxelize;
  PlanCommand plan;
  SweepCommand sweep;
  DeliveriesCommand deliveries;
  VerifyPlanCommand verify_plan;
  ViewCommand view;
  plan.add_to(app, run);
  sweep.add_to(app, run);
  order.add_to(app, run);
  verify_order.add_to(app, run);
  convert.add_to(app, run);
  voxelize.add_to(app, run);
  deliveries.add_to(app, run);
  verify_plan.add_to(app, run);
  view.add_to(app, run);

  if (argc == 1 || argv[1][0] != '-') {  // CLI11 would only say a command is required
    const CLI::App& commands = app;
    std::string names;
    bool known = false;
    for (const CLI::App* command :
         commands.get_subcommands(std::function<bool(const CLI::App*)>{})) {
      names += (names.empty() ? "" : ", ") + command->get_name();
      known = known || (argc > 1 && command->get_name() == argv[1]);
    }
    if (!known) {
      std::cerr << "voxplan: "
                << (argc == 1 ? "missing command"
                              : "unknown command '" + std::string(argv[1]) + "'")
                << " (" << names << "; see voxplan --help)\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const auto parsed = app.get_subcommands();
    const std::string help =
        parsed.empty() ? "voxplan --help" : "voxplan " + parsed.back()->get_name() + " --help";
    std::cerr << "voxplan: " << e.what() << " (see " << help << ")\n";
    return kExitBadInput;
  }
  std::signal(SIGINT, on_interrupt);
  try {
    return run();
  } catch (const Cancelled& e) {
    std::cerr << "voxplan: " << e.what() << "\n";
    return 130;  // as a shell reports a program ended by SIGINT
  } catch (const UsageError& e) {
    std::cerr << "voxplan: " << e.what() << "\n";
  } catch (const planning::BuildStalled& e) {
    std::cerr << "voxplan: error: " << e.what() << "\n";
    return kExitFault;  // the planner's limitation, not bad input
  } catch (const Error& e) {
    std::cerr << "voxplan: " << with_flags(e) << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << "voxplan: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "voxplan: error: " << e.what() << "\n";
  }
  return kExitBadInput;
}
