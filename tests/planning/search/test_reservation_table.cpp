// The reservation table: owners, permanent reservations, endpoints, release.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <optional>
#include <random>
#include <utility>
#include <vector>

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

// holders_from lists the runs of other owners that end at or after the tick asked, each with its
// owner and last tick; permanent reservations and endpoints are not runs.
TEST(ReservationTable, HoldersFromListsTheRunsOfOthersFromATickOn) {
  ReservationTable t;
  const geometry::Cell c{0, 0, 1};
  for (const Tick tick : {2, 3, 4}) EXPECT_TRUE(t.reserve(c, tick, 1));
  for (const Tick tick : {7, 8}) EXPECT_TRUE(t.reserve(c, tick, 2));
  EXPECT_TRUE(t.reserve(c, 12, 1));
  EXPECT_TRUE(t.reserve_from(c, 20, kStructureOwner));
  using Holders = std::vector<std::pair<RobotId, Tick>>;
  Holders all;
  t.holders_from(c, 0, 9, all);
  EXPECT_EQ(all, (Holders{{1, 4}, {2, 8}, {1, 12}}));
  Holders late;
  t.holders_from(c, 8, 9, late);  // the run 7..8 ends at 8: listed
  EXPECT_EQ(late, (Holders{{2, 8}, {1, 12}}));
  Holders others;
  t.holders_from(c, 0, 1, others);  // owner 1's own runs are not listed
  EXPECT_EQ(others, (Holders{{2, 8}}));
  Holders none;
  t.holders_from(c, 13, 9, none);
  t.holders_from({5, 5, 1}, 0, 9, none);  // a cell never reserved
  EXPECT_TRUE(none.empty());
}

// The table keeps runs of ticks; a plain map of (cell, tick) -> owner, with permanent reservations
// beside it, is the reference. Random reservations, parks and releases by three owners on two cells
// (seeded), every query compared with the reference after each change, with the cells inside the
// table's box and outside it.
TEST(ReservationTable, RunsAnswerAsTicksWouldRandomized) {
  const std::array<geometry::Cell, 2> cells{geometry::Cell{0, 0, 1}, geometry::Cell{1, 0, 1}};
  constexpr Tick kHorizon = 60;
  std::mt19937 rng(7);
  for (int round = 0; round < 400; ++round) {
    // Odd rounds put the cells inside the table's box (indexed, with the quiet-from fast path),
    // even rounds outside it (hashed).
    ReservationTable table =
        round % 2 == 1 ? ReservationTable(geometry::Cell{0, 0, 0}, geometry::Cell{1, 0, 1})
                       : ReservationTable();
    std::map<std::pair<int, Tick>, RobotId> ticks;   // (cell index, tick) -> owner
    std::map<int, std::pair<Tick, RobotId>> parked;  // cell index -> (from, owner)
    auto holder = [&](int c, Tick t) -> std::optional<RobotId> {
      if (const auto p = parked.find(c); p != parked.end() && t >= p->second.first)
        return p->second.second;
      if (const auto it = ticks.find({c, t}); it != ticks.end()) return it->second;
      return std::nullopt;
    };
    for (int op = 0; op < 80; ++op) {
      const int c = static_cast<int>(rng() % 2);
      const auto owner = static_cast<RobotId>(rng() % 3);
      const Tick t = static_cast<Tick>(rng() % kHorizon);
      const auto kind = static_cast<unsigned>(rng() % 10);
      if (kind < 6) {
        const std::optional<RobotId> h = holder(c, t);
        EXPECT_EQ(table.reserve(cells[c], t, owner), !h || *h == owner);
        if (!h) ticks[{c, t}] = owner;
      } else if (kind < 7) {
        bool free = true;
        for (Tick u = t; u < kHorizon + 1; ++u)
          free = free && (!holder(c, u) || holder(c, u) == owner);
        free = free && (!parked.count(c) || parked[c].second == owner);
        EXPECT_EQ(table.reserve_from(cells[c], t, owner), free);
        if (free) parked[c] = {std::min(t, parked.count(c) ? parked[c].first : t), owner};
      } else {
        table.release_from(owner, t);
        for (int k = 0; k < 2; ++k) {
          if (const auto p = parked.find(k); p != parked.end() && p->second.second == owner) {
            for (Tick u = p->second.first; u < t; ++u) ticks[{k, u}] = owner;
            parked.erase(p);
          }
        }
        std::erase_if(ticks,
                      [&](const auto& e) { return e.second == owner && e.first.second >= t; });
      }
      for (int k = 0; k < 2; ++k) {
        for (RobotId who = 0; who < 3; ++who) {
          for (Tick u = 0; u <= kHorizon; ++u) {
            const std::optional<RobotId> h = holder(k, u);
            ASSERT_EQ(table.is_free(cells[k], u, who), !h || *h == who) << "round " << round;
            bool free_on = true;
            for (Tick v = u; v <= kHorizon + 1; ++v)
              free_on = free_on && (!holder(k, v) || holder(k, v) == who);
            ASSERT_EQ(table.is_free_from(cells[k], u, who), free_on) << "round " << round;
            const auto p = parked.find(k);
            ASSERT_EQ(table.held_for_ever_from(cells[k], who),
                      p != parked.end() && p->second.second != who ? p->second.first : kForever);
            // The free run from u: its first free tick and the next tick held by another.
            Tick first = u;
            while (first <= kHorizon && holder(k, first) && holder(k, first) != who) ++first;
            Tick end = first;
            while (end <= kHorizon && (!holder(k, end) || holder(k, end) == who)) ++end;
            const ReservationTable::FreeRun run = table.free_run(cells[k], u, who);
            if (first > kHorizon) {
              ASSERT_EQ(run.first, kForever);  // held by another for good
            } else {
              ASSERT_EQ(run.first, first) << "round " << round << " tick " << u;
              ASSERT_EQ(run.end == kForever ? kHorizon + 1 : run.end, end) << "round " << round;
            }
          }
        }
      }
    }
  }
}

// forget_before: a table that forgets the past answers every query from then on as one that keeps
// everything, while reservations, parks and releases go on at later ticks (seeded, three owners,
// two cells, the point forgotten before moving forward as a build's earliest start does).
TEST(ReservationTable, ForgettingThePastChangesNoAnswerAboutTheFutureRandomized) {
  const std::array<geometry::Cell, 2> cells{geometry::Cell{0, 0, 1}, geometry::Cell{1, 0, 1}};
  constexpr Tick kHorizon = 200;
  std::mt19937 rng(11);
  std::size_t forgotten = 0;
  for (int round = 0; round < 100; ++round) {
    // The forgetting table is indexed on odd rounds (the cells inside its box), hashed on even.
    ReservationTable keeping;
    ReservationTable forgetting =
        round % 2 == 1 ? ReservationTable(geometry::Cell{0, 0, 0}, geometry::Cell{1, 0, 1})
                       : ReservationTable();
    Tick past = 0;  // every operation and query is at or after it
    for (int op = 0; op < 120; ++op) {
      const int c = static_cast<int>(rng() % 2);
      const auto owner = static_cast<RobotId>(rng() % 3);
      const Tick t = past + static_cast<Tick>(rng() % 40);
      const auto kind = static_cast<unsigned>(rng() % 12);
      if (kind < 7) {
        ASSERT_EQ(forgetting.reserve(cells[c], t, owner), keeping.reserve(cells[c], t, owner));
      } else if (kind < 8) {
        ASSERT_EQ(forgetting.reserve_from(cells[c], t, owner),
                  keeping.reserve_from(cells[c], t, owner));
      } else if (kind < 10) {
        forgetting.release_from(owner, t);
        keeping.release_from(owner, t);
      } else if (past + 10 < kHorizon) {
        past += static_cast<Tick>(rng() % 10);
        const std::size_t before = forgetting.run_count();
        forgetting.forget_before(past);
        forgotten += before - forgetting.run_count();
      }
      for (int k = 0; k < 2; ++k) {
        ASSERT_EQ(forgetting.free_for_ever_from(cells[k]), keeping.free_for_ever_from(cells[k]));
        for (RobotId who = 0; who < 3; ++who) {
          ASSERT_EQ(forgetting.held_for_ever_from(cells[k], who),
                    keeping.held_for_ever_from(cells[k], who));
          for (Tick u = past; u <= past + 60; ++u) {
            ASSERT_EQ(forgetting.is_free(cells[k], u, who), keeping.is_free(cells[k], u, who))
                << "round " << round << " tick " << u;
            ASSERT_EQ(forgetting.is_free_from(cells[k], u, who),
                      keeping.is_free_from(cells[k], u, who));
            const auto a = forgetting.free_run(cells[k], u, who);
            const auto b = keeping.free_run(cells[k], u, who);
            ASSERT_EQ(a.first, b.first) << "round " << round << " tick " << u;
            ASSERT_EQ(a.end, b.end) << "round " << round << " tick " << u;
          }
        }
      }
    }
  }
  EXPECT_GT(forgotten, 1000u);  // the test forgets something
}

}  // namespace
}  // namespace voxplan::planning
