// Tables of an enum's values and their names (not API): every enum ↔ name mapping of planning/
// goes through these two functions, so a value and its name are written once.
#pragma once

#include <optional>
#include <string_view>
#include <utility>

namespace voxplan::planning::detail {

/// The name of `value` in `table` (an array of {value, name} pairs); the first name if absent.
template <class Table, class Value>
constexpr std::string_view name_in(const Table& table, Value value) {
  for (const auto& [v, name] : table) {
    if (v == value) return name;
  }
  return table.front().second;
}

/// The value named `name` in `table`, or nullopt.
template <class Table>
constexpr auto value_in(const Table& table, std::string_view name)
    -> std::optional<typename Table::value_type::first_type> {
  for (const auto& [v, n] : table) {
    if (n == name) return v;
  }
  return std::nullopt;
}

}  // namespace voxplan::planning::detail
