// The voxplan command line, run as a user would: exit codes, one-line errors, files it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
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
  expect_bad_input("order", "takes one SCENARIO");
  expect_bad_input("order " + example("block_6x6x6.json") + " --bogus 1", "unknown option");
  expect_bad_input("order " + example("block_6x6x6.json") + " --json", "needs a value");
  expect_bad_input("verify-order " + example("block_6x6x6.json"), "takes SCENARIO and ORDER_JSON");
  expect_bad_input("verify-order a b --samples x", "non-negative integer");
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
  expect_bad_input("convert " + example("block_6x6x6.json") + " -o " + temp("x.stl"),
                   "unknown extension");
  expect_bad_input("convert " + example("block_6x6x6.json"), "needs -o");
}
TEST(Cli, RefusesToOverwriteTheScenario) {
  const std::string scenario = write_temp("keep.json", R"({"voxels": [[0,0,1]]})");
  expect_bad_input("order " + scenario + " --json " + scenario, "would overwrite the scenario");
  EXPECT_EQ(slurp(scenario), R"({"voxels": [[0,0,1]]})");
}
TEST(Cli, UnwritableOutputKeepsNothingHalfWritten) {
  expect_bad_input("order " + example("block_6x6x6.json") + " --json /nonexistent/dir/o.json",
                   "cannot open for writing");
}

}  // namespace
