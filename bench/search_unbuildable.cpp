// Searches random small grounded configurations for one without any valid build order (exhaustive
// search over placed subsets), and checks the engine on each: it must build every configuration
// that has a valid order... or refuse it explicitly. Prints the counts that docs/algorithms.md
// quotes.
//
//   search_unbuildable [TRIALS] [SEED]     (default 2000000 trials, seed 1)
#include <chrono>
#include <cstdlib>
#include <iostream>

#include "support/configurations.hpp"
#include "voxplan/graphs/build_order.hpp"

int main(int argc, char** argv) {
  using namespace voxplan;
  const long trials = argc > 1 ? std::atol(argv[1]) : 2000000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  if (trials <= 0) {
    std::cerr << "usage: search_unbuildable [TRIALS] [SEED]\n";
    return 2;
  }
  std::mt19937_64 rng(seed);
  long unbuildable = 0, refused = 0, refused_but_buildable = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long t = 0; t < trials; ++t) {
    const std::size_t size = 6 + rng() % 11;  // 6..16 voxels
    const auto cells = t % 2 ? testing::random_grounded_cells(rng, size, 3)
                             : testing::random_hanging_cells(rng, size, 4);
    const bool buildable = testing::has_valid_order(cells);
    unbuildable += !buildable;
    try {
      (void)graphs::compute_build_order(geometry::Configuration(cells));  // verifies its own order
    } catch (const graphs::UnbuildableConfiguration&) {
      ++refused;
      refused_but_buildable += buildable;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << trials << " random configurations of 6-16 voxels (seed " << seed << "), " << seconds
            << " s\n"
            << "without any valid order (exhaustive search): " << unbuildable << "\n"
            << "refused by the engine: " << refused
            << " (of which have a valid order: " << refused_but_buildable << ")\n";
  return 0;
}
