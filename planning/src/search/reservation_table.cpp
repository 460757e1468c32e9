#include "voxplan/planning/search/reservation_table.hpp"

#include <algorithm>

namespace voxplan::planning {

using geometry::Cell;

namespace {

using Entries = std::vector<std::pair<Tick, RobotId>>;

// The first entry at or after `tick`. Searches look at the present and the future, near the end
// of a timeline that also holds the whole past: gallop back from the end, then bisect.
// O(log(entries from the end)).
inline Entries::const_iterator first_at_or_after(const Entries& ticks, Tick tick) {
  if (ticks.empty() || ticks.back().first < tick) return ticks.end();  // the common case
  std::size_t hi = ticks.size(), step = 1;
  while (hi > 0 && ticks[hi - 1].first >= tick) {
    const std::size_t lo = hi > step ? hi - step : 0;
    if (ticks[lo].first < tick) {
      return std::lower_bound(ticks.begin() + static_cast<std::ptrdiff_t>(lo) + 1,
                              ticks.begin() + static_cast<std::ptrdiff_t>(hi), tick,
                              [](const auto& e, Tick t) { return e.first < t; });
    }
    hi = lo;
    step *= 2;
  }
  return ticks.begin() + static_cast<std::ptrdiff_t>(hi);
}

}  // namespace

ReservationTable::ReservationTable(const Cell& lo, const Cell& hi) : lo_(lo), hi_(hi) {
  nx_ = hi.x - lo.x + 1;
  ny_ = hi.y - lo.y + 1;
  dense_.resize(static_cast<std::size_t>(nx_ * ny_ * (hi.z - lo.z + 1)));
}

const ReservationTable::Timeline* ReservationTable::find(const Cell& c) const {
  if (c.x >= lo_.x && c.y >= lo_.y && c.z >= lo_.z && c.x <= hi_.x && c.y <= hi_.y &&
      c.z <= hi_.z) {
    return &dense_[static_cast<std::size_t>(((c.z - lo_.z) * ny_ + (c.y - lo_.y)) * nx_ +
                                            (c.x - lo_.x))];
  }
  const auto it = sparse_.find(geometry::pack(c));
  return it == sparse_.end() ? nullptr : &it->second;
}

ReservationTable::Timeline& ReservationTable::get(const Cell& c) {
  if (c.x >= lo_.x && c.y >= lo_.y && c.z >= lo_.z && c.x <= hi_.x && c.y <= hi_.y &&
      c.z <= hi_.z) {
    return dense_[static_cast<std::size_t>(((c.z - lo_.z) * ny_ + (c.y - lo_.y)) * nx_ +
                                           (c.x - lo_.x))];
  }
  return sparse_[geometry::pack(c)];
}

bool ReservationTable::is_free(const Cell& cell, Tick tick, RobotId owner) const {
  const Timeline* line = find(cell);
  if (!line) return true;
  if (line->endpoint_owner != kStructureOwner && line->endpoint_owner != owner) return false;
  if (tick >= line->permanent_from && line->permanent_owner != owner) return false;
  const auto it = first_at_or_after(line->ticks, tick);
  return it == line->ticks.end() || it->first != tick || it->second == owner;
}

ReservationTable::FreeRun ReservationTable::free_run(const Cell& cell, Tick from,
                                                     RobotId owner) const {
  const Timeline* line = find(cell);
  if (!line) return {from, kForever};
  if (line->endpoint_owner != kStructureOwner && line->endpoint_owner != owner) return {};
  const Tick closed = line->permanent_from != kForever && line->permanent_owner != owner
                          ? line->permanent_from
                          : kForever;
  FreeRun run{from, closed};
  auto it = first_at_or_after(line->ticks, from);
  // One owner per tick: consecutive entries held by others push the start on...
  for (; it != line->ticks.end() && it->first == run.first && it->second != owner; ++it)
    ++run.first;
  if (run.first >= closed) return {};
  // ...and the next one held by another owner ends the run.
  for (; it != line->ticks.end() && it->first < run.end; ++it) {
    if (it->second != owner) run.end = it->first;
  }
  return run;
}

bool ReservationTable::is_free_from(const Cell& cell, Tick from, RobotId owner) const {
  const Timeline* line = find(cell);
  if (!line) return true;
  if (line->endpoint_owner != kStructureOwner && line->endpoint_owner != owner) return false;
  if (line->permanent_from != kForever && line->permanent_owner != owner) return false;
  for (auto it = first_at_or_after(line->ticks, from); it != line->ticks.end(); ++it) {
    if (it->second != owner) return false;
  }
  return true;
}

bool ReservationTable::reserve(const Cell& cell, Tick tick, RobotId owner) {
  if (!is_free(cell, tick, owner)) return false;
  Timeline& line = get(cell);
  if (line.ticks.empty() || line.ticks.back().first < tick) {
    line.ticks.emplace_back(tick, owner);
  } else {
    const auto it = first_at_or_after(line.ticks, tick);
    if (it != line.ticks.end() && it->first == tick) return true;  // already ours
    line.ticks.insert(it, {tick, owner});
  }
  cells_of_[owner].active.push_back(cell);
  return true;
}

bool ReservationTable::reserve_from(const Cell& cell, Tick from, RobotId owner) {
  if (!is_free_from(cell, from, owner)) return false;
  Timeline& line = get(cell);
  if (line.permanent_from != kForever && line.permanent_owner != owner) return false;
  line.permanent_from = std::min(line.permanent_from, from);
  line.permanent_owner = owner;
  cells_of_[owner].active.push_back(cell);
  return true;
}

bool ReservationTable::reserve_endpoint(const Cell& cell, RobotId owner) {
  if (!is_free_from(cell, std::numeric_limits<Tick>::min(), owner)) return false;
  get(cell).endpoint_owner = owner;
  return true;
}

Tick ReservationTable::held_for_ever_from(const Cell& cell, RobotId owner) const {
  const Timeline* line = find(cell);
  if (!line) return kForever;
  if (line->endpoint_owner != kStructureOwner && line->endpoint_owner != owner)
    return std::numeric_limits<Tick>::min();
  if (line->permanent_from != kForever && line->permanent_owner != owner)
    return line->permanent_from;
  return kForever;
}

void ReservationTable::cancel_permanent(const Cell& cell, RobotId owner) {
  Timeline& line = get(cell);
  if (line.permanent_owner == owner) {
    line.permanent_from = kForever;
    line.permanent_owner = kStructureOwner;
  }
}

Tick ReservationTable::free_for_ever_from(const Cell& cell) const {
  const Timeline* line = find(cell);
  if (!line) return 0;
  if (line->endpoint_owner != kStructureOwner || line->permanent_from != kForever) return kForever;
  return line->ticks.empty() ? 0 : line->ticks.back().first + 1;
}

void ReservationTable::release_from(RobotId owner, Tick from) {
  const auto it = cells_of_.find(owner);
  if (it == cells_of_.end()) return;
  OwnerCells& mine = it->second;
  std::vector<Cell> cells = std::move(mine.active);
  mine.active.clear();
  if (from < mine.released_from) {
    cells.insert(cells.end(), mine.settled.begin(), mine.settled.end());
    mine.settled.clear();
    mine.settled_distinct = 0;
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  for (const Cell& c : cells) {
    Timeline& line = get(c);
    Entries& ticks = line.ticks;
    if (line.permanent_owner == owner && line.permanent_from != kForever) {
      // From its start on, only the owner holds the cell: what lay before `from` stays, as ticks.
      const Tick start = line.permanent_from;
      line.permanent_from = kForever;
      line.permanent_owner = kStructureOwner;
      ticks.erase(first_at_or_after(ticks, start), ticks.end());
      for (Tick t = start; t < from; ++t) ticks.emplace_back(t, owner);
    }
    // Only the tail from `from` on changes; the past, however long, is not looked at.
    const auto tail = ticks.begin() + (first_at_or_after(ticks, from) - ticks.cbegin());
    ticks.erase(
        std::remove_if(tail, ticks.end(),
                       [&](const std::pair<Tick, RobotId>& e) { return e.second == owner; }),
        ticks.end());
    // It may still hold the owner's ticks before `from` (settled may list more cells than that:
    // they are only looked at again by a release further back).
    mine.settled.push_back(c);
  }
  if (mine.settled.size() > 2 * mine.settled_distinct + 64) {
    std::sort(mine.settled.begin(), mine.settled.end());
    mine.settled.erase(std::unique(mine.settled.begin(), mine.settled.end()), mine.settled.end());
    mine.settled_distinct = mine.settled.size();
  }
  mine.released_from = from;  // every settled cell now holds the owner's ticks < from only
}

}  // namespace voxplan::planning
