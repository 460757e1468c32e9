// The flat C API (voxplan.h) over the libraries: every entry point catches everything, so no C++
// exception crosses into C, and reports it as a status and a message.
#include <cstring>
#include <new>
#include <sstream>
#include <string>

#include "voxplan.h"
#include "voxplan/error.hpp"
#include "voxplan/graphs/build_order.hpp"
#include "voxplan/io/order_json.hpp"
#include "voxplan/io/plan_json.hpp"
#include "voxplan/io/scenario_json.hpp"
#include "voxplan/io/target.hpp"
#include "voxplan/planning/construction/construction.hpp"
#include "voxplan/planning/verify/plan_verifier.hpp"

struct voxplan_voxels {
  std::vector<std::int32_t> xyz;
};

struct voxplan_plan {
  voxplan::planning::PlanAsAsked built;
};

namespace {

using namespace voxplan;

thread_local std::string last_error;

voxplan_status fail(voxplan_status status, const std::string& message) {
  last_error = message;
  return status;
}

/// Runs `call`, turning every exception into a status and a message.
template <class Call>
voxplan_status guarded(Call&& call) {
  try {
    last_error.clear();
    call();
    return VOXPLAN_OK;
  } catch (const Cancelled& e) {
    return fail(VOXPLAN_CANCELLED, e.what());
  } catch (const planning::BuildStalled& e) {
    return fail(VOXPLAN_FAILED, e.what());
  } catch (const Error& e) {
    return fail(VOXPLAN_BAD_INPUT, e.what());
  } catch (const std::invalid_argument& e) {
    return fail(VOXPLAN_BAD_INPUT, e.what());
  } catch (const std::bad_alloc&) {
    return fail(VOXPLAN_FAILED, "out of memory");
  } catch (const std::exception& e) {
    return fail(VOXPLAN_FAILED, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(VOXPLAN_FAILED, "internal error");
  }
}

char* copy_of(const std::string& text, std::size_t* length) {
  char* out = static_cast<char*>(std::malloc(text.size() + 1));
  if (out == nullptr) throw std::bad_alloc();
  std::memcpy(out, text.c_str(), text.size() + 1);
  if (length != nullptr) *length = text.size();
  return out;
}

std::vector<geometry::Cell> cells_of(const std::int32_t* voxels, std::size_t count) {
  std::vector<geometry::Cell> cells(count);
  for (std::size_t i = 0; i < count; ++i)
    cells[i] = {voxels[3 * i], voxels[3 * i + 1], voxels[3 * i + 2]};
  return cells;
}

io::MeshTargetOptions mesh_options(const voxplan_voxelize_options* o) {
  io::MeshTargetOptions options;
  if (o == nullptr) return options;
  if (o->resolution > 0) options.resolution = o->resolution;
  if (o->pitch > 0) options.pitch = o->pitch;
  if (o->up != 'z' && o->up != 'y') throw std::invalid_argument("up must be 'z' or 'y'");
  options.up = o->up == 'y' ? io::UpAxis::y : io::UpAxis::z;
  options.read.repair = o->repair != 0;
  options.keep_grounded_only = o->keep_grounded != 0;
  return options;
}

/// The library's progress, reported to the C callback; 0 from it cancels.
struct Progress {
  voxplan_progress_fn callback;
  void* context;
  void operator()(const char* phase, double fraction) const {
    if (callback != nullptr && callback(phase, fraction, context) == 0)
      throw Cancelled("cancelled by the progress callback");
  }
};

voxplan_voxels* voxels_of(const planning::Scenario& s) {
  auto* out = new voxplan_voxels;
  for (const geometry::Cell& c : s.target.cells()) out->xyz.insert(out->xyz.end(), {c.x, c.y, c.z});
  return out;
}

voxplan_status plan_scenario(planning::Scenario scenario, const voxplan_plan_options* o,
                             voxplan_progress_fn callback, void* context, voxplan_plan** out) {
  planning::ConstructionOptions options;
  options.teams = o->teams;
  options.seed = o->seed;
  const std::string order = o->order == nullptr ? "paper" : o->order;
  const auto kind = planning::order_kind_named(order);
  if (!kind) throw std::invalid_argument("order must be \"paper\" or \"sorted\"");
  options.order = *kind;
  if (o->depots > 0) scenario = planning::with_default_depots(std::move(scenario), o->depots);
  const Progress progress{callback, context};
  options.progress = [&progress](std::size_t placed, std::size_t total) {
    progress("plan", static_cast<double>(placed) / static_cast<double>(total > 0 ? total : 1));
  };
  auto plan = std::make_unique<voxplan_plan>();
  plan->built =
      planning::plan_as_asked(scenario, options, o->all_teams ? 0.0 : planning::kUsefulTeamsFactor);
  *out = plan.release();
  return VOXPLAN_OK;
}

}  // namespace

extern "C" {

const char* voxplan_last_error(void) { return last_error.c_str(); }
const char* voxplan_version(void) { return VOXPLAN_VERSION; }

size_t voxplan_voxels_count(const voxplan_voxels* v) { return v ? v->xyz.size() / 3 : 0; }
const int32_t* voxplan_voxels_data(const voxplan_voxels* v) { return v ? v->xyz.data() : nullptr; }
void voxplan_voxels_free(voxplan_voxels* v) { delete v; }

void voxplan_voxelize_options_init(voxplan_voxelize_options* o) {
  if (o != nullptr) *o = {0.0, 0.0, 'z', 0, 0};
}

voxplan_status voxplan_voxelize(const double* vertices, size_t vertex_count,
                                const int32_t* triangles, size_t triangle_count,
                                const voxplan_voxelize_options* options,
                                voxplan_progress_fn progress, void* context, voxplan_voxels** out) {
  if (out == nullptr || options == nullptr || (vertex_count > 0 && vertices == nullptr) ||
      (triangle_count > 0 && triangles == nullptr))
    return fail(VOXPLAN_BAD_ARGUMENT, "voxplan_voxelize: a null pointer");
  *out = nullptr;
  return guarded([&] {
    io::MeshArrays mesh;
    for (size_t i = 0; i < vertex_count; ++i)
      mesh.vertices.push_back({vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]});
    for (size_t i = 0; i < triangle_count; ++i) {
      for (int k = 0; k < 3; ++k)
        if (triangles[3 * i + k] < 0)
          throw std::invalid_argument("triangle " + std::to_string(i) + " has a negative index");
      mesh.faces.push_back({static_cast<std::size_t>(triangles[3 * i]),
                            static_cast<std::size_t>(triangles[3 * i + 1]),
                            static_cast<std::size_t>(triangles[3 * i + 2])});
    }
    io::MeshTargetOptions o = mesh_options(options);
    const Progress report{progress, context};
    o.progress = [&report](double f) { report("voxelise", f); };
    *out = voxels_of(io::voxelize_mesh(std::move(mesh), "mesh", o).scenario);
  });
}

voxplan_status voxplan_read_voxels(const char* path, const voxplan_voxelize_options* mesh,
                                   voxplan_voxels** out) {
  if (path == nullptr || out == nullptr)
    return fail(VOXPLAN_BAD_ARGUMENT, "voxplan_read_voxels: a null pointer");
  *out = nullptr;
  return guarded([&] { *out = voxels_of(io::read_target(path, mesh_options(mesh))); });
}

void voxplan_plan_options_init(voxplan_plan_options* o) {
  if (o != nullptr) *o = {1, "paper", 1, 0, 0};  // the seed is the CLI's default
}

voxplan_status voxplan_plan_voxels(const int32_t* voxels, size_t count, const char* name,
                                   const voxplan_plan_options* options,
                                   voxplan_progress_fn progress, void* context,
                                   voxplan_plan** out) {
  if (out == nullptr || options == nullptr || (count > 0 && voxels == nullptr))
    return fail(VOXPLAN_BAD_ARGUMENT, "voxplan_plan_voxels: a null pointer");
  *out = nullptr;
  return guarded([&] {
    plan_scenario(planning::make_scenario(name ? name : "voxels",
                                          geometry::Configuration(cells_of(voxels, count))),
                  options, progress, context, out);
  });
}

voxplan_status voxplan_plan_file(const char* path, const voxplan_plan_options* options,
                                 voxplan_progress_fn progress, void* context, voxplan_plan** out) {
  if (path == nullptr || out == nullptr || options == nullptr)
    return fail(VOXPLAN_BAD_ARGUMENT, "voxplan_plan_file: a null pointer");
  *out = nullptr;
  return guarded([&] { plan_scenario(io::read_target(path), options, progress, context, out); });
}

int64_t voxplan_plan_makespan(const voxplan_plan* p) {
  return p ? p->built.result.plan.makespan : 0;
}
int64_t voxplan_plan_build_time(const voxplan_plan* p) {
  return p ? p->built.result.build_time : 0;
}
int64_t voxplan_plan_lower_bound(const voxplan_plan* p) {
  return p ? p->built.result.bounds.lower() : 0;
}
size_t voxplan_plan_teams(const voxplan_plan* p) { return p ? p->built.result.teams : 0; }

voxplan_status voxplan_plan_json(const voxplan_plan* plan, char** json, size_t* length) {
  if (plan == nullptr || json == nullptr)
    return fail(VOXPLAN_BAD_ARGUMENT, "voxplan_plan_json: a null pointer");
  *json = nullptr;
  return guarded([&] {
    std::ostringstream text;
    io::write_plan_json(text, plan->built.result.plan);
    *json = copy_of(text.str(), length);
  });
}

void voxplan_plan_free(voxplan_plan* plan) { delete plan; }

voxplan_status voxplan_build_order_json(const int32_t* voxels, size_t count, char** json,
                                        size_t* length) {
  if (json == nullptr || (count > 0 && voxels == nullptr))
    return fail(VOXPLAN_BAD_ARGUMENT, "voxplan_build_order_json: a null pointer");
  *json = nullptr;
  return guarded([&] {
    const geometry::Configuration configuration(cells_of(voxels, count));
    std::ostringstream text;
    io::write_order_json(text, configuration, graphs::compute_build_order(configuration));
    *json = copy_of(text.str(), length);
  });
}

voxplan_status voxplan_verify_plan(const char* scenario_json, const char* plan_json, int deliveries,
                                   int* valid, char** message) {
  if (scenario_json == nullptr || plan_json == nullptr || valid == nullptr || message == nullptr)
    return fail(VOXPLAN_BAD_ARGUMENT, "voxplan_verify_plan: a null pointer");
  *message = nullptr;
  return guarded([&] {
    const planning::Scenario scenario = io::parse_scenario(scenario_json, "scenario");
    const planning::Plan plan = io::parse_plan(plan_json, "plan");
    const planning::PlanVerdict verdict = planning::verify_plan(
        scenario, plan,
        planning::PlanExpectations{
            {}, deliveries ? planning::PlanMode::deliveries : planning::PlanMode::construction});
    *valid = verdict ? 1 : 0;
    *message = copy_of(verdict ? std::string("valid") : verdict.message, nullptr);
  });
}

void voxplan_string_free(char* text) { std::free(text); }

}  // extern "C"
