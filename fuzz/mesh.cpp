// Fuzz harness: a mesh file through read_mesh — the header checks, CGAL's reader and the
// validation (closed, manifold, oriented, not self-intersecting) — once as it is and once with
// --repair. One source, one harness per format: VOXPLAN_FUZZ_MESH_EXTENSION is ".off", ".obj",
// ".stl" or ".ply" (CGAL reads meshes from files, so the input goes to a file of this process).
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "harness.hpp"
#include "voxplan/io/mesh_io.hpp"

#ifndef VOXPLAN_FUZZ_MESH_EXTENSION
#error "define VOXPLAN_FUZZ_MESH_EXTENSION"
#endif

namespace {
const std::string& input_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/voxplan_fuzz_" + std::to_string(getpid()) +
           VOXPLAN_FUZZ_MESH_EXTENSION;
  }();
  return path;
}
struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(input_path().c_str()); }
} remove_at_exit;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const bool repair : {false, true}) {
    voxplan::io::MeshReadOptions options;
    options.repair = repair;
    voxplan::fuzz::refuse_or_accept([&] { voxplan::io::read_mesh(input_path(), options); });
  }
  return 0;
}
