#include "voxplan/planning/reservation_table.hpp"

#include <algorithm>

namespace voxplan::planning {

bool ReservationTable::is_free(const Cell& cell, Tick tick, RobotId owner) const {
  const std::uint64_t key = geometry::pack(cell);
  if (const auto s = cells_.find(key); s != cells_.end()) {
    if (tick >= s->second.permanent_from && s->second.permanent_owner != owner) return false;
  }
  const auto it = at_.find({key, tick});
  return it == at_.end() || it->second == owner;
}

bool ReservationTable::is_free_from(const Cell& cell, Tick from, RobotId owner) const {
  const auto s = cells_.find(geometry::pack(cell));
  if (s == cells_.end()) return true;
  const CellSummary& c = s->second;
  if (c.permanent_from != kForever && c.permanent_owner != owner) return false;
  if (c.last_tick < from) return true;
  if (!c.several_owners && c.last_owner == owner) return true;
  // Rare: reservations by others may lie beyond `from`; look them up one by one.
  for (Tick t = from; t <= c.last_tick; ++t) {
    if (!is_free(cell, t, owner)) return false;
  }
  return true;
}

bool ReservationTable::reserve(const Cell& cell, Tick tick, RobotId owner) {
  if (!is_free(cell, tick, owner)) return false;
  const std::uint64_t key = geometry::pack(cell);
  if (at_.emplace(Key{key, tick}, owner).second) by_owner_[owner].push_back({key, tick});
  CellSummary& c = cells_[key];
  if (c.last_tick >= 0 && c.last_owner != owner) c.several_owners = true;
  if (tick >= c.last_tick) c.last_owner = owner;
  c.last_tick = std::max(c.last_tick, tick);
  return true;
}

bool ReservationTable::reserve_from(const Cell& cell, Tick from, RobotId owner) {
  if (!is_free_from(cell, from, owner)) return false;
  const std::uint64_t key = geometry::pack(cell);
  CellSummary& c = cells_[key];
  c.cell = cell;
  if (c.permanent_from == kForever) {
    c.permanent_from = from;
    c.permanent_owner = owner;
    permanent_by_owner_[owner].push_back(key);
  } else {
    c.permanent_from = std::min(c.permanent_from, from);  // the same owner (is_free_from checked)
  }
  return true;
}

void ReservationTable::release_from(RobotId owner, Tick from) {
  if (const auto it = by_owner_.find(owner); it != by_owner_.end()) {
    auto& keys = it->second;
    for (const Key& k : keys) {
      if (k.tick >= from) at_.erase(k);
    }
    keys.erase(
        std::remove_if(keys.begin(), keys.end(), [&](const Key& k) { return k.tick >= from; }),
        keys.end());
  }
  if (const auto it = permanent_by_owner_.find(owner); it != permanent_by_owner_.end()) {
    std::vector<std::uint64_t> cells = std::move(it->second);
    permanent_by_owner_.erase(it);
    for (const std::uint64_t key : cells) {
      CellSummary& c = cells_[key];
      const Tick start = c.permanent_from;
      c.permanent_from = kForever;
      c.permanent_owner = kStructureOwner;
      // What lay before `from` stays reserved, as ordinary ticks.
      for (Tick t = start; t < from; ++t) reserve(c.cell, t, owner);
    }
  }
}

}  // namespace voxplan::planning
