// The voxplan command line, run as a user would: exit codes, one-line errors, files it writes.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace {

struct CommandResult {
  int exit_code;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Files private to the running test, so tests can run in parallel.
std::string temp(const std::string& name) {
  return ::testing::TempDir() + "voxplan_cli_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name;
}

CommandResult voxplan(const std::string& arguments) {
  const std::string out = temp("stdout"), err = temp("stderr");
  const std::string cmd =
      std::string(VOXPLAN_BINARY) + " " + arguments + " > " + out + " 2> " + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string write_temp(const std::string& name, const std::string& content) {
  const std::string path = temp(name);
  std::ofstream(path) << content;
  return path;
}

std::string example(const std::string& name) {
  return std::string(VOXPLAN_SOURCE_DIR) + "/examples/" + name;
}

// Bad input: exit code 2 and exactly one line on stderr that names the problem.
void expect_bad_input(const std::string& arguments, const std::string& problem) {
  const CommandResult r = voxplan(arguments);
  EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
}

TEST(Cli, OrderAndVerifyEveryExample) {
  const std::pair<std::string, int> examples[] = {{"block_6x6x6", 216},
                                                  {"four_pillars_3x3x6", 216},
                                                  {"nine_pillars_2x2x6", 216},
                                                  {"fig3_hanging_layers", 13},
                                                  {"bridge_with_curtain", 62}};
  for (const auto& [name, voxels] : examples) {
    const std::string json = temp(name + ".order.json"), dot = temp(name + ".dot"),
                      slices = temp(name + ".slices.dot");
    const CommandResult order = voxplan("order " + example(name + ".json") + " --json " + json +
                                        " --dot " + dot + " --slice-dot " + slices);
    ASSERT_EQ(order.exit_code, 0) << order.err;
    EXPECT_NE(order.out.find(": " + std::to_string(voxels) + " voxels"), std::string::npos)
        << order.out;
    for (const char* line : {"slice graph:", "flips:", "G_C:", "holes:", "overhangs:", "time:"}) {
      EXPECT_NE(order.out.find(line), std::string::npos) << line;
    }
    const CommandResult verify = voxplan("verify-order " + example(name + ".json") + " " + json);
    EXPECT_EQ(verify.exit_code, 0) << verify.out;
    EXPECT_NE(verify.out.find("verdict: valid"), std::string::npos);
    for (const std::string& file : {dot, slices}) {
      EXPECT_NE(slurp(file).find("digraph"), std::string::npos);
      if (std::system("command -v dot > /dev/null 2>&1") == 0) {
        EXPECT_EQ(std::system(("dot -Tsvg " + file + " -o " + file + ".svg").c_str()), 0) << file;
      }
    }
  }
}

TEST(Cli, Fig3ReportsItsFlips) {
  const CommandResult r = voxplan("order " + example("fig3_hanging_layers.json"));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("flips: 2"), std::string::npos) << r.out;
}

TEST(Cli, VerifyOrderFindsATamperedOrder) {
  const std::string scenario = write_temp("row.json", R"({"voxels": [[0,0,1],[1,0,1],[2,0,1]]})");
  const std::string bad = write_temp("row.order.json", R"({"order": [[0,0,1],[2,0,1],[1,0,1]]})");
  const CommandResult r = voxplan("verify-order " + scenario + " " + bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("tight_gap"), std::string::npos) << r.out;
  const std::string dag = write_temp("row.dag.json", R"({"order": [[0,0,1],[1,0,1],[2,0,1]],
      "nodes": [{"id": 0, "voxels": [[0,0,1]], "predecessors": []}, {"id": 1, "voxels": [[2,0,1]], "predecessors": []},
                {"id": 2, "voxels": [[1,0,1]], "predecessors": [0]}]})");
  const CommandResult r2 = voxplan("verify-order " + scenario + " " + dag);
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_NE(r2.out.find("every interleaving): INVALID"), std::string::npos) << r2.out;
}

TEST(Cli, BadInputUnreadableFile) {
  expect_bad_input("order /nonexistent.json", "cannot open file");
}
TEST(Cli, BadInputMalformedJson) {
  expect_bad_input("order " + write_temp("m.json", "{\"voxels\": [[0,0,1]"), "malformed JSON");
}
TEST(Cli, BadInputNonInteger) {
  expect_bad_input("order " + write_temp("f.json", R"({"voxels": [[0,0,1.5]]})"),
                   "is not an integer");
}
TEST(Cli, BadInputDuplicate) {
  expect_bad_input("order " + write_temp("d.json", R"({"voxels": [[0,0,1],[0,0,1]]})"),
                   "duplicate voxel");
}
TEST(Cli, BadInputBelowTheFirstLayer) {
  expect_bad_input("order " + write_temp("z.json", R"({"voxels": [[0,0,0]]})"), "z < 1");
}
TEST(Cli, BadInputEmpty) {
  expect_bad_input("order " + write_temp("e.json", R"({"voxels": []})"), "empty");
}
TEST(Cli, BadInputFloatingVoxels) {
  expect_bad_input("order " + write_temp("fl.json", R"({"voxels": [[0,0,1],[4,4,3]]})"),
                   "not connected to the base: (4, 4, 3)");
}
TEST(Cli, BadUsage) {
  expect_bad_input("", "missing command");
  expect_bad_input("frobnicate", "unknown command");
  expect_bad_input("order", "SCENARIO is required");
  expect_bad_input("order " + example("block_6x6x6.json") + " --bogus 1",
                   "not expected: 1 --bogus");
  expect_bad_input("order " + example("block_6x6x6.json") + " --json", "--json: 1 required");
  expect_bad_input("verify-order " + example("block_6x6x6.json"), "ORDER_JSON is required");
  expect_bad_input("verify-order a b --samples x", "--samples: Value x not in range");
}
TEST(Cli, EveryCommandHasHelpAndTheProgramAVersion) {
  const CommandResult top = voxplan("--help");
  ASSERT_EQ(top.exit_code, 0) << top.err;
  for (const char* command : {"plan", "sweep", "order", "verify-order", "convert", "voxelize",
                              "deliveries", "verify-plan"}) {
    EXPECT_NE(top.out.find(std::string("  ") + command + " "), std::string::npos) << command;
    const CommandResult help = voxplan(std::string(command) + " --help");
    EXPECT_EQ(help.exit_code, 0) << command << ": " << help.err;
    EXPECT_NE(help.out.find(std::string("Usage: voxplan ") + command), std::string::npos)
        << help.out;
  }
  const CommandResult version = voxplan("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("voxplan ", 0), 0u) << version.out;
}

TEST(Cli, OptionsTakeTheirValueAfterAnEqualsSign) {
  const std::string scenario =
      write_temp("eq.json", R"({"name": "eq", "voxels": [[0,0,1],[1,0,1]]})");
  const CommandResult r = voxplan("plan " + scenario + " --teams=2 --order=sorted --seed=3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 teams, sorted order"), std::string::npos) << r.out;
}

TEST(Cli, BadOrderFile) {
  expect_bad_input("verify-order " + example("block_6x6x6.json") + " " +
                       write_temp("bo.json", R"({"nodes": []})"),
                   "missing \"order\"");
}
TEST(Cli, ConvertsThroughEveryVoxelFormatAndOrdersVoxelFiles) {
  std::string from = example("bridge_with_curtain.json");
  for (const char* ext : {".vox", ".binvox", ".txt", ".json"}) {
    const std::string to = temp(std::string("bridge") + ext);
    const CommandResult r = voxplan("convert " + from + " -o " + to);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("(62 voxels)"), std::string::npos) << r.out;
    const CommandResult order = voxplan("order " + to + " --json " + to + ".order.json");
    ASSERT_EQ(order.exit_code, 0) << order.err;
    EXPECT_NE(order.out.find("flips: 3"), std::string::npos) << order.out;
    EXPECT_EQ(voxplan("verify-order " + to + " " + to + ".order.json").exit_code, 0);
    from = to;
  }
}
TEST(Cli, BadVoxelFiles) {
  expect_bad_input("order " + write_temp("bad.vox", "VOXX"), "not a MagicaVoxel file");
  expect_bad_input("order " + write_temp("bad.binvox", "#binvox 1\ndim 2 2 2\ndata\n"),
                   "truncated");
  expect_bad_input("order " + write_temp("bad.txt", "1 2\n"), "line 1");
  expect_bad_input("convert " + example("block_6x6x6.json") + " -o " + temp("x.dxf"),
                   "unknown extension");
  expect_bad_input("convert " + example("block_6x6x6.json"), "--output is required");
}
// Two unit-aligned boxes as an OFF mesh: one standing on z = 0, one floating above it (optional).
std::string box_mesh(const std::string& name, bool with_floating_box) {
  std::ostringstream off;
  const int boxes = with_floating_box ? 2 : 1;
  off << "OFF\n" << 8 * boxes << " " << 12 * boxes << " 0\n";
  const double lo[2][3] = {{0, 0, 0}, {0, 0, 5}}, hi[2][3] = {{4, 3, 2}, {2, 2, 7}};
  for (int b = 0; b < boxes; ++b)
    for (int k = 0; k < 8; ++k)
      off << (k & 1 ? hi[b][0] : lo[b][0]) << " " << (k & 2 ? hi[b][1] : lo[b][1]) << " "
          << (k & 4 ? hi[b][2] : lo[b][2]) << "\n";
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int b = 0; b < boxes; ++b)
    for (const auto& q : quads) {
      off << "3 " << 8 * b + q[0] << " " << 8 * b + q[1] << " " << 8 * b + q[2] << "\n";
      off << "3 " << 8 * b + q[0] << " " << 8 * b + q[2] << " " << 8 * b + q[3] << "\n";
    }
  return write_temp(name, off.str());
}

TEST(Cli, VoxelizeWritesEveryFormatAndTimesItsPhases) {
  const std::string mesh = box_mesh("box.off", false);
  for (const char* ext : {".json", ".txt", ".binvox", ".vox"}) {
    const std::string out = temp(std::string("box") + ext);
    const CommandResult r = voxplan("voxelize " + mesh + " --pitch 1 --timings -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("voxels: 24"), std::string::npos) << r.out;
    std::istringstream lines(r.err);
    std::string line;
    for (const char* phase : {"read", "validate", "voxelise", "write"}) {
      ASSERT_TRUE(std::getline(lines, line));
      EXPECT_TRUE(line.rfind(std::string(phase) + ": ", 0) == 0 && line.size() > 4 &&
                  line.substr(line.size() - 2) == " s")
          << line;
    }
    EXPECT_FALSE(std::getline(lines, line)) << "extra stderr: " << line;
    const CommandResult order = voxplan("order " + out);
    EXPECT_EQ(order.exit_code, 0) << order.err;
    EXPECT_NE(order.out.find(": 24 voxels"), std::string::npos) << order.out;
  }
}

TEST(Cli, OrderTakesAMeshWithGridOptions) {
  const std::string mesh = box_mesh("box.off", false);
  const CommandResult r =
      voxplan("order " + mesh + " --resolution 8 --rotate 0,0,90 --json " + temp("o.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": 192 voxels"), std::string::npos)
      << r.out;  // pitch 4/8: 6 x 8 x 4 cells once rotated
  expect_bad_input("order " + mesh, "a mesh needs --resolution R or --pitch P");
  expect_bad_input("order " + mesh + " --pitch 1 --resolution 3", "--resolution excludes --pitch");
  expect_bad_input("order " + mesh + " --pitch -1", "--pitch: needs a positive number, not '-1'");
  expect_bad_input("order " + mesh + " --pitch 1 --rotate 1,2", "--rotate: At least 3 required");
}

// --slice-seed picks where each slice's BFS starts: the order JSON of a 20 x 20 slab starts at its
// corner with first and at its centre with central (and auto, a 400-voxel slice); a plan with
// central seeds passes verify-plan and says what it used.
TEST(Cli, SliceSeedChoosesWhereEachSliceStarts) {
  std::string voxels;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x)
      voxels += (voxels.empty() ? "" : ",") + std::string("[") + std::to_string(x) + "," +
                std::to_string(y) + ",1]";
  const std::string slab =
      write_temp("slab.json", R"({"name": "slab", "voxels": [)" + voxels + "]}");
  for (const auto& [seed, start] :
       {std::pair{"first", "[[0,0,1]"}, {"central", "[[9,9,1]"}, {"auto", "[[9,9,1]"}}) {
    const std::string json = temp(std::string("slab_order_") + seed + ".json");
    const CommandResult r = voxplan("order " + slab + " --slice-seed " + seed + " --json " + json);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(slurp(json).find(std::string("\"order\": ") + start), std::string::npos) << seed;
  }
  const std::string plan = temp("slab_plan.json");
  const CommandResult r =
      voxplan("plan " + slab + " --teams 4 --depots 4 --no-baseline --plan " + plan);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("slice seeds: central in slices of 400 voxels or more (automatic"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(voxplan("verify-plan " + slab + " " + plan).exit_code, 0);
  expect_bad_input("plan " + slab + " --teams 1 --slice-seed centre", "--slice-seed");
}

TEST(Cli, VoxelizeReportsAndDropsFloatingParts) {
  const std::string mesh = box_mesh("two.off", true);
  const CommandResult kept = voxplan("voxelize " + mesh + " --pitch 1 -o " + temp("all.json"));
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  EXPECT_NE(kept.out.find("floating: 8 voxels in 1 parts do not reach the base"), std::string::npos)
      << kept.out;
  expect_bad_input("order " + temp("all.json"), "not connected to the base");
  const CommandResult grounded =
      voxplan("voxelize " + mesh + " --pitch 1 --keep grounded -o " + temp("ground.json"));
  ASSERT_EQ(grounded.exit_code, 0) << grounded.err;
  EXPECT_NE(grounded.out.find("(dropped: --keep grounded)"), std::string::npos) << grounded.out;
  EXPECT_NE(grounded.out.find("voxels: 24"), std::string::npos) << grounded.out;
  EXPECT_EQ(voxplan("order " + temp("ground.json")).exit_code, 0);
}

TEST(Cli, VoxelizeRefusesBadMeshes) {
  expect_bad_input("voxelize /nonexistent.off --pitch 1 -o " + temp("x.json"), "cannot open file");
  expect_bad_input(
      "voxelize " + write_temp("g.off", "OFF\n3 1 0\n0 0 0\n") + " --pitch 1 -o " + temp("x.json"),
      "the header promises 3 vertices, more than its 16 bytes can hold");
  expect_bad_input("voxelize " + write_temp("g2.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n") +
                       " --pitch 1 -o " + temp("x.json"),
                   "cannot read the mesh");
  // A grid no planner could use (a typo's resolution) is refused before any work.
  const std::string cube = std::string(VOXPLAN_CGAL_DATA_FOR_CLI) + "/cube.off";
  if (std::ifstream(cube).good()) {
    expect_bad_input("voxelize " + cube + " --resolution 16000 -o " + temp("x.json"),
                     "16000 x 16000 x 16000), more than the limit of 268435456");
    expect_bad_input(
        "voxelize " + cube + " --resolution 20 --max-grid-cells 1000 -o " + temp("x.json"),
        "more than the limit of 1000");
    EXPECT_EQ(
        voxplan("voxelize " + cube + " --resolution 20 --max-grid-cells 10000 -o " + temp("x.json"))
            .exit_code,
        0);
  }
  // Headers CGAL 5.5's readers trust (they crashed, or allocated 21 GB, on these).
  expect_bad_input("voxelize " + write_temp("huge.off", "OFF\n900000000 900000000 0\n0 0 0\n") +
                       " --pitch 1 -o " + temp("x.json"),
                   "the header promises 900000000 vertices");
  const std::string ply_tail =
      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expect_bad_input("voxelize " +
                       write_temp("p1.ply",
                                  "ply\nformat ascii 1.0\nproperty float x\nelement vertex "
                                  "3\nproperty float y\nproperty float z\nelement face 1\n" +
                                      ply_tail) +
                       " --pitch 1 -o " + temp("x.json"),
                   "a PLY property comes before any element");
  expect_bad_input("voxelize " +
                       write_temp("p2.ply",
                                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty int "
                                  "x\nproperty float y\nproperty float z\nelement face 1\n" +
                                      ply_tail) +
                       " --pitch 1 -o " + temp("x.json"),
                   "PLY vertex coordinate x is int, not float or double");
  expect_bad_input("voxelize " +
                       write_temp("open.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n") +
                       " --pitch 1 -o " + temp("x.json"),
                   "not closed: 3 border edges");
  expect_bad_input("voxelize " + box_mesh("b.off", false) + " --pitch 1 -o " + temp("x.stl"),
                   "unknown extension");
  expect_bad_input(
      "voxelize " + box_mesh("b.off", false) + " --pitch 1 --keep all -o " + temp("x.json"),
      "--keep: all not in {grounded}");
  expect_bad_input("voxelize " + box_mesh("b.off", false) + " --pitch 100 -o " + temp("x.json"),
                   "covers no cell centre");
}

TEST(Cli, DeliveriesWriteAPlanThatVerifyPlanAccepts) {
  const std::string plan = temp("plan.json");
  const CommandResult r = voxplan("deliveries " + example("block_6x6x6.json") +
                                  " --robots 3 --tasks 2 --seed 4 --plan " + plan);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"makespan:", "expansions/s", "wrote"})
    EXPECT_NE(r.out.find(line), std::string::npos) << r.out;
  const CommandResult ok =
      voxplan("verify-plan " + example("block_6x6x6.json") + " " + plan + " --deliveries");
  EXPECT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_NE(ok.out.find("verdict: valid"), std::string::npos);
  // The mode is the caller's: checked as a construction, a delivery run is refused.
  const CommandResult as_build = voxplan("verify-plan " + example("block_6x6x6.json") + " " + plan);
  EXPECT_EQ(as_build.exit_code, 1) << as_build.out;
  EXPECT_NE(as_build.out.find("INVALID (contract)"), std::string::npos) << as_build.out;
  // Tamper: drop the first load event, so a hand-off has no voxel.
  std::string text = slurp(plan);
  const auto load = text.find("\"type\":\"load\"");
  ASSERT_NE(load, std::string::npos);
  const auto start = text.rfind('{', load), end = text.find('}', load);
  text.erase(start, end - start + 2);  // the event and its comma
  const std::string broken = write_temp("broken.json", text);
  const CommandResult bad =
      voxplan("verify-plan " + example("block_6x6x6.json") + " " + broken + " --deliveries");
  EXPECT_EQ(bad.exit_code, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("INVALID"), std::string::npos) << bad.out;
}
TEST(Cli, DeliveriesBadInput) {
  expect_bad_input("deliveries " + example("block_6x6x6.json") + " --robots 2",
                   "--tasks is required");
  expect_bad_input("deliveries " + example("block_6x6x6.json") + " --robots 0 --tasks 1",
                   "--robots: Value 0 not in range 1");
  expect_bad_input("verify-plan " + example("block_6x6x6.json") + " " +
                       write_temp("p.json", "{\"makespan\": 1}"),
                   "missing \"base\"");
}
TEST(Cli, RefusesToOverwriteTheScenario) {
  const std::string scenario = write_temp("keep.json", R"({"voxels": [[0,0,1]]})");
  expect_bad_input("order " + scenario + " --json " + scenario, "would overwrite the scenario");
  EXPECT_EQ(slurp(scenario), R"({"voxels": [[0,0,1]]})");
}
// An output that is a symlink, a FIFO or a directory is refused, not replaced by a regular file.
TEST(Cli, OutputsThatAreNotRegularFilesAreRefused) {
  const std::string target = write_temp("target.json", "keep me");
  const std::string link = temp("link.json");
  std::remove(link.c_str());
  ASSERT_EQ(symlink(target.c_str(), link.c_str()), 0);
  expect_bad_input("order " + example("block_6x6x6.json") + " --json " + link,
                   "is a symbolic link");
  EXPECT_EQ(slurp(target), "keep me");
  const std::string fifo = temp("fifo.json");
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expect_bad_input("order " + example("block_6x6x6.json") + " --json " + fifo,
                   "is not a regular file");
  std::remove(fifo.c_str());
  std::remove(link.c_str());
}

TEST(Cli, UnwritableOutputKeepsNothingHalfWritten) {
  expect_bad_input("order " + example("block_6x6x6.json") + " --json /nonexistent/dir/o.json",
                   "cannot open for writing");
}

}  // namespace

namespace {

TEST(Cli, PlanWritesAPlanThatVerifyPlanAccepts) {
  const std::string plan = temp("plan.json"), dot = temp("gc.dot");
  const std::string scenario = write_temp(
      "small.json", R"({"name": "small", "voxels": [[0,0,1],[1,0,1],[0,1,1],[1,1,1],[0,0,2]]})");
  const CommandResult r =
      voxplan("plan " + scenario + " --teams 2 --plan " + plan + " --dot " + dot);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"makespan: ", "baseline: ", "lower bound: ", "cargo ", "crane ",
                           "bolter ", "waiting", "wrote "}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  }
  EXPECT_NE(slurp(dot).find("digraph"), std::string::npos);
  const CommandResult v = voxplan("verify-plan " + scenario + " " + plan);
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("verdict: valid"), std::string::npos) << v.out;
  // The sorted order gives another valid plan.
  const CommandResult sorted =
      voxplan("plan " + scenario + " --teams 1 --order sorted --plan " + plan);
  ASSERT_EQ(sorted.exit_code, 0) << sorted.err;
  EXPECT_EQ(voxplan("verify-plan " + scenario + " " + plan).exit_code, 0);
  // So does claiming strictly in order.
  const CommandResult strict =
      voxplan("plan " + scenario + " --teams 2 --claims in-order --plan " + plan);
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  EXPECT_EQ(voxplan("verify-plan " + scenario + " " + plan).exit_code, 0);
  // Poses as runs: the same plan, which verify-plan reads; deliveries write them too.
  const std::string steps = temp("steps.json");
  ASSERT_EQ(voxplan("plan " + scenario + " --teams 2 --plan " + steps).exit_code, 0);
  const CommandResult runs =
      voxplan("plan " + scenario + " --teams 2 --plan-poses runs --plan " + plan);
  ASSERT_EQ(runs.exit_code, 0) << runs.err;
  EXPECT_NE(runs.out.find("(poses as runs: \"pose_runs\")"), std::string::npos) << runs.out;
  EXPECT_NE(slurp(plan).find("\"pose_runs\""), std::string::npos);
  EXPECT_LT(slurp(plan).size(), slurp(steps).size());
  const CommandResult read = voxplan("verify-plan " + scenario + " " + plan);
  EXPECT_EQ(read.exit_code, 0) << read.out << read.err;
  EXPECT_EQ(read.out, voxplan("verify-plan " + scenario + " " + steps).out);
  ASSERT_EQ(
      voxplan("deliveries " + scenario + " --robots 2 --tasks 2 --plan-poses runs --plan " + plan)
          .exit_code,
      0);
  EXPECT_EQ(voxplan("verify-plan " + scenario + " " + plan + " --deliveries").exit_code, 0);
  expect_bad_input("plan " + scenario + " --teams 2 --plan-poses every --plan " + plan,
                   "--plan-poses");
  // Relays by choice: the block's cranes take voxels nearer the depot, and the plan is valid.
  const std::string block = example("block_6x6x6.json");
  const CommandResult relayed =
      voxplan("plan " + block + " --teams 2 --relay-moves 8 --no-baseline --plan " + plan);
  ASSERT_EQ(relayed.exit_code, 0) << relayed.err;
  EXPECT_NE(relayed.out.find("relays: "), std::string::npos) << relayed.out;
  EXPECT_EQ(relayed.out.find("hint: "), std::string::npos) << relayed.out;
  // Without relays, two teams on the block (k* = 2.9) are told of them; eight are not.
  const CommandResult two = voxplan("plan " + block + " --teams 2 --no-baseline");
  EXPECT_NE(two.out.find("hint: with 2 teams the teams, not the depots, bind the build"),
            std::string::npos)
      << two.out;
  const CommandResult eight = voxplan("plan " + block + " --teams 8 --no-baseline");
  EXPECT_EQ(eight.out.find("hint: "), std::string::npos) << eight.out;
  EXPECT_EQ(voxplan("verify-plan " + block + " " + plan).exit_code, 0);
  expect_bad_input("plan " + block + " --teams 2 --relay-moves 17", "--relay-moves");
}

// Not on a terminal (here stderr is a file), plan writes a line every --progress-every seconds,
// the first after as long: none by default for a short plan.
TEST(Cli, PlanLogsItsProgressWhenStderrIsNotATerminal) {
  const std::string args = example("block_6x6x6.json") + " --teams 2 --no-baseline";
  const CommandResult quiet = voxplan("plan " + args);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  const CommandResult logged = voxplan("plan " + args + " --progress-every 0");
  ASSERT_EQ(logged.exit_code, 0) << logged.err;
  EXPECT_EQ(logged.out, quiet.out.substr(0, quiet.out.find("planning:")) +
                            logged.out.substr(logged.out.find("planning:")));
  std::istringstream lines(logged.err);
  std::size_t count = 0;
  for (std::string line; std::getline(lines, line); ++count)
    EXPECT_EQ(line.rfind("plan: ", 0), 0U) << line;
  EXPECT_GT(count, 100U) << logged.err;  // one per voxel claimed, but the last (216 in all)
  EXPECT_NE(logged.err.find("(108 of 216 voxels claimed)"), std::string::npos) << logged.err;
  EXPECT_EQ(voxplan("plan " + args + " --progress-every 0 --quiet").err, "");
  expect_bad_input("plan " + args + " --progress-every -1", "--progress-every");
}

TEST(Cli, PlanAndDeliveriesWithSeveralDepots) {
  const std::string plan = temp("depots.plan.json");
  const std::string scenario = example("block_6x6x6.json");
  const CommandResult r = voxplan("plan " + scenario + " --teams 4 --depots 4 --plan " + plan);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("depots ["), std::string::npos) << r.out;
  EXPECT_NE(slurp(plan).find("\"depots\":[["), std::string::npos);
  EXPECT_EQ(voxplan("verify-plan " + scenario + " " + plan).exit_code, 0);
  const CommandResult d =
      voxplan("deliveries " + scenario + " --robots 6 --tasks 2 --depots 2 --plan " + plan);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(voxplan("verify-plan " + scenario + " " + plan + " --deliveries").exit_code, 0);
  const std::string listed =
      write_temp("listed.json", R"({"voxels": [[0,0,1]], "depots": [[-4, 0], [4, 0]]})");
  expect_bad_input("plan " + listed + " --teams 1 --depots 3", "lists its own depots");
  expect_bad_input("plan " + scenario + " --teams 1 --depots 0", "--depots: Value 0 not in range");
}

// A number no double holds is a malformed file, named, not a library message (issue 13's audit).
TEST(Cli, ANumberOverflowNamesTheFile) {
  const std::string model = write_temp("huge.json", R"({"timings": {"load": 1e400}})");
  expect_bad_input("plan " + example("block_6x6x6.json") + " --teams 1 --robot-model " + model,
                   model + ": malformed JSON: number overflow");
  const std::string plan = write_temp(
      "huge_plan.json", R"({"makespan": 1e400, "base": {"min": [0, 0], "max": [1, 1]}})");
  expect_bad_input("verify-plan " + example("block_6x6x6.json") + " " + plan,
                   plan + ": malformed JSON: number overflow");
}

TEST(Cli, PlanHoldsBackTeamsTheSiteCannotUse) {
  const std::string scenario = example("block_6x6x6.json");
  const CommandResult r = voxplan("plan " + scenario + " --teams 16 --no-baseline");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("teams: 9 of the 16 asked for: beyond about 9 teams the depot binds"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("216 voxels, 9 teams"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("baseline: none (--no-baseline)"), std::string::npos) << r.out;
  const CommandResult all = voxplan("plan " + scenario + " --teams 12 --all-teams --no-baseline");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_EQ(all.out.find("teams: "), std::string::npos) << all.out;
  EXPECT_NE(all.out.find("216 voxels, 12 teams"), std::string::npos) << all.out;
  // A scenario with its own base: no more teams than its rim has endpoints for, even --all-teams.
  const std::string based =
      write_temp("based.json",
                 R"({"name": "b", "voxels": [[0,0,1]], "base": {"min": [-2,-2], "max": [2,2]}})");
  const CommandResult rim = voxplan("plan " + based + " --teams 20 --all-teams --no-baseline");
  ASSERT_EQ(rim.exit_code, 0) << rim.err;
  EXPECT_NE(rim.out.find("the given base's rim holds endpoints for"), std::string::npos) << rim.out;
  EXPECT_EQ(rim.out.find("--all-teams uses more"), std::string::npos) << rim.out;
}

TEST(Cli, PlanBadInput) {
  const std::string scenario = example("block_6x6x6.json");
  expect_bad_input("plan " + scenario, "--teams is required");
  expect_bad_input("plan " + scenario + " --teams 0", "--teams: Value 0 not in range 1");
  expect_bad_input("plan " + scenario + " --teams 1 --order zigzag", "--order");
  const std::string overhang =
      write_temp("overhang.json", R"({"name": "o", "voxels": [[1,0,1],[1,0,2],[0,0,2]]})");
  expect_bad_input("plan " + overhang + " --teams 1 --order sorted", "overhang");
}

TEST(Cli, SweepShardsConcatenateToTheWholeSweep) {
  const std::string scenario =
      write_temp("small.json", R"({"name": "small", "voxels": [[0,0,1],[1,0,1],[0,1,1],[1,1,1]]})");
  const std::string whole = temp("whole.csv");
  const CommandResult r =
      voxplan("sweep " + scenario + " --teams 1..3 --csv " + whole + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string header =
      "scenario,order,teams,makespan,baseline,lower_bound,planning_seconds,depots,seed,claims\n";
  const std::string all = slurp(whole);
  ASSERT_EQ(all.rfind(header, 0), 0u) << all;
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 7);  // header + 2 orders x 3 team counts
  std::multiset<std::string> rows, sharded;
  auto add_rows = [](const std::string& csv, std::multiset<std::string>& to) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);           // header
    while (std::getline(in, line)) {  // every column but planning_seconds (the 7th)
      std::size_t at = 0;
      for (int comma = 0; comma < 6; ++comma) at = line.find(',', at) + 1;
      const std::size_t end = line.find(',', at);
      to.insert(line.substr(0, at) + line.substr(end + 1));
    }
  };
  add_rows(all, rows);
  for (int i = 0; i < 2; ++i) {
    const std::string part = temp("part" + std::to_string(i) + ".csv");
    const CommandResult s = voxplan("sweep " + scenario + " --teams 1..3 --csv " + part +
                                    " --jobs 1 --shard " + std::to_string(i) + "/2");
    ASSERT_EQ(s.exit_code, 0) << s.err;
    add_rows(slurp(part), sharded);
  }
  EXPECT_EQ(rows, sharded);
  expect_bad_input("sweep " + scenario + " --teams 3..1 --csv " + whole, "--teams");
  expect_bad_input("sweep " + scenario + " --csv " + whole + " --shard 2/2", "--shard");
  expect_bad_input("sweep " + scenario + " --teams 1", "--csv");
}

}  // namespace

namespace {

TEST(Cli, PlanTakesARobotModel) {
  const std::string model = write_temp("model.json", R"({"timings": {"load": 6, "bolt": 3}})");
  const std::string plan = temp("plan.json");
  const std::string scenario =
      write_temp("small.json", R"({"name": "small", "voxels": [[0,0,1],[1,0,1]]})");
  const CommandResult r =
      voxplan("plan " + scenario + " --teams 1 --robot-model " + model + " --plan " + plan);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(plan).find("\"load\":6"), std::string::npos);
  EXPECT_EQ(voxplan("verify-plan " + scenario + " " + plan + " --robot-model " + model).exit_code,
            0);
  // The verifier takes the timings from the caller: with the default model this plan is refused.
  const CommandResult v = voxplan("verify-plan " + scenario + " " + plan);
  EXPECT_EQ(v.exit_code, 1) << v.out;
  EXPECT_NE(v.out.find("not the robot model's"), std::string::npos) << v.out;
  expect_bad_input("plan " + scenario + " --teams 1 --robot-model " +
                       write_temp("bad.json", R"({"timings": {"move": 3}})"),
                   "timings.move must be 1");
}

}  // namespace

// The viewer page (docs/viewer.md): plan --html and view write one self-contained page holding the
// plan view; without a viewer page they refuse before any planning, in one line.
TEST(Cli, PlanAndViewWriteAViewerPage) {
#ifndef VOXPLAN_VIEWER_BUILT
  GTEST_SKIP() << "the viewer page is not built (node and npm ci in viewer/)";
#endif
  const std::string html = temp("block.html"), plan = temp("block.plan.json"),
                    view = temp("view.html");
  const CommandResult r =
      voxplan("plan " + example("four_pillars_3x3x6.json") +
              " --teams 2 --no-baseline --quiet --plan " + plan + " --html " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + html), std::string::npos) << r.out;
  const std::string page = slurp(html);
  EXPECT_NE(page.find("\"format\":\"voxplan-plan-view\""), std::string::npos);
  EXPECT_EQ(page.find("/*VOXPLAN_PLAN_VIEW*/"), std::string::npos) << "the marker was replaced";
  EXPECT_EQ(page.find("<script src"), std::string::npos) << "nothing is loaded from elsewhere";

  const CommandResult v =
      voxplan("view " + example("four_pillars_3x3x6.json") + " " + plan + " -o " + view);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const std::string viewed = slurp(view);
  // The same voxels, robots and poses; view has no baseline of its own.
  for (const char* part : {"\"voxels\":{\"cells\":", "\"robots\":[", "\"lower_bound\":"}) {
    const auto a = page.find(part), b = viewed.find(part);
    ASSERT_NE(a, std::string::npos) << part;
    ASSERT_NE(b, std::string::npos) << part;
  }
  const auto robots = [](const std::string& s) {
    const auto from = s.find("\"robots\":[");
    return s.substr(from, s.find("\"figures\"", from) - from);
  };
  EXPECT_EQ(robots(page), robots(viewed));
}

TEST(Cli, ViewerPageMissingOrBad) {
  const std::string html = temp("out.html");
  const std::string missing = "VOXPLAN_VIEWER=" + temp("no_such_viewer.html") + " ";
  const std::string cmd = missing + std::string(VOXPLAN_BINARY) + " plan " +
                          example("block_6x6x6.json") + " --teams 2 --html " + html + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2) << out;
  EXPECT_NE(out.find("the viewer page is not built or installed"), std::string::npos) << out;
  EXPECT_EQ(out.find("makespan"), std::string::npos) << "refused before planning: " << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;

  const std::string not_viewer = write_temp("not_viewer.html", "<html>hello</html>");
  const std::string plan = temp("p.plan.json");
  ASSERT_EQ(
      voxplan("plan " + example("block_6x6x6.json") + " --teams 1 --no-baseline --plan " + plan)
          .exit_code,
      0);
  const std::string bad = "VOXPLAN_VIEWER=" + not_viewer + " " + std::string(VOXPLAN_BINARY) +
                          " view " + example("block_6x6x6.json") + " " + plan + " -o " + html +
                          " 2>&1";
  pipe = popen(bad.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  out.clear();
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2) << out;
  EXPECT_NE(out.find("not a voxplan viewer page"), std::string::npos) << out;
  EXPECT_FALSE(std::ifstream(html).good()) << "no page written";
  expect_bad_input(
      "view " + example("block_6x6x6.json") + " " + temp("absent.plan.json") + " -o " + html,
      "absent.plan.json");
}

// Ctrl-C during a long plan: the planner stops at its next progress report, nothing is written,
// one line, exit code 130.
TEST(Cli, CtrlCStopsAPlanAndWritesNothing) {
  std::ostringstream voxels;
  for (int z = 1; z <= 8; ++z)
    for (int y = 0; y < 14; ++y)
      for (int x = 0; x < 14; ++x)
        voxels << (z + y + x > 1 ? "," : "") << '[' << x << ',' << y << ',' << z << ']';
  const std::string scenario =
      write_temp("big.json", "{\"name\": \"big\", \"voxels\": [" + voxels.str() + "]}");
  const std::string plan = temp("big.plan.json"), err = temp("stderr");
  const std::string cmd = "sh -c '" + std::string(VOXPLAN_BINARY) + " plan " + scenario +
                          " --teams 8 --plan " + plan + " 2> " + err +
                          " > /dev/null & p=$!; sleep 1; kill -INT $p; wait $p; exit $?'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(err);
  const std::string message = slurp(err);
  EXPECT_NE(message.find("interrupted (Ctrl-C); nothing was written"), std::string::npos)
      << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_FALSE(std::ifstream(plan).good());
  EXPECT_FALSE(std::ifstream(plan + ".tmp").good());
}

// Results back into CAD: convert writes the voxels' surface as a mesh, coloured by G_C or by the
// plan's teams and steps, and coloured voxel files.
TEST(Cli, ConvertWritesColouredMeshesAndVoxelFiles) {
  const std::string obj = temp("bridge.obj"), ply = temp("bridge.ply"), stl = temp("bridge.stl");
  const CommandResult r =
      voxplan("convert " + example("bridge_with_curtain.json") + " -o " + obj + " --colour node");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("coloured by node"), std::string::npos) << r.out;
  const std::string mtl = obj.substr(0, obj.size() - 4) + ".mtl";
  EXPECT_NE(slurp(obj).find("mtllib " + mtl.substr(mtl.rfind('/') + 1)), std::string::npos);
  EXPECT_NE(slurp(mtl).find("newmtl node_1"), std::string::npos) << "G_C of the bridge branches";
  const std::string plan = temp("bridge.plan.json");
  ASSERT_EQ(voxplan("plan " + example("bridge_with_curtain.json") + " --teams 2 --no-baseline " +
                    "--plan " + plan)
                .exit_code,
            0);
  for (const std::string& out : {ply, stl, temp("bridge.txt"), temp("bridge.vox")}) {
    const CommandResult c = voxplan("convert " + example("bridge_with_curtain.json") + " -o " +
                                    out + " --colour step --plan " + plan);
    EXPECT_EQ(c.exit_code, 0) << out << ": " << c.err;
  }
  EXPECT_EQ(slurp(ply).rfind("ply\nformat binary_little_endian 1.0", 0), 0u);
  std::set<std::string> colours;
  std::istringstream goxel(slurp(temp("bridge.txt")));
  for (std::string line; std::getline(goxel, line);)
    if (!line.empty() && line[0] != '#') colours.insert(line.substr(line.rfind(' ') + 1));
  EXPECT_GT(colours.size(), 3u) << "steps in bands of colour";
  expect_bad_input(
      "convert " + example("bridge_with_curtain.json") + " -o " + obj + " --colour team",
      "--colour team needs --plan");
  expect_bad_input("convert " + example("bridge_with_curtain.json") + " -o " + temp("x.dxf"),
                   "unknown extension");
}
