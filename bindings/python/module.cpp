// The Python module `voxplan` (pybind11): the CLI's functions on numpy arrays, for CAD tools that
// embed Python (FreeCAD, Blender). README, "Python"; the stub voxplan.pyi documents every call.
//
// Long calls release the GIL and report progress through one callback that also checks for Ctrl-C
// (PyErr_CheckSignals); the user's `progress(phase, fraction)` returning False, or Ctrl-C, stops
// the call with voxplan.Cancelled (or KeyboardInterrupt), leaving nothing half done.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <thread>

#include "voxplan/error.hpp"
#include "voxplan/graphs/build_order.hpp"
#include "voxplan/io/format_error.hpp"
#include "voxplan/io/order_json.hpp"
#include "voxplan/io/plan_json.hpp"
#include "voxplan/io/plan_view.hpp"
#include "voxplan/io/scenario_json.hpp"
#include "voxplan/io/sweep_csv.hpp"
#include "voxplan/io/target.hpp"
#include "voxplan/io/voxel_formats.hpp"
#include "voxplan/io/voxel_mesh.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/construction/sweep.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

namespace py = pybind11;
using namespace voxplan;

namespace {

using Cells = py::array_t<std::int32_t>;

/// The progress path of one call: the user's callback, Ctrl-C, and the GIL. Called from the
/// calling thread, which has released the GIL.
class Progress {
 public:
  explicit Progress(py::object callback) : callback_(std::move(callback)) {}

  /// Reports `fraction` of `phase`; throws Cancelled if the caller asked to stop.
  void operator()(const char* phase, double fraction) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted_ = std::make_unique<py::error_already_set>();
      throw Cancelled("interrupted");
    }
    if (callback_.is_none()) return;
    const py::object answer = callback_(phase, fraction);
    if (!answer.is_none() && !answer.cast<bool>())
      throw Cancelled("cancelled by the progress callback");
  }

  /// Runs `call` without the GIL; re-raises Ctrl-C as KeyboardInterrupt.
  template <class Call>
  auto run(Call&& call) {
    try {
      py::gil_scoped_release release;
      return call();
    } catch (const Cancelled&) {
      if (interrupted_) {
        interrupted_->restore();
        interrupted_.reset();
        throw py::error_already_set();
      }
      throw;
    }
  }

 private:
  py::object callback_;
  std::unique_ptr<py::error_already_set> interrupted_;
};

std::vector<geometry::Cell> cells_from(const py::handle& voxels) {
  const auto a =
      py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(voxels);
  if (!a || a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error("voxels must be an (n, 3) array of integers");
  std::vector<geometry::Cell> cells;
  cells.reserve(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    for (int k = 0; k < 3; ++k)
      if (r(i, k) < -geometry::kMaxCoordinate || r(i, k) > geometry::kMaxCoordinate)
        throw py::value_error("voxel " + std::to_string(i) + " has a coordinate out of range");
    cells.push_back({static_cast<std::int32_t>(r(i, 0)), static_cast<std::int32_t>(r(i, 1)),
                     static_cast<std::int32_t>(r(i, 2))});
  }
  return cells;
}

Cells array_of(std::span<const geometry::Cell> cells) {
  Cells out({static_cast<py::ssize_t>(cells.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    w(i, 0) = cells[i].x;
    w(i, 1) = cells[i].y;
    w(i, 2) = cells[i].z;
  }
  return out;
}

io::MeshTargetOptions mesh_options(std::optional<double> resolution, std::optional<double> pitch,
                                   const std::string& up, bool repair, bool keep_grounded) {
  io::MeshTargetOptions o;
  o.resolution = resolution;
  o.pitch = pitch;
  if (up != "y" && up != "z") throw py::value_error("up must be \"y\" or \"z\"");
  o.up = up == "y" ? io::UpAxis::y : io::UpAxis::z;
  o.read.repair = repair;
  o.keep_grounded_only = keep_grounded;
  return o;
}

/// What voxelize_mesh returns: the cells and what happened on the way.
struct VoxelizeResult {
  io::MeshTarget target;
  Cells cells() const { return array_of(target.scenario.target.cells()); }
};

/// Writes voxels as a mesh (.obj + .mtl, .ply, .stl) coloured by `colour` ("none", "node",
/// "level", "team" or "step" of `plan_json`), in the units of `grid` when given.
void write_mesh(const geometry::Configuration& voxels, const std::string& path,
                const std::string& colour, const std::optional<std::string>& plan_json,
                const std::optional<planning::GridMapping>& grid) {
  const auto format = io::voxel_mesh_format_for(path);
  if (!format) throw py::value_error("the mesh file must end in .obj, .ply or .stl");
  std::optional<graphs::BuildOrder> order;
  std::optional<planning::Plan> plan;
  io::VoxelColouring by = io::VoxelColouring::none;
  if (colour == "node" || colour == "level") {
    order = graphs::compute_build_order(voxels);
    by = colour == "node" ? io::VoxelColouring::node : io::VoxelColouring::level;
  } else if (colour == "team" || colour == "step") {
    if (!plan_json) throw py::value_error("colour=\"" + colour + "\" needs plan_json");
    plan = io::parse_plan(*plan_json, "plan");
    by = colour == "team" ? io::VoxelColouring::team : io::VoxelColouring::step;
  } else if (colour != "none") {
    throw py::value_error("colour must be none, node, level, team or step");
  }
  const io::VoxelGroups groups =
      io::voxel_groups(voxels, by, order ? &*order : nullptr, plan ? &*plan : nullptr);
  std::string mtl;
  if (*format == io::VoxelMeshFormat::obj) {
    const std::filesystem::path mtl_path = std::filesystem::path(path).replace_extension(".mtl");
    mtl = mtl_path.filename().string();
    std::ofstream m(mtl_path);
    io::write_voxel_mtl(m, groups);
    if (!m) throw io::FormatError(mtl_path.string(), "cannot write");
  }
  std::ofstream out(path, std::ios::binary);
  io::write_voxel_mesh(out, *format, voxels, groups, grid, mtl);
  if (!out) throw io::FormatError(path, "cannot write");
}

VoxelizeResult voxelize_with(const std::function<io::MeshTarget(io::MeshTargetOptions&)>& call,
                             io::MeshTargetOptions options, py::object progress) {
  Progress report(std::move(progress));
  options.progress = [&report](double f) { report("voxelise", f); };
  return report.run([&] { return VoxelizeResult{call(options)}; });
}

io::MeshArrays mesh_arrays(const py::handle& vertices, const py::handle& triangles) {
  const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(vertices);
  const auto t =
      py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(triangles);
  if (!v || v.ndim() != 2 || v.shape(1) != 3)
    throw py::value_error("vertices must be an (n, 3) array of numbers");
  if (!t || t.ndim() != 2 || t.shape(1) < 3)
    throw py::value_error("triangles must be an (m, 3) array of vertex indices");
  io::MeshArrays mesh;
  const auto rv = v.unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i)
    mesh.vertices.push_back({rv(i, 0), rv(i, 1), rv(i, 2)});
  const auto rt = t.unchecked<2>();
  for (py::ssize_t i = 0; i < t.shape(0); ++i) {
    std::vector<std::size_t> face;
    for (py::ssize_t k = 0; k < t.shape(1); ++k) {
      if (rt(i, k) < 0)
        throw py::value_error("triangle " + std::to_string(i) + " has a negative index");
      face.push_back(static_cast<std::size_t>(rt(i, k)));
    }
    mesh.faces.push_back(std::move(face));
  }
  return mesh;
}

/// voxelize_mesh: a mesh given as arrays.
VoxelizeResult voxelize_arrays(py::handle vertices, py::handle triangles,
                               std::optional<double> resolution, std::optional<double> pitch,
                               const std::string& up, bool repair, bool keep_grounded,
                               py::object progress) {
  io::MeshArrays mesh = mesh_arrays(vertices, triangles);
  return voxelize_with(
      [&](io::MeshTargetOptions& o) { return io::voxelize_mesh(std::move(mesh), "mesh", o); },
      mesh_options(resolution, pitch, up, repair, keep_grounded), std::move(progress));
}

/// G_C and the order of a target.
struct BuildOrderResult {
  planning::Scenario scenario;
  graphs::BuildOrder order;

  Cells order_cells() const {
    std::vector<geometry::Cell> cells;
    for (const geometry::VoxelId v : order.order) cells.push_back(scenario.target.cell(v));
    return array_of(cells);
  }
  py::array_t<std::int32_t> node_of() const {
    std::vector<std::int32_t> node(scenario.target.size(), -1);
    for (std::size_t n = 0; n < boost::num_vertices(order.graph); ++n)
      for (const geometry::VoxelId v : order.graph[n].voxels)
        node[v] = static_cast<std::int32_t>(n);
    py::array_t<std::int32_t> out(static_cast<py::ssize_t>(order.order.size()));
    auto w = out.mutable_unchecked<1>();
    for (std::size_t i = 0; i < order.order.size(); ++i) w(i) = node[order.order[i]];
    return out;
  }
  py::array_t<std::int32_t> levels() const {
    py::array_t<std::int32_t> out(static_cast<py::ssize_t>(boost::num_vertices(order.graph)));
    auto w = out.mutable_unchecked<1>();
    for (std::size_t n = 0; n < boost::num_vertices(order.graph); ++n)
      w(n) = static_cast<std::int32_t>(order.graph[n].level);
    return out;
  }
  std::string to_json() const {
    std::ostringstream out;
    io::write_order_json(out, scenario.target, order);
    return out.str();
  }
};

/// A team (or any optional int) for Python: the number, or None.
py::object int_or_none(const std::optional<int>& value) {
  return value ? py::object(py::int_(*value)) : py::object(py::none());
}

/// A build: the plan and its figures.
struct PlanResult {
  planning::PlanAsAsked built;

  std::string to_json(const std::string& poses) const {
    const auto encoding = io::pose_encoding_named(poses);
    if (!encoding) throw py::value_error("poses must be \"auto\", \"steps\" or \"runs\"");
    std::ostringstream out;
    io::write_plan_json(out, built.result.plan, *encoding);
    return out.str();
  }
  /// Per robot: id, kind, role, team and its poses — a pose per step, or with `runs` a pose per
  /// change and, in "from", the step each starts at (the last holds to the makespan).
  py::list robots(bool runs) const {
    py::list out;
    for (const planning::RobotTrajectory& r : built.result.plan.robots) {
      py::dict robot;
      robot["id"] = r.id;
      robot["kind"] = std::string(planning::to_string(r.kind));
      robot["role"] = std::string(planning::to_string(r.role));
      robot["team"] = int_or_none(r.team);
      if (r.kind == planning::RobotKind::soll_e) {
        robot["poses"] = stance_array(runs ? run_poses(r.stances)
                                           : std::vector(r.stances.begin(), r.stances.end()));
      } else {
        robot["poses"] =
            array_of(runs ? run_poses(r.cells) : std::vector(r.cells.begin(), r.cells.end()));
      }
      if (runs)
        robot["from"] =
            r.kind == planning::RobotKind::soll_e ? run_starts(r.stances) : run_starts(r.cells);
      out.append(robot);
    }
    return out;
  }
  /// The pose of each run, in order.
  template <class Pose>
  static std::vector<Pose> run_poses(const planning::PoseRuns<Pose>& poses) {
    std::vector<Pose> out;
    out.reserve(poses.runs().size());
    for (const auto& run : poses.runs()) out.push_back(run.pose);
    return out;
  }
  /// (n, 2, 4): per stance and foot, the foothold cell and the index of its face normal.
  static py::array_t<std::int32_t> stance_array(const std::vector<planning::Stance>& stances) {
    py::array_t<std::int32_t> poses(
        {static_cast<py::ssize_t>(stances.size()), py::ssize_t{2}, py::ssize_t{4}});
    auto w = poses.mutable_unchecked<3>();
    std::size_t t = 0;
    for (const planning::Stance& stance : stances) {
      const geometry::Face* feet[2] = {&stance.a, &stance.b};
      for (int k = 0; k < 2; ++k) {
        w(t, k, 0) = feet[k]->cell.x;
        w(t, k, 1) = feet[k]->cell.y;
        w(t, k, 2) = feet[k]->cell.z;
        w(t, k, 3) = geometry::index(feet[k]->normal);
      }
      ++t;
    }
    return poses;
  }
  template <class Poses>
  static py::array_t<std::int64_t> run_starts(const Poses& poses) {
    py::array_t<std::int64_t> from(static_cast<py::ssize_t>(poses.runs().size()));
    auto w = from.template mutable_unchecked<1>();
    for (std::size_t k = 0; k < poses.runs().size(); ++k)
      w(static_cast<py::ssize_t>(k)) = poses.runs()[k].from;
    return from;
  }
  py::list events() const {
    py::list out;
    for (const planning::PlanEvent& e : built.result.plan.events) {
      py::dict event;
      event["t"] = e.t;
      event["type"] = std::string(planning::to_string(e.type));
      if (e.type == planning::PlanEvent::place) {
        event["team"] = int_or_none(e.team);
      } else {
        event["robot"] = e.robot;
      }
      if (e.cell) event["cell"] = py::make_tuple(e.cell->x, e.cell->y, e.cell->z);
      out.append(event);
    }
    return out;
  }
  std::string to_html(const std::string& viewer_page) const {
    const std::string page = io::read_text_file(viewer_page);
    const graphs::BuildOrder order = built.result.build_order
                                         ? *built.result.build_order
                                         : graphs::compute_build_order(built.result.site.target);
    std::ostringstream out;
    io::write_plan_view_html(
        out, page, viewer_page, built.result.site, built.result.plan, &order,
        {std::nullopt, built.result.bounds, std::string(planning::to_string(order_kind))});
    return out.str();
  }
  planning::OrderKind order_kind = planning::OrderKind::paper;
};

const std::int64_t kDefaultDepotLead = planning::ConstructionOptions{}.depot_lead;
const std::string kDefaultWayHome{to_string(planning::ConstructionOptions{}.way_home)};
const std::string kDefaultSliceSeed{to_string(planning::ConstructionOptions{}.slice_seed)};
const std::int64_t kDefaultYieldHold = planning::ConstructionOptions{}.yield_hold;

PlanResult plan_scenario(planning::Scenario scenario, std::size_t teams, const std::string& order,
                         std::uint64_t seed, std::size_t depots, bool all_teams,
                         std::int64_t depot_lead, std::int64_t claim_ahead,
                         std::int64_t relay_moves, std::optional<std::int64_t> claim_spacing,
                         const std::string& way_home, std::int64_t yield_hold,
                         const std::string& slice_seed, py::object progress) {
  planning::ConstructionOptions options;
  const auto way = planning::way_home_named(way_home);
  if (!way)
    throw py::value_error("way_home must be \"auto\", \"joint\", \"separate\" or \"yield\"");
  options.way_home = *way;
  const auto slice = graphs::slice_seed_named(slice_seed);
  if (!slice) throw py::value_error("slice_seed must be \"auto\", \"first\" or \"central\"");
  options.slice_seed = *slice;
  options.teams = teams;
  options.seed = seed;
  for (const auto& [name, steps] : {std::pair{"depot_lead", depot_lead},
                                    {"claim_ahead", claim_ahead},
                                    {"yield_hold", yield_hold}})
    if (steps < 0 || steps > planning::kMaxPacingSteps)
      throw py::value_error(std::string(name) + " must be in [0, " +
                            std::to_string(planning::kMaxPacingSteps) + "]");
  options.depot_lead = depot_lead;
  options.claim_ahead = claim_ahead;
  options.yield_hold = yield_hold;
  if (relay_moves < 0 || relay_moves > planning::kMaxRelayMoves)
    throw py::value_error("relay_moves must be in [0, " + std::to_string(planning::kMaxRelayMoves) +
                          "]");
  options.relay_moves = relay_moves;
  if (claim_spacing && (*claim_spacing < 0 || *claim_spacing > planning::kMaxClaimSpacing))
    throw py::value_error("claim_spacing must be in [0, " +
                          std::to_string(planning::kMaxClaimSpacing) + "] or None (automatic)");
  options.claim_spacing = claim_spacing;
  const auto kind = planning::order_kind_named(order);
  if (!kind) throw py::value_error("order must be \"paper\" or \"sorted\"");
  options.order = *kind;
  if (depots > 0) scenario = planning::with_default_depots(std::move(scenario), depots);
  Progress report(std::move(progress));
  options.progress = [&report](std::size_t placed, std::size_t total) {
    report("plan",
           static_cast<double>(placed) / static_cast<double>(std::max<std::size_t>(1, total)));
  };
  PlanResult result;
  result.order_kind = options.order;
  result.built = report.run([&] {
    return planning::plan_as_asked(scenario, options,
                                   all_teams ? 0.0 : planning::kUsefulTeamsFactor);
  });
  return result;
}

}  // namespace

PYBIND11_MODULE(voxplan, m) {
  m.doc() =
      "voxplan: the order in which teams of robots assemble a voxel structure, and their paths "
      "(Peters, Cheung, Kostitsyna). Voxels are (n, 3) int32 arrays of lattice cells, z >= 1.";

  const auto error = py::register_exception<Error>(m, "Error", PyExc_ValueError);
  py::register_exception<Cancelled>(m, "Cancelled", error.ptr());

  py::class_<VoxelizeResult>(m, "VoxelizeResult", "A mesh voxelised: the cells and what happened")
      .def_property_readonly("cells", &VoxelizeResult::cells,
                             "(n, 3) int32 cells, lowest layer z = 1")
      .def_property_readonly("pitch", [](const VoxelizeResult& r) { return r.target.grid.pitch; })
      .def_property_readonly("origin", [](const VoxelizeResult& r) { return r.target.grid.origin; })
      .def_property_readonly(
          "offset",
          [](const VoxelizeResult& r) {
            const auto o = r.target.scenario.grid->offset;
            return py::make_tuple(o.x, o.y, o.z);
          },
          "cell c is the grid cell c - offset, centred at origin + (c - offset + 1/2) * pitch")
      .def_property_readonly("repairs",
                             [](const VoxelizeResult& r) { return r.target.report.repairs; })
      .def_property_readonly("notes", [](const VoxelizeResult& r) { return r.target.report.notes; })
      .def_property_readonly("floating_voxels",
                             [](const VoxelizeResult& r) { return r.target.floating_voxels; })
      .def_property_readonly("dropped_voxels",
                             [](const VoxelizeResult& r) { return r.target.dropped_voxels; })
      .def(
          "write_mesh",
          [](const VoxelizeResult& r, const std::string& path, const std::string& colour,
             std::optional<std::string> plan_json) {
            write_mesh(r.target.scenario.target, path, colour, plan_json, r.target.scenario.grid);
          },
          py::arg("path"), py::arg("colour") = "none", py::arg("plan_json") = py::none(),
          "Writes the voxels' surface as .obj (+ .mtl), .ply or .stl in the mesh's own units and "
          "frame.");

  m.def(
      "voxelize_mesh", &voxelize_arrays, py::arg("vertices"), py::arg("triangles"), py::kw_only(),
      py::arg("resolution") = py::none(), py::arg("pitch") = py::none(), py::arg("up") = "z",
      py::arg("repair") = false, py::arg("keep_grounded") = false, py::arg("progress") = py::none(),
      "Voxelises a closed mesh given as arrays, exactly as `voxplan voxelize` does a file; returns "
      "a VoxelizeResult.");
  m.def(
      "voxelize",
      [](py::handle vertices, py::handle triangles, std::optional<double> resolution,
         std::optional<double> pitch, const std::string& up, bool repair, bool keep_grounded,
         py::object progress) {
        return voxelize_arrays(vertices, triangles, resolution, pitch, up, repair, keep_grounded,
                               std::move(progress))
            .cells();
      },
      py::arg("vertices"), py::arg("triangles"), py::kw_only(), py::arg("resolution") = py::none(),
      py::arg("pitch") = py::none(), py::arg("up") = "z", py::arg("repair") = false,
      py::arg("keep_grounded") = false, py::arg("progress") = py::none(),
      "The cells of voxelize_mesh: (n, 3) int32, the grid as the CLI's (lowest layer z = 1).");
  m.def(
      "voxelize_file",
      [](const std::string& path, std::optional<double> resolution, std::optional<double> pitch,
         const std::string& up, bool repair, bool keep_grounded, py::object progress) {
        return voxelize_with(
                   [&](io::MeshTargetOptions& o) { return io::voxelize_mesh_file(path, o); },
                   mesh_options(resolution, pitch, up, repair, keep_grounded), std::move(progress))
            .cells();
      },
      py::arg("path"), py::kw_only(), py::arg("resolution") = py::none(),
      py::arg("pitch") = py::none(), py::arg("up") = "z", py::arg("repair") = false,
      py::arg("keep_grounded") = false, py::arg("progress") = py::none(),
      "voxelize() for a mesh file (.off, .obj, .stl, .ply).");

  m.def(
      "read_voxels",
      [](const std::string& path) {
        const planning::Scenario s = io::read_target(path);
        return array_of(s.target.cells());
      },
      py::arg("path"),
      "The voxels of a scenario JSON or a voxel file (.txt Goxel, .binvox, .vox), as the CLI reads "
      "them.");
  m.def(
      "write_voxels",
      [](py::handle voxels, const std::string& path, const std::string& name) {
        std::vector<geometry::Cell> cells = cells_from(voxels);
        std::ofstream out(path, std::ios::binary);
        if (!out) throw io::FormatError(path, "cannot open for writing");
        if (const auto format = io::voxel_format_for(path)) {
          io::write_voxels(out, *format, cells, name);
        } else {
          io::write_scenario_json(
              out, planning::make_scenario(name, geometry::Configuration(std::move(cells))));
        }
        if (!out) throw io::FormatError(path, "cannot write");
      },
      py::arg("voxels"), py::arg("path"), py::arg("name") = "voxplan",
      "Writes voxels as a scenario JSON (.json) or a voxel file (.txt, .binvox, .vox) by the "
      "extension.");

  m.def(
      "write_mesh",
      [](py::handle voxels, const std::string& path, const std::string& colour,
         std::optional<std::string> plan_json) {
        write_mesh(geometry::Configuration(cells_from(voxels)), path, colour, plan_json,
                   std::nullopt);
      },
      py::arg("voxels"), py::arg("path"), py::kw_only(), py::arg("colour") = "none",
      py::arg("plan_json") = py::none(),
      "Writes voxels' surface as .obj (+ .mtl, a material per group), .ply (vertex colours) or "
      ".stl, in cell units.");

  py::class_<BuildOrderResult>(m, "BuildOrder", "G_C and a build order (§III.A-B)")
      .def_property_readonly("order", &BuildOrderResult::order_cells,
                             "(n, 3) int32: the voxels in build order")
      .def_property_readonly("node_of", &BuildOrderResult::node_of,
                             "(n,) int32: the G_C node of each row of .order")
      .def_property_readonly("levels", &BuildOrderResult::levels,
                             "(nodes,) int32: the level of each G_C node")
      .def_property_readonly(
          "nodes", [](const BuildOrderResult& b) { return boost::num_vertices(b.order.graph); })
      .def("to_json", &BuildOrderResult::to_json, "The order JSON of `voxplan order --json`.");
  m.def(
      "build_order",
      [](py::handle voxels) {
        std::vector<geometry::Cell> cells = cells_from(voxels);
        py::gil_scoped_release release;
        BuildOrderResult r{
            planning::make_scenario("voxels", geometry::Configuration(std::move(cells))), {}};
        r.order = graphs::compute_build_order(r.scenario.target);
        return r;
      },
      py::arg("voxels"), "Computes G_C and a build order of the voxels (z >= 1).");

  py::class_<PlanResult>(m, "Plan", "A build by teams of robots (§III.C, §IV)")
      .def_property_readonly(
          "makespan", [](const PlanResult& p) { return p.built.result.plan.makespan; },
          "the step at which every robot is back at its endpoint")
      .def_property_readonly(
          "build_time", [](const PlanResult& p) { return p.built.result.build_time; },
          "the step at which the last voxel is placed")
      .def_property_readonly("lower_bound",
                             [](const PlanResult& p) { return p.built.result.bounds.lower(); })
      .def_property_readonly(
          "moves",
          [](const PlanResult& p) {
            const auto moves = planning::role_moves(p.built.result.plan);
            py::dict out;
            out["cargo"] = moves[0];
            out["crane"] = moves[1];
            out["bolter"] = moves[2];
            return out;
          },
          "each role's changes of pose over the plan, as `plan`'s moves line: {'cargo', 'crane', "
          "'bolter'}")
      .def_property_readonly("teams", [](const PlanResult& p) { return p.built.result.teams; })
      .def_property_readonly("teams_held_back",
                             [](const PlanResult& p) { return p.built.choice.held_back; })
      .def_property_readonly(
          "robots", [](const PlanResult& p) { return p.robots(false); },
          "per robot: id, kind, role, team, poses ((steps, 2, 4) foothold cell and normal index "
          "per foot for a SOLL-E, (steps, 3) cells for an MMIC-I)")
      .def_property_readonly(
          "robot_runs", [](const PlanResult& p) { return p.robots(true); },
          "as robots, with a pose per change of pose ((runs, 2, 4) or (runs, 3)) and 'from', the "
          "step each run starts at ((runs,) int64; the last holds to the makespan)")
      .def_property_readonly("events", &PlanResult::events)
      .def("to_json", &PlanResult::to_json, py::arg("poses") = "auto",
           "The plan JSON of `voxplan plan --plan` (`poses` as its --plan-poses).")
      .def("to_html", &PlanResult::to_html, py::arg("viewer_page"),
           "The viewer page (docs/viewer.md) for this plan, from the built viewer's index.html.");
  m.def(
      "plan",
      [](py::handle voxels, std::size_t teams, const std::string& order, std::uint64_t seed,
         std::size_t depots, bool all_teams, std::int64_t depot_lead, std::int64_t claim_ahead,
         std::int64_t relay_moves, std::optional<std::int64_t> claim_spacing,
         const std::string& way_home, std::int64_t yield_hold, const std::string& slice_seed,
         py::object progress, const std::string& name) {
        return plan_scenario(
            planning::make_scenario(name, geometry::Configuration(cells_from(voxels))), teams,
            order, seed, depots, all_teams, depot_lead, claim_ahead, relay_moves, claim_spacing,
            way_home, yield_hold, slice_seed, std::move(progress));
      },
      py::arg("voxels"), py::kw_only(), py::arg("teams"), py::arg("order") = "paper",
      py::arg("seed") = 1, py::arg("depots") = 0, py::arg("all_teams") = false,
      py::arg("depot_lead") = kDefaultDepotLead, py::arg("claim_ahead") = 0,
      py::arg("relay_moves") = 0, py::arg("claim_spacing") = py::none(),
      py::arg("way_home") = kDefaultWayHome, py::arg("yield_hold") = kDefaultYieldHold,
      py::arg("slice_seed") = kDefaultSliceSeed, py::arg("progress") = py::none(),
      py::arg("name") = "voxels",
      "Builds the voxels with `teams` teams as `voxplan plan` does (same plan for the same input "
      "and seed).");
  m.def(
      "plan_file",
      [](const std::string& path, std::size_t teams, const std::string& order, std::uint64_t seed,
         std::size_t depots, bool all_teams, std::int64_t depot_lead, std::int64_t claim_ahead,
         std::int64_t relay_moves, std::optional<std::int64_t> claim_spacing,
         const std::string& way_home, std::int64_t yield_hold, const std::string& slice_seed,
         py::object progress) {
        return plan_scenario(io::read_target(path), teams, order, seed, depots, all_teams,
                             depot_lead, claim_ahead, relay_moves, claim_spacing, way_home,
                             yield_hold, slice_seed, std::move(progress));
      },
      py::arg("path"), py::kw_only(), py::arg("teams"), py::arg("order") = "paper",
      py::arg("seed") = 1, py::arg("depots") = 0, py::arg("all_teams") = false,
      py::arg("depot_lead") = kDefaultDepotLead, py::arg("claim_ahead") = 0,
      py::arg("relay_moves") = 0, py::arg("claim_spacing") = py::none(),
      py::arg("way_home") = kDefaultWayHome, py::arg("yield_hold") = kDefaultYieldHold,
      py::arg("slice_seed") = kDefaultSliceSeed, py::arg("progress") = py::none(),
      "plan() for a scenario JSON or a voxel file.");
  m.def(
      "sweep",
      [](const std::vector<std::string>& paths, std::pair<std::size_t, std::size_t> teams,
         const std::vector<std::string>& orders, const std::vector<std::uint64_t>& seeds,
         const std::vector<std::size_t>& depots, std::size_t jobs, py::object progress) {
        std::vector<planning::Scenario> scenarios;
        for (const std::string& path : paths) scenarios.push_back(io::read_target(path));
        planning::SweepAxes axes;
        axes.orders.clear();
        for (const std::string& name : orders) {
          const auto kind = planning::order_kind_named(name);
          if (!kind) throw py::value_error("orders must be \"paper\" or \"sorted\"");
          axes.orders.push_back(*kind);
        }
        if (teams.first == 0 || teams.second < teams.first)
          throw py::value_error("teams must be a range (first, last) with 1 <= first <= last");
        axes.teams_min = teams.first;
        axes.teams_max = teams.second;
        axes.seeds = seeds;
        axes.depots = depots;
        const auto runs = planning::sweep_runs(scenarios.size(), axes);
        Progress report(std::move(progress));
        const auto results = report.run([&] {
          return planning::run_sweep(
              scenarios, runs, planning::ConstructionOptions{},
              jobs > 0 ? jobs : std::max(1u, std::thread::hardware_concurrency()),
              [&report](std::size_t done, std::size_t total) {
                report("sweep", static_cast<double>(done) / static_cast<double>(total));
              });
        });
        std::ostringstream csv;
        io::write_sweep_csv(csv, scenarios, results);
        return csv.str();
      },
      py::arg("paths"), py::kw_only(),
      py::arg("teams") = std::pair<std::size_t, std::size_t>{1, 16},
      py::arg("orders") = std::vector<std::string>{"paper", "sorted"},
      py::arg("seeds") = std::vector<std::uint64_t>{1},
      py::arg("depots") = std::vector<std::size_t>{0}, py::arg("jobs") = 0,
      py::arg("progress") = py::none(),
      "Builds every scenario for teams first..last in each order, seed and depot count, as "
      "`voxplan "
      "sweep` does; returns its CSV text.");
  m.def(
      "verify_plan",
      [](const std::string& scenario_json, const std::string& plan_json, bool deliveries) {
        const planning::Scenario scenario = io::parse_scenario(scenario_json, "scenario");
        const planning::Plan plan = io::parse_plan(plan_json, "plan");
        py::gil_scoped_release release;
        const planning::PlanVerdict verdict = planning::verify_plan(
            scenario, plan,
            planning::PlanExpectations{
                {},
                deliveries ? planning::PlanMode::deliveries : planning::PlanMode::construction});
        return std::pair<bool, std::string>(static_cast<bool>(verdict),
                                            verdict ? std::string("valid") : verdict.message);
      },
      py::arg("scenario_json_text"), py::arg("plan_json_text"), py::kw_only(),
      py::arg("deliveries") = false,
      "Checks a plan with the independent verifier: (valid, message).");
  m.attr("__version__") = VOXPLAN_VERSION;
}
