/* The C API, called from C (this file is compiled as C99, not C++): voxelise a mesh in memory,
 * plan a scenario file and compare the JSON with the CLI's, verify it, cancel a long plan from the
 * progress callback (and measure how soon the call returns), and get statuses and messages for bad
 * input and null pointers. Usage: test_c_api EXAMPLES_DIR CLI_PLAN_JSON */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "voxplan.h"

static int failures = 0;
#define CHECK(cond, ...) \
  do {                   \
    if (cond) {          \
      printf("ok   ");   \
    } else {             \
      printf("FAIL ");   \
      ++failures;        \
    }                    \
    printf(__VA_ARGS__); \
    printf("\n");        \
  } while (0)

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static char* slurp(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char* text = malloc((size_t)n + 1);
  size_t got = fread(text, 1, (size_t)n, f);
  text[got] = '\0';
  fclose(f);
  return text;
}

struct progress_log {
  int calls;
  double stop_at;
  double asked_to_stop;
};

static int on_progress(const char* phase, double fraction, void* context) {
  struct progress_log* log = context;
  ++log->calls;
  if (strcmp(phase, "plan") == 0 && log->stop_at >= 0 && fraction >= log->stop_at) {
    log->asked_to_stop = now();
    return 0;
  }
  return 1;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: test_c_api EXAMPLES_DIR CLI_PLAN_JSON\n");
    return 2;
  }
  char path[4096];
  printf("voxplan %s\n", voxplan_version());

  /* A 3 x 2 x 4 box as a CAD program holds it. */
  double vertices[8 * 3];
  for (int i = 0; i < 8; ++i) {
    vertices[3 * i] = (i & 1) ? 3.0 : 0.0;
    vertices[3 * i + 1] = (i & 2) ? 2.0 : 0.0;
    vertices[3 * i + 2] = (i & 4) ? 4.0 : 0.0;
  }
  const int32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                               {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  int32_t triangles[12 * 3];
  for (int q = 0; q < 6; ++q) {
    const int32_t t[6] = {quads[q][0], quads[q][1], quads[q][2],
                          quads[q][0], quads[q][2], quads[q][3]};
    memcpy(triangles + 6 * q, t, sizeof t);
  }
  voxplan_voxelize_options mesh;
  voxplan_voxelize_options_init(&mesh);
  mesh.pitch = 1.0;
  voxplan_voxels* voxels = NULL;
  struct progress_log log = {0, -1.0, 0.0};
  voxplan_status s =
      voxplan_voxelize(vertices, 8, triangles, 12, &mesh, on_progress, &log, &voxels);
  CHECK(s == VOXPLAN_OK && voxplan_voxels_count(voxels) == 24,
        "a box voxelises to 24 cells (%d: %s)", (int)s, voxplan_last_error());
  const int32_t* cells = voxplan_voxels_data(voxels);
  int lowest = 1 << 30;
  for (size_t i = 0; i < voxplan_voxels_count(voxels); ++i)
    if (cells[3 * i + 2] < lowest) lowest = cells[3 * i + 2];
  CHECK(lowest == 1, "its lowest layer is z = 1");

  /* An open mesh: a status and a message naming the problem. */
  voxplan_voxels* none = NULL;
  s = voxplan_voxelize(vertices, 8, triangles, 11, &mesh, NULL, NULL, &none);
  CHECK(s == VOXPLAN_BAD_INPUT && none == NULL && strstr(voxplan_last_error(), "not closed"),
        "an open mesh is refused: \"%s\"", voxplan_last_error());

  /* Plan a scenario file as the CLI did (both with their default seed, 1), and compare the JSON. */
  voxplan_plan_options options;
  voxplan_plan_options_init(&options);
  options.teams = 4;
  snprintf(path, sizeof path, "%s/block_6x6x6.json", argv[1]);
  voxplan_plan* plan = NULL;
  s = voxplan_plan_file(path, &options, NULL, NULL, &plan);
  CHECK(s == VOXPLAN_OK, "plan_file (%s)", voxplan_last_error());
  char* json = NULL;
  size_t length = 0;
  s = voxplan_plan_json(plan, &json, &length);
  char* expected = slurp(argv[2]);
  CHECK(s == VOXPLAN_OK && expected && strcmp(json, expected) == 0,
        "the plan JSON is the CLI's, byte for byte (%zu bytes)", length);
  CHECK(voxplan_plan_makespan(plan) >= voxplan_plan_build_time(plan) &&
            voxplan_plan_build_time(plan) >= voxplan_plan_lower_bound(plan) &&
            voxplan_plan_teams(plan) == 4,
        "makespan %lld >= build time %lld >= bound %lld", (long long)voxplan_plan_makespan(plan),
        (long long)voxplan_plan_build_time(plan), (long long)voxplan_plan_lower_bound(plan));
  char* scenario = slurp(path);
  int valid = 0;
  char* message = NULL;
  s = voxplan_verify_plan(scenario, json, 0, &valid, &message);
  CHECK(s == VOXPLAN_OK && valid == 1, "the verifier accepts it (%s)",
        message ? message : voxplan_last_error());
  voxplan_string_free(message);
  *strchr(json + strlen(json) / 2, ':') = '#';  // a structural character: no longer JSON
  s = voxplan_verify_plan(scenario, json, 0, &valid, &message);
  CHECK(s == VOXPLAN_BAD_INPUT && strstr(voxplan_last_error(), "malformed JSON"),
        "a garbled plan: \"%s\"", voxplan_last_error());
  voxplan_string_free(json);
  free(expected);
  free(scenario);
  voxplan_plan_free(plan);

  /* G_C and the order of the box. */
  char* order = NULL;
  s = voxplan_build_order_json(cells, voxplan_voxels_count(voxels), &order, NULL);
  CHECK(s == VOXPLAN_OK && strstr(order, "\"order\""), "the order JSON");
  voxplan_string_free(order);

  /* Cancel a long plan (a 12 x 12 x 8 block, 8 teams) a third of the way in. */
  int32_t* block = malloc(sizeof(int32_t) * 3 * 12 * 12 * 8);
  size_t n = 0;
  for (int z = 1; z <= 8; ++z)
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 12; ++x) {
        block[3 * n] = x;
        block[3 * n + 1] = y;
        block[3 * n + 2] = z;
        ++n;
      }
  options.teams = 8;
  log.calls = 0;
  log.stop_at = 0.33;
  const double started = now();
  s = voxplan_plan_voxels(block, n, "block", &options, on_progress, &log, &plan);
  const double returned = now();
  CHECK(s == VOXPLAN_CANCELLED && plan == NULL, "cancelled: \"%s\"", voxplan_last_error());
  CHECK(returned - log.asked_to_stop < 0.1,
        "the call returned %.2f ms after the callback said stop (%.2f s into the plan, %d reports)",
        1000 * (returned - log.asked_to_stop), returned - started, log.calls);
  free(block);

  /* Null pointers and bad options. */
  CHECK(voxplan_plan_file(NULL, &options, NULL, NULL, &plan) == VOXPLAN_BAD_ARGUMENT,
        "a null path: \"%s\"", voxplan_last_error());
  options.teams = 0;
  s = voxplan_plan_voxels(cells, voxplan_voxels_count(voxels), NULL, &options, NULL, NULL, &plan);
  CHECK(s == VOXPLAN_BAD_INPUT && strstr(voxplan_last_error(), "teams"), "no teams: \"%s\"",
        voxplan_last_error());
  snprintf(path, sizeof path, "%s/no_such_file.json", argv[1]);
  options.teams = 1;
  s = voxplan_plan_file(path, &options, NULL, NULL, &plan);
  CHECK(s == VOXPLAN_BAD_INPUT && strstr(voxplan_last_error(), "no_such_file.json"),
        "a missing file: \"%s\"", voxplan_last_error());
  voxplan_voxels_free(voxels);

  printf(failures ? "C API: %d checks failed\n" : "C API: all checks passed\n", failures);
  return failures ? 1 : 0;
}
