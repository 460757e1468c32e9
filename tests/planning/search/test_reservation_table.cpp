// The reservation table: owners, permanent reservations, endpoints, release.
#include <gtest/gtest.h>

#include "voxplan/planning/search/reservation_table.hpp"

namespace voxplan::planning {
namespace {

TEST(ReservationTable, OwnersPermanentReservationsAndRelease) {
  ReservationTable t;
  EXPECT_TRUE(t.reserve({0, 0, 1}, 4, 1));
  EXPECT_FALSE(t.reserve({0, 0, 1}, 4, 2));
  EXPECT_TRUE(t.reserve({0, 0, 1}, 4, 1));  // the same owner again
  EXPECT_TRUE(t.is_free({0, 0, 1}, 5, 2));
  EXPECT_FALSE(t.is_free_from({0, 0, 1}, 2, 2));
  EXPECT_TRUE(t.is_free_from({0, 0, 1}, 5, 2));
  EXPECT_TRUE(t.reserve_from({3, 3, 1}, 10, kStructureOwner));
  EXPECT_TRUE(t.is_free({3, 3, 1}, 9, 2));
  EXPECT_FALSE(t.is_free({3, 3, 1}, 1000, 2));
  EXPECT_FALSE(t.reserve({3, 3, 1}, 12, 2));
  t.release_from(1, 0);
  EXPECT_TRUE(t.is_free({0, 0, 1}, 4, 2));
}

}  // namespace
}  // namespace voxplan::planning
