#include <gtest/gtest.h>

#include "common.hpp"

namespace voxplan::graphs {

using geometry::Cell;
using geometry::Configuration;
using geometry::VoxelId;
namespace {

using test::fig3_cells;
using test::slice_at;

TEST(SliceGraph, Fig3HasOneNodePerLayerComponent) {
  const Configuration c(fig3_cells());
  const SliceGraph s = build_slice_graph(c);
  // z = 1: post; z = 2: post, hanging cell; z = 3: post, hanging layer; z = 4: the beam with the
  // post top.
  EXPECT_EQ(boost::num_vertices(s.graph), 6u);
  EXPECT_EQ(boost::num_edges(s.graph), 5u);
  EXPECT_NE(slice_at(c, s, {0, 0, 3}), slice_at(c, s, {3, 0, 3}));
  EXPECT_EQ(slice_at(c, s, {0, 0, 4}), slice_at(c, s, {5, 0, 4}));
  EXPECT_TRUE(test::has_edge(s.graph, slice_at(c, s, {5, 0, 2}), slice_at(c, s, {5, 0, 3})));
  EXPECT_TRUE(test::has_edge(s.graph, slice_at(c, s, {4, 0, 3}), slice_at(c, s, {0, 0, 4})));
}

TEST(SliceGraph, EveryEdgeJoinsAVoxelToTheOneDirectlyAboveIt) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Configuration c(testing::random_hanging_cells(rng, 80, 7));
    const SliceGraph s = build_slice_graph(c);
    std::size_t voxels = 0;
    for (SliceId v = 0; v < boost::num_vertices(s.graph); ++v) {
      voxels += s.graph[v].voxels.size();
      for (const VoxelId voxel : s.graph[v].voxels) {
        EXPECT_EQ(c.cell(voxel).z, s.graph[v].z);
        EXPECT_EQ(s.slice_of[voxel], v);
        for (geometry::Direction d : geometry::kLayerDirections) {  // maximal components
          const VoxelId w = c.neighbour(voxel, d);
          if (w != geometry::kNoVoxel) {
            EXPECT_EQ(s.slice_of[w], v);
          }
        }
        const VoxelId above = c.neighbour(voxel, geometry::Direction::plus_z);
        if (above != geometry::kNoVoxel) {
          EXPECT_TRUE(test::has_edge(s.graph, v, s.slice_of[above]));
        }
      }
    }
    EXPECT_EQ(voxels, c.size());
    for (auto [e, end] = boost::edges(s.graph); e != end; ++e) {
      const auto u = boost::source(*e, s.graph), w = boost::target(*e, s.graph);
      EXPECT_EQ(s.graph[w].z, s.graph[u].z + 1);
      bool witnessed = false;
      for (const VoxelId voxel : s.graph[u].voxels) {
        const VoxelId above = c.neighbour(voxel, geometry::Direction::plus_z);
        witnessed = witnessed || (above != geometry::kNoVoxel && s.slice_of[above] == w);
      }
      EXPECT_TRUE(witnessed);
    }
  }
}

TEST(SliceGraph, DiagonalCellsAreSeparateComponents) {
  const Configuration c({{0, 0, 1}, {1, 1, 1}});
  EXPECT_EQ(boost::num_vertices(build_slice_graph(c).graph), 2u);
}

TEST(SliceGraph, DoesNotDependOnTheInputOrder) {
  std::vector<Cell> cells = fig3_cells();
  const Configuration a(cells);
  std::reverse(cells.begin(), cells.end());
  const Configuration b(cells);
  const SliceGraph sa = build_slice_graph(a), sb = build_slice_graph(b);
  ASSERT_EQ(boost::num_vertices(sa.graph), boost::num_vertices(sb.graph));
  for (SliceId v = 0; v < boost::num_vertices(sa.graph); ++v) {
    ASSERT_EQ(sa.graph[v].voxels.size(), sb.graph[v].voxels.size());
    for (std::size_t i = 0; i < sa.graph[v].voxels.size(); ++i) {
      EXPECT_EQ(a.cell(sa.graph[v].voxels[i]), b.cell(sb.graph[v].voxels[i]));
    }
  }
}

}  // namespace
}  // namespace voxplan::graphs
