#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "voxplan/io/scenario_json.hpp"
#include "voxplan/io/voxel_formats.hpp"

namespace voxplan::io {

using geometry::Cell;
namespace {

std::vector<Cell> sorted(std::vector<Cell> cells) {
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::vector<Cell> random_cells(std::uint64_t seed, std::size_t n, int extent, Cell offset) {
  std::mt19937_64 rng(seed);
  std::vector<Cell> cells;
  while (cells.size() < n) {
    const Cell c{offset.x + static_cast<int>(rng() % extent),
                 offset.y + static_cast<int>(rng() % extent),
                 offset.z + static_cast<int>(rng() % extent)};
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
  }
  return cells;
}

std::string written(VoxelFormat format, const std::vector<Cell>& cells) {
  std::ostringstream out;
  write_voxels(out, format, cells, "out");
  return out.str();
}

TEST(VoxelFormats, ChoosesTheFormatByExtension) {
  EXPECT_EQ(voxel_format_for("a/b.TXT"), VoxelFormat::goxel_text);
  EXPECT_EQ(voxel_format_for("b.binvox"), VoxelFormat::binvox);
  EXPECT_EQ(voxel_format_for("c.vox"), VoxelFormat::magicavoxel);
  EXPECT_EQ(voxel_format_for("d.json"), std::nullopt);
}

TEST(VoxelFormats, GoxelRefusesCoordinatesOutOfRangeEvenTheMostNegative) {
  // INT64_MIN passed a std::abs range check (|INT64_MIN| overflows) and was read as x = 0.
  for (const char* x : {"-9223372036854775808", "9223372036854775807", "-2000000000"}) {
    try {
      parse_goxel_text(std::string(x) + " 0 1 ff0000\n", "g.txt");
      FAIL() << x << " was accepted";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("is out of range"), std::string::npos) << e.what();
    }
  }
}

TEST(VoxelFormats, GoxelRoundTripKeepsCoordinates) {
  const auto cells = random_cells(1, 300, 20, {-7, 3, 1});
  EXPECT_EQ(sorted(parse_goxel_text(written(VoxelFormat::goxel_text, cells), "g.txt")),
            sorted(cells));
}

TEST(VoxelFormats, BinvoxRoundTripKeepsCoordinatesThroughTranslate) {
  auto cells = random_cells(2, 500, 17, {-3, 5, 2});
  cells.push_back({-3, 5, 2});  // pin the extent: the two opposite corners
  cells.push_back({13, 21, 18});
  cells = sorted(cells);
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const std::string bytes = written(VoxelFormat::binvox, cells);
  EXPECT_EQ(bytes.rfind("#binvox 1\ndim 17 17 17\ntranslate -3 5 2\nscale 17\ndata\n", 0), 0u);
  EXPECT_EQ(sorted(parse_binvox(bytes, "b.binvox")), sorted(cells));
}

TEST(VoxelFormats, BinvoxFollowsTheFormatsAxisOrder) {
  // dim 2: index = x*4 + z*2 + y. One run of 5 empty voxels, then voxel index 5 = (x 1, z 0, y 1).
  const std::string bytes =
      std::string("#binvox 1\ndim 2 2 2\ndata\n") + std::string("\x00\x05\x01\x01\x00\x02", 6);
  EXPECT_EQ(parse_binvox(bytes, "b.binvox"), (std::vector<Cell>{{1, 1, 0}}));
}

TEST(VoxelFormats, VoxRoundTripShiftsToTheOrigin) {
  const auto cells = random_cells(3, 400, 30, {10, 20, 5});
  const std::string bytes = written(VoxelFormat::magicavoxel, cells);
  EXPECT_EQ(bytes.substr(0, 4), "VOX ");
  Cell lo = cells.front();
  for (const Cell& c : cells) lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
  std::vector<Cell> shifted;
  for (const Cell& c : cells) shifted.push_back(c - lo);
  EXPECT_EQ(sorted(parse_vox(bytes, "v.vox")), sorted(shifted));
}

TEST(VoxelFormats, VoxRefusesModelsBeyond256) {
  try {
    written(VoxelFormat::magicavoxel, {{0, 0, 1}, {0, 300, 1}});
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("y extent 301 > 256"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(written(VoxelFormat::magicavoxel, {{0, 0, 1}, {255, 255, 256}}));
}

TEST(VoxelFormats, GarbledFilesGetClearErrors) {
  EXPECT_THROW(parse_goxel_text("1 2 3\n", "g.txt"), FormatError);
  EXPECT_THROW(parse_goxel_text("1 2 x ff00ff\n", "g.txt"), FormatError);
  EXPECT_THROW(parse_goxel_text("1 2 3 zz00ff\n", "g.txt"), FormatError);
  EXPECT_EQ(parse_goxel_text("# comment\n\n1 2 3 ff00ff\r\n", "g.txt").size(), 1u);
  EXPECT_THROW(parse_binvox("binvox\n", "b"), FormatError);
  EXPECT_THROW(parse_binvox("#binvox 1\ndim 2 2 3\ndata\n", "b"), FormatError);
  EXPECT_THROW(parse_binvox("#binvox 1\ndim 2 2 2\ndata\n\x01\x05", "b"),
               FormatError);  // truncated
  EXPECT_THROW(parse_binvox(std::string("#binvox 1\ndim 2 2 2\ndata\n\x01\x09", 26), "b"),
               FormatError);  // overlong
  EXPECT_THROW(parse_vox("VOXX1234", "v"), FormatError);
  const std::string good = written(VoxelFormat::magicavoxel, {{0, 0, 0}, {1, 0, 0}});
  EXPECT_THROW(parse_vox(good.substr(0, good.size() - 3), "v"), FormatError);  // truncated XYZI
}

TEST(VoxelFormats, ImportedCellsStandOnTheBaseAndRecordTheShift) {
  const planning::Scenario s = planning::scenario_from_grid_cells("s", {{4, 4, -2}, {4, 4, -1}});
  EXPECT_TRUE(s.target.contains({4, 4, 1}));
  EXPECT_TRUE(s.target.contains({4, 4, 2}));
  ASSERT_TRUE(s.grid.has_value());
  EXPECT_EQ(s.grid->offset, (Cell{0, 0, 3}));
  std::ostringstream out;
  write_scenario_json(out, s);
  const planning::Scenario back = parse_scenario(out.str(), "s.json");
  ASSERT_TRUE(back.grid.has_value());
  EXPECT_EQ(back.grid->offset, (Cell{0, 0, 3}));
  EXPECT_EQ(back.target.size(), 2u);
  EXPECT_EQ(back.depots, s.depots);
}

}  // namespace
}  // namespace voxplan::io
