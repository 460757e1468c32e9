// Property tests of the whole pipeline on random grounded configurations with overhangs (fixed
// seeds): every order it returns passes the independent verifiers — the full order, every
// interleaving of G_C (exact check) and random interleavings — and it refuses only configurations
// that an exhaustive search also finds unbuildable, or reports them explicitly.
#include <gtest/gtest.h>

#include "support/configurations.hpp"
#include "voxplan/graphs/build_order.hpp"

namespace voxplan::graphs {

using geometry::Cell;
using geometry::Configuration;
using geometry::VoxelId;
namespace {

using testing::has_valid_order;

std::vector<Cell> cells_of(const Configuration& c, const std::vector<VoxelId>& ids) {
  std::vector<Cell> cells;
  for (const VoxelId v : ids) cells.push_back(c.cell(v));
  return cells;
}

struct Tally {
  int built = 0;
  int refused = 0;
  int refused_but_buildable = 0;
};

Tally check_random_configurations(std::uint64_t seed, int count, std::size_t min_size,
                                  std::size_t max_size, int extent, bool exhaustive,
                                  SliceSeed slice_seed = SliceSeed::automatic) {
  std::mt19937_64 rng(seed);
  Tally tally;
  for (int trial = 0; trial < count; ++trial) {
    const std::size_t size = min_size + rng() % (max_size - min_size + 1);
    // Alternate between configurations grown from the base and ones hanging from beams.
    const std::vector<Cell> cells = trial % 2 == 0
                                        ? testing::random_grounded_cells(rng, size, extent)
                                        : testing::random_hanging_cells(rng, size, extent);
    const Configuration configuration(cells);
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    try {
      const BuildOrder build =
          compute_build_order(configuration, {.verify = false, .seed = slice_seed});
      ++tally.built;
      const OrderVerdict full = verify_order(configuration, cells_of(configuration, build.order));
      EXPECT_TRUE(full) << full.message;
      const std::vector<NodeSchedule> nodes = node_schedules(configuration, build.graph);
      const OrderVerdict all = verify_all_interleavings(configuration, nodes);
      EXPECT_TRUE(all) << all.message;
      for (std::uint64_t k = 0; k < 20; ++k) {
        const OrderVerdict one =
            verify_order(configuration, random_interleaving(nodes, seed * 1000 + k));
        EXPECT_TRUE(one) << one.message;
      }
      if (exhaustive) {
        EXPECT_TRUE(has_valid_order(cells));
      }
    } catch (const UnbuildableConfiguration& e) {
      ++tally.refused;
      EXPECT_FALSE(e.offending().empty());
      if (exhaustive && has_valid_order(cells)) ++tally.refused_but_buildable;
    }
  }
  return tally;
}

TEST(BuildOrderProperties, ThousandRandomConfigurationsGiveOnlyValidOrders) {
  const Tally tally = check_random_configurations(20261213, 1000, 4, 60, 6, false);
  EXPECT_EQ(tally.built + tally.refused, 1000);
  // The pipeline must build the overwhelming majority; refusals are reported, never wrong orders.
  EXPECT_GE(tally.built, 950) << tally.refused << " refused";
  RecordProperty("built", tally.built);
  RecordProperty("refused", tally.refused);
}

TEST(BuildOrderProperties, SmallRandomConfigurationsAgreeWithExhaustiveSearch) {
  const Tally tally = check_random_configurations(7, 1000, 3, 14, 4, true);
  EXPECT_EQ(tally.built + tally.refused, 1000);
  std::cout << "built " << tally.built << ", refused " << tally.refused
            << " (of which buildable by "
            << "exhaustive search: " << tally.refused_but_buildable << ")\n";
  EXPECT_EQ(tally.refused_but_buildable, 0);
}

// Seeds at the slices' centres (SliceSeed::central, which `automatic` uses only on slices of
// kCentralSeedVoxels voxels or more) give valid orders too, and refuse nothing buildable.
TEST(BuildOrderProperties, CentralSeedsGiveOnlyValidOrders) {
  const Tally tally =
      check_random_configurations(20261225, 1000, 4, 60, 6, false, SliceSeed::central);
  EXPECT_EQ(tally.built + tally.refused, 1000);
  EXPECT_GE(tally.built, 950) << tally.refused << " refused";
  const Tally small = check_random_configurations(8, 1000, 3, 14, 4, true, SliceSeed::central);
  EXPECT_EQ(small.refused_but_buildable, 0);
  const Tally larger =
      check_random_configurations(100, 200, 50, 300, 12, false, SliceSeed::central);
  EXPECT_GE(larger.built, 190) << larger.refused << " refused";
}

TEST(BuildOrderProperties, LargerSparseConfigurations) {
  const Tally tally = check_random_configurations(99, 200, 50, 300, 12, false);
  EXPECT_EQ(tally.built + tally.refused, 200);
  EXPECT_GE(tally.built, 190) << tally.refused << " refused";
}

}  // namespace
}  // namespace voxplan::graphs
