/* voxplan's flat C API (C99): the CLI's functions for any FFI — Rhino/Grasshopper (P/Invoke), Unity,
 * ctypes, Julia. Opaque handles, a status per call with a message (voxplan_last_error), callbacks as
 * a function pointer plus a context pointer; no C++ exception crosses this boundary.
 * Library: libvoxplan_c.so. README, "C API". */
#ifndef VOXPLAN_H
#define VOXPLAN_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define VOXPLAN_C_API __declspec(dllexport)
#else
#define VOXPLAN_C_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* What a call did. On anything but VOXPLAN_OK, voxplan_last_error() says why (one line). */
typedef enum voxplan_status {
  VOXPLAN_OK = 0,
  VOXPLAN_BAD_INPUT = 1,  /* input voxplan refuses: a bad file, mesh, scenario or option */
  VOXPLAN_CANCELLED = 2,  /* the progress callback returned 0 */
  VOXPLAN_FAILED = 3,     /* the planner could not finish (a stalled build), or out of memory */
  VOXPLAN_BAD_ARGUMENT = 4 /* a null pointer where a value was needed */
} voxplan_status;

/* Called now and then by long calls with the phase ("voxelise", "plan") and the fraction done;
 * return 0 to cancel the call (it then returns VOXPLAN_CANCELLED promptly), non-zero to go on. */
typedef int (*voxplan_progress_fn)(const char* phase, double fraction, void* context);

/* The message of the last call on this thread that did not return VOXPLAN_OK ("" if none). Valid
 * until the next call on this thread. */
VOXPLAN_C_API const char* voxplan_last_error(void);
VOXPLAN_C_API const char* voxplan_version(void);

/* Voxels: n cells, three int32 each (x, y, z), z >= 1. */
typedef struct voxplan_voxels voxplan_voxels;
VOXPLAN_C_API size_t voxplan_voxels_count(const voxplan_voxels* voxels);
VOXPLAN_C_API const int32_t* voxplan_voxels_data(const voxplan_voxels* voxels);
VOXPLAN_C_API void voxplan_voxels_free(voxplan_voxels* voxels);

/* How a mesh becomes voxels: exactly one of resolution (cells along the longest side) and pitch
 * (cell size, mesh units) is > 0; up is 'z' or 'y'. */
typedef struct voxplan_voxelize_options {
  double resolution;
  double pitch;
  char up;
  int repair;
  int keep_grounded;
} voxplan_voxelize_options;
VOXPLAN_C_API void voxplan_voxelize_options_init(voxplan_voxelize_options* options);

/* Voxelises a closed mesh in memory (vertex_count x 3 doubles, triangle_count x 3 indices) with
 * the checks, repairs and grid of `voxplan voxelize`. progress may be NULL. */
VOXPLAN_C_API voxplan_status voxplan_voxelize(const double* vertices, size_t vertex_count,
                                              const int32_t* triangles, size_t triangle_count,
                                              const voxplan_voxelize_options* options,
                                              voxplan_progress_fn progress, void* context,
                                              voxplan_voxels** out);
/* The voxels of a scenario JSON or a voxel file; a mesh file with options (may be NULL then). */
VOXPLAN_C_API voxplan_status voxplan_read_voxels(const char* path,
                                                 const voxplan_voxelize_options* mesh_options,
                                                 voxplan_voxels** out);

/* A build by teams of robots. */
typedef struct voxplan_plan voxplan_plan;
typedef struct voxplan_plan_options {
  size_t teams;       /* teams asked for (>= 1) */
  const char* order;  /* "paper" (G_C) or "sorted"; NULL: "paper" */
  uint64_t seed;      /* draws the endpoints (voxplan plan --seed); voxplan_plan_options_init: 1 */
  size_t depots;      /* 0: the scenario's depots */
  int all_teams;      /* non-zero: no cap at about 3 k* (voxplan plan --all-teams) */
} voxplan_plan_options;
VOXPLAN_C_API void voxplan_plan_options_init(voxplan_plan_options* options);

/* Builds voxels (count x 3 int32) as `voxplan plan` does; name is the plan's scenario name (NULL:
 * "voxels"). */
VOXPLAN_C_API voxplan_status voxplan_plan_voxels(const int32_t* voxels, size_t count, const char* name,
                                          const voxplan_plan_options* options,
                                          voxplan_progress_fn progress, void* context,
                                          voxplan_plan** out);
/* The same for a scenario JSON or a voxel file: the same plan as `voxplan plan PATH` for the same
 * options and seed. */
VOXPLAN_C_API voxplan_status voxplan_plan_file(const char* path, const voxplan_plan_options* options,
                                               voxplan_progress_fn progress, void* context,
                                               voxplan_plan** out);
VOXPLAN_C_API int64_t voxplan_plan_makespan(const voxplan_plan* plan);
VOXPLAN_C_API int64_t voxplan_plan_build_time(const voxplan_plan* plan);
VOXPLAN_C_API int64_t voxplan_plan_lower_bound(const voxplan_plan* plan);
VOXPLAN_C_API size_t voxplan_plan_teams(const voxplan_plan* plan);
/* The plan JSON of `voxplan plan --plan` (NUL-terminated; free it with voxplan_string_free). */
VOXPLAN_C_API voxplan_status voxplan_plan_json(const voxplan_plan* plan, char** json, size_t* length);
VOXPLAN_C_API void voxplan_plan_free(voxplan_plan* plan);

/* The order JSON of `voxplan order --json` for voxels. */
VOXPLAN_C_API voxplan_status voxplan_build_order_json(const int32_t* voxels, size_t count, char** json,
                                                      size_t* length);
/* Checks a plan with the independent verifier: *valid is 1 or 0, *message (free it) says why. */
VOXPLAN_C_API voxplan_status voxplan_verify_plan(const char* scenario_json, const char* plan_json,
                                                 int deliveries, int* valid, char** message);
VOXPLAN_C_API void voxplan_string_free(char* text);

#ifdef __cplusplus
}
#endif

#endif /* VOXPLAN_H */
