// Computes and verifies the order of a small arch with the installed library.
#include <iostream>

#include "voxplan/graphs/build_order.hpp"

int main() {
  const voxplan::geometry::Configuration arch(
      {{0, 0, 1}, {0, 0, 2}, {1, 0, 2}, {2, 0, 2}, {2, 0, 1}});
  const auto build = voxplan::graphs::compute_build_order(arch);
  std::cout << build.order.size() << " placements\n";
  return build.order.size() == arch.size() ? 0 : 1;
}
