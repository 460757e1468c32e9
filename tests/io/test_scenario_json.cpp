#include <gtest/gtest.h>

#include <sstream>

#include "voxplan/io/scenario_json.hpp"

namespace voxplan::io {
namespace {

// The one-line message of the FormatError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "in.json");
  } catch (const FormatError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind("in.json: ", 0), 0u) << what;
    return what;
  }
  return "";
}

bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ScenarioJson, ParsesAllFields) {
  const planning::Scenario s = parse_scenario(
      R"({"name": "n", "voxels": [[0,0,1],[-1,0,1],[-1,0,2]], "base": {"min": [-3,-3], "max": [3,3]},
          "depot": [3, 0], "endpoints": [[-3,-3], [3,3]]})",
      "x.json");
  EXPECT_EQ(s.name, "n");
  EXPECT_EQ(s.target.size(), 3u);
  EXPECT_TRUE(s.target.contains({-1, 0, 2}));
  EXPECT_EQ(s.base.min, (planning::BaseCell{-3, -3}));
  EXPECT_EQ(s.depots, (std::vector<planning::BaseCell>{{3, 0}}));
  EXPECT_EQ(s.endpoints.size(), 2u);
}

TEST(ScenarioJson, TakesSeveralDepotsAndWritesThemBack) {
  const planning::Scenario s =
      parse_scenario(R"({"voxels": [[0,0,1]], "depots": [[-4, 0], [4, 0], [0, 4]]})", "x.json");
  EXPECT_EQ(s.depots, (std::vector<planning::BaseCell>{{-4, 0}, {4, 0}, {0, 4}}));
  EXPECT_TRUE(s.depots_given);
  std::ostringstream out;
  write_scenario_json(out, s);
  EXPECT_EQ(parse_scenario(out.str(), "y.json").depots, s.depots);
  // A defaulted depot is not written, so it stays a default (and --depots may replace it).
  const planning::Scenario defaulted = parse_scenario(R"({"voxels": [[0,0,1]]})", "z.json");
  std::ostringstream again;
  write_scenario_json(again, defaulted);
  const planning::Scenario back = parse_scenario(again.str(), "z.json");
  EXPECT_FALSE(back.depots_given);
  EXPECT_EQ(back.depots, defaulted.depots);
  EXPECT_TRUE(mentions(error_of(R"({"voxels": [[0,0,1]], "depot": [4, 0], "depots": [[4, 0]]})"),
                       "not both"));
  EXPECT_TRUE(mentions(error_of(R"({"voxels": [[0,0,1]], "depots": []})"), "empty"));
  EXPECT_TRUE(
      mentions(error_of(R"({"voxels": [[0,0,1]], "depots": [[4, 0], [4, 0]]})"), "listed twice"));
}

TEST(ScenarioJson, DefaultsNameFromTheFileAndSiteFromTheFootprint) {
  const planning::Scenario s = parse_scenario(R"({"voxels": [[0,0,1]]})", "dir/tower.json");
  EXPECT_EQ(s.name, "tower");
  EXPECT_EQ(s.base.max,
            (planning::BaseCell{planning::kDefaultBaseMargin, planning::kDefaultBaseMargin}));
}

TEST(ScenarioJson, MalformedJson) {
  EXPECT_TRUE(mentions(error_of(R"({"voxels": [[0,0,1]})"), "malformed JSON"));
}
TEST(ScenarioJson, NotAnObject) { EXPECT_TRUE(mentions(error_of("[1,2]"), "JSON object")); }
TEST(ScenarioJson, MissingVoxels) {
  EXPECT_TRUE(mentions(error_of(R"({"name": "x"})"), "missing \"voxels\""));
}
TEST(ScenarioJson, EmptyConfiguration) {
  EXPECT_TRUE(mentions(error_of(R"({"voxels": []})"), "empty"));
}
TEST(ScenarioJson, NonIntegerCoordinate) {
  EXPECT_TRUE(
      mentions(error_of(R"({"voxels": [[0,0,1],[0,0.5,1]]})"), "voxels[1][1] is not an integer"));
  EXPECT_TRUE(mentions(error_of(R"({"voxels": [[0,"1",1]]})"), "voxels[0][1] is not an integer"));
  EXPECT_TRUE(mentions(error_of(R"({"voxels": [[0,0,2.0]]})"), "not an integer"));
}
TEST(ScenarioJson, WrongArity) {
  EXPECT_TRUE(mentions(error_of(R"({"voxels": [[0,0]]})"), "voxels[0] is not an array of 3"));
}
TEST(ScenarioJson, OutOfRange) {
  EXPECT_TRUE(mentions(error_of(R"({"voxels": [[0,0,99999999999]]})"), "out of range"));
}
TEST(ScenarioJson, DuplicateCoordinates) {
  EXPECT_TRUE(
      mentions(error_of(R"({"voxels": [[0,0,1],[1,0,1],[0,0,1]]})"), "duplicate voxel (0, 0, 1)"));
}
TEST(ScenarioJson, BelowTheFirstLayer) {
  EXPECT_TRUE(mentions(error_of(R"({"voxels": [[0,0,0]]})"), "z < 1"));
}
TEST(ScenarioJson, InconsistentSite) {
  EXPECT_TRUE(
      mentions(error_of(R"({"voxels": [[0,0,1]], "depot": [0,0]})"), "depot [0, 0] is covered"));
  EXPECT_TRUE(
      mentions(error_of(R"({"voxels": [[0,0,1]], "base": {"min": [1,1]}})"), "missing \"max\""));
}
TEST(ScenarioJson, UnreadableFile) {
  try {
    read_scenario("/nonexistent/scenario.json");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(mentions(e.what(), "cannot open file"));
  }
}

}  // namespace
}  // namespace voxplan::io

namespace voxplan::io {
namespace {

TEST(ScenarioJson, DeeplyNestedValuesGetAnErrorNotACrash) {
  const std::string deep(100000, '[');
  EXPECT_TRUE(mentions(error_of("{\"voxels\": " + deep + std::string(100000, ']') + "}"),
                       "voxels[0][0] is not an integer (a JSON array)"));
  EXPECT_TRUE(mentions(error_of("{\"voxels\": [[0, 0, " + deep + std::string(100000, ']') + "]]}"),
                       "voxels[0][2] is not an integer (a JSON array)"));
}

TEST(ScenarioJson, DirectoryIsNotAFile) {
  try {
    read_scenario("/");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(mentions(e.what(), "is a directory"));
  }
}

}  // namespace
}  // namespace voxplan::io
