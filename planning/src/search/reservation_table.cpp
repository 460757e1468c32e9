#include "voxplan/planning/search/reservation_table.hpp"

#include <algorithm>

namespace voxplan::planning {

using geometry::Cell;

namespace {

// The first run that ends at or after `tick` (the run holding it, if one does). Searches look at
// the present and the future, near the end of a timeline that also holds the whole past: gallop
// back from the end, then bisect. O(log(runs from the end)).
template <class Runs>
inline auto first_ending_at_or_after(Runs& runs, Tick tick) {
  if (runs.empty() || runs.back().last < tick) return runs.end();  // the common case
  std::size_t hi = runs.size(), step = 1;
  while (hi > 0 && runs[hi - 1].last >= tick) {
    const std::size_t lo = hi > step ? hi - step : 0;
    if (runs[lo].last < tick) {
      return std::lower_bound(runs.begin() + static_cast<std::ptrdiff_t>(lo) + 1,
                              runs.begin() + static_cast<std::ptrdiff_t>(hi), tick,
                              [](const auto& r, Tick t) { return r.last < t; });
    }
    hi = lo;
    step *= 2;
  }
  return runs.begin() + static_cast<std::ptrdiff_t>(hi);
}

// Appends ticks first..last of `owner`, merged into the last run if it is the owner's and adjacent.
// @pre every run ends before `first`.
template <class Runs>
inline void append_run(Runs& runs, Tick first, Tick last, RobotId owner) {
  if (!runs.empty() && runs.back().owner == owner && runs.back().last + 1 == first) {
    runs.back().last = last;
  } else {
    runs.push_back({first, last, owner});
  }
}

}  // namespace

ReservationTable::ReservationTable(const Cell& lo, const Cell& hi) : box_(lo, hi) {
  dense_.resize(box_.size());
  quiet_from_.assign(dense_.size(), std::numeric_limits<Tick>::min());
}

Tick ReservationTable::quiet_tick(const Timeline& line) {
  if (line.endpoint_owner != kStructureOwner || line.permanent_from != kForever) return kForever;
  return line.runs.empty() ? line.forgotten_end : line.runs.back().last + 1;
}

void ReservationTable::requiet(const Cell& cell) {
  if (const std::size_t i = dense_index(cell); i != kNotDense)
    quiet_from_[i] = quiet_tick(dense_[i]);
}

// Inlined into the queries: a search asks free_run for every cell of every move it generates, and
// the call alone was 5 % of a large build's time.
[[gnu::always_inline]] inline const ReservationTable::Timeline* ReservationTable::find(
    const Cell& c) const {
  if (const std::size_t i = dense_index(c); i != kNotDense) return &dense_[i];
  const auto it = sparse_.find(geometry::pack(c));
  return it == sparse_.end() ? nullptr : &it->second;
}

ReservationTable::Timeline& ReservationTable::get(const Cell& c) {
  if (const std::size_t i = dense_index(c); i != kNotDense) return dense_[i];
  return sparse_[geometry::pack(c)];
}

bool ReservationTable::is_free(const Cell& cell, Tick tick, RobotId owner) const {
  if (const std::size_t i = dense_index(cell); i != kNotDense && tick >= quiet_from_[i])
    return true;
  const Timeline* line = find(cell);
  if (!line) return true;
  if (line->endpoint_owner != kStructureOwner && line->endpoint_owner != owner) return false;
  if (tick >= line->permanent_from && line->permanent_owner != owner) return false;
  const auto it = first_ending_at_or_after(line->runs, tick);
  return it == line->runs.end() || it->first > tick || it->owner == owner;
}

ReservationTable::FreeRun ReservationTable::free_run_in_timeline(const Cell& cell, Tick from,
                                                                 RobotId owner) const {
  const Timeline* line = find(cell);
  if (!line) return {from, kForever};
  if (line->endpoint_owner != kStructureOwner && line->endpoint_owner != owner) return {};
  const Tick closed = line->permanent_from != kForever && line->permanent_owner != owner
                          ? line->permanent_from
                          : kForever;
  FreeRun run{from, closed};
  auto it = first_ending_at_or_after(line->runs, from);
  // Runs held by others that hold the start push it on (the owner's own runs do not)...
  for (; it != line->runs.end() && it->first <= run.first; ++it)
    if (it->owner != owner) run.first = it->last + 1;
  if (run.first >= closed) return {};
  // ...and the next one held by another owner ends the run.
  for (; it != line->runs.end() && it->first < run.end; ++it) {
    if (it->owner != owner) run.end = it->first;
  }
  return run;
}

void ReservationTable::holders_from(const Cell& cell, Tick from, RobotId owner,
                                    std::vector<std::pair<RobotId, Tick>>& out) const {
  const Timeline* line = find(cell);
  if (!line) return;
  for (auto it = first_ending_at_or_after(line->runs, from); it != line->runs.end(); ++it)
    if (it->owner != owner) out.emplace_back(it->owner, it->last);
}

bool ReservationTable::is_free_from(const Cell& cell, Tick from, RobotId owner) const {
  if (const std::size_t i = dense_index(cell); i != kNotDense && from >= quiet_from_[i])
    return true;
  const Timeline* line = find(cell);
  if (!line) return true;
  if (line->endpoint_owner != kStructureOwner && line->endpoint_owner != owner) return false;
  if (line->permanent_from != kForever && line->permanent_owner != owner) return false;
  for (auto it = first_ending_at_or_after(line->runs, from); it != line->runs.end(); ++it) {
    if (it->owner != owner) return false;
  }
  return true;
}

bool ReservationTable::reserve(const Cell& cell, Tick tick, RobotId owner) {
  if (!is_free(cell, tick, owner)) return false;
  Timeline& line = get(cell);
  auto& runs = line.runs;
  if (runs.empty() || runs.back().last < tick) {
    append_run(runs, tick, tick, owner);
  } else {
    const auto it = runs.begin() + (first_ending_at_or_after(runs, tick) - runs.cbegin());
    if (it->first <= tick) return true;  // already ours (is_free)
    const bool joins_before =
        it != runs.begin() && std::prev(it)->owner == owner && std::prev(it)->last + 1 == tick;
    const bool joins_after = it->owner == owner && it->first == tick + 1;
    if (joins_before && joins_after) {
      std::prev(it)->last = it->last;
      runs.erase(it);
    } else if (joins_before) {
      std::prev(it)->last = tick;
    } else if (joins_after) {
      it->first = tick;
    } else {
      runs.insert(it, {tick, tick, owner});
    }
  }
  requiet(cell);
  // A robot standing still reserves the same one or two cells tick after tick: list them once.
  std::vector<Cell>& active = cells_of_[owner].active;
  const std::size_t n = active.size();
  if (!(n >= 1 && active[n - 1] == cell) && !(n >= 2 && active[n - 2] == cell))
    active.push_back(cell);
  return true;
}

bool ReservationTable::reserve_from(const Cell& cell, Tick from, RobotId owner) {
  if (!is_free_from(cell, from, owner)) return false;
  Timeline& line = get(cell);
  if (line.permanent_from != kForever && line.permanent_owner != owner) return false;
  line.permanent_from = std::min(line.permanent_from, from);
  line.permanent_owner = owner;
  requiet(cell);
  cells_of_[owner].active.push_back(cell);
  return true;
}

bool ReservationTable::reserve_endpoint(const Cell& cell, RobotId owner) {
  if (!is_free_from(cell, std::numeric_limits<Tick>::min(), owner)) return false;
  get(cell).endpoint_owner = owner;
  requiet(cell);
  return true;
}

Tick ReservationTable::held_for_ever_from(const Cell& cell, RobotId owner) const {
  if (const std::size_t i = dense_index(cell); i != kNotDense && quiet_from_[i] != kForever)
    return kForever;  // neither an endpoint nor a permanent reservation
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
    requiet(cell);
  }
}

Tick ReservationTable::free_for_ever_from(const Cell& cell) const {
  const Timeline* line = find(cell);
  return line ? quiet_tick(*line) : 0;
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
    auto& runs = line.runs;
    if (line.permanent_owner == owner && line.permanent_from != kForever) {
      // From its start on, only the owner holds the cell: what lay before `from` stays, as a run.
      const Tick start = line.permanent_from;
      line.permanent_from = kForever;
      line.permanent_owner = kStructureOwner;
      auto at = runs.begin() + (first_ending_at_or_after(runs, start) - runs.cbegin());
      if (at != runs.end() && at->first < start) (at++)->last = start - 1;
      runs.erase(at, runs.end());
      if (start < from) append_run(runs, start, from - 1, owner);
    }
    // Only the tail from `from` on changes; the past, however long, is not looked at.
    auto tail = runs.begin() + (first_ending_at_or_after(runs, from) - runs.cbegin());
    if (tail != runs.end() && tail->first < from && tail->owner == owner) {
      (tail++)->last = from - 1;  // the run straddles `from`: its past stays
    }
    runs.erase(std::remove_if(tail, runs.end(), [&](const Run& r) { return r.owner == owner; }),
               runs.end());
    requiet(c);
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

void ReservationTable::forget_before(Tick tick) {
  auto forget = [&](Timeline& line) {
    auto& runs = line.runs;
    if (runs.empty() || runs.front().last >= tick) return;
    const auto keep =
        std::partition_point(runs.begin(), runs.end(), [&](const Run& r) { return r.last < tick; });
    line.forgotten_end = std::max(line.forgotten_end, std::prev(keep)->last + 1);
    runs.erase(runs.begin(), keep);
    if (runs.capacity() > 2 * runs.size() + 8) runs.shrink_to_fit();
  };
  for (Timeline& line : dense_) forget(line);
  for (auto& [key, line] : sparse_) forget(line);
}

std::size_t ReservationTable::run_count() const {
  std::size_t n = 0;
  for (const Timeline& line : dense_) n += line.runs.size();
  for (const auto& [key, line] : sparse_) n += line.runs.size();
  return n;
}

}  // namespace voxplan::planning
