// Fuzz harness: the order JSON reader, and the order verifier on what it read (a target made of
// the order's own cells, so every order that parses is checked).
#include "voxplan/io/order_json.hpp"

#include "harness.hpp"
#include "voxplan/geometry/configuration.hpp"
#include "voxplan/graphs/order_verifier.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return voxplan::fuzz::refuse_or_accept([&] {
    const voxplan::io::OrderFile file =
        voxplan::io::parse_order(voxplan::fuzz::as_text(data, size), "fuzz.order.json");
    const voxplan::geometry::Configuration target(file.order);
    (void)voxplan::graphs::verify_order(target, file.order);
  });
}
