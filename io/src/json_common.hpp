// Shared helpers of the JSON readers in io/ (private to the library).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "voxplan/geometry/lattice.hpp"
#include "voxplan/io/format_error.hpp"

namespace voxplan::io::detail {

using Json = nlohmann::json;

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
inline std::string without_exception_id(std::string what) {
  if (const auto end = what.find("] ");
      what.rfind("[json.exception", 0) == 0 && end != std::string::npos) {
    what.erase(0, end + 2);
  }
  return what;
}

/// Parses JSON from `input` (text, or a stream nlohmann reads as it goes) through nlohmann's parser
/// `callback` (nullptr: none). @throws FormatError "malformed JSON: ..." with nlohmann's position,
/// for a syntax error and for a number no double holds (1e400: nlohmann's out_of_range); what the
/// callback throws passes through.
template <class Input>
Json parse_json(Input&& input, const Json::parser_callback_t& callback, const std::string& source) {
  try {
    return Json::parse(std::forward<Input>(input), callback);
  } catch (const Json::exception& e) {
    throw FormatError(source, "malformed JSON: " + without_exception_id(e.what()));
  }
}

/// Parses JSON text. @throws FormatError as above.
inline Json parse_json(const std::string& text, const std::string& source) {
  return parse_json(text, nullptr, source);
}

/// A short description of a value for messages: scalars as written, containers by their type only
/// (serialising an arbitrary container could recurse as deep as the input is nested).
inline std::string describe(const Json& j) {
  if (j.is_structured()) return std::string("a JSON ") + j.type_name();
  std::string text = j.dump();
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  return text;
}

/// The member `key` of object `j` (at `path`). @throws FormatError if `j` is no object or lacks it.
inline const Json& member(const Json& j, const char* key, const std::string& path,
                          const std::string& source) {
  if (!j.is_object()) throw FormatError(source, path + " is not an object");
  const auto it = j.find(key);
  if (it == j.end()) throw FormatError(source, "missing \"" + std::string(key) + "\" in " + path);
  return *it;
}

/// An integer coordinate within +/-kMaxCoordinate. @throws FormatError naming `path`.
inline std::int32_t coordinate(const Json& j, const std::string& path, const std::string& source) {
  if (!j.is_number_integer()) {
    throw FormatError(source, path + " is not an integer (" + describe(j) + ")");
  }
  if (j.is_number_unsigned() ? j.get<std::uint64_t>() > std::uint64_t{geometry::kMaxCoordinate}
                             : (j.get<std::int64_t>() > geometry::kMaxCoordinate ||
                                j.get<std::int64_t>() < -geometry::kMaxCoordinate)) {
    throw FormatError(source, path + " = " + j.dump() + " is out of range (|coordinate| <= " +
                                  std::to_string(geometry::kMaxCoordinate) + ")");
  }
  return static_cast<std::int32_t>(j.get<std::int64_t>());
}

/// An array of exactly `n` integer coordinates. @throws FormatError naming `path`.
template <std::size_t N>
std::array<std::int32_t, N> coordinates(const Json& j, const std::string& path,
                                        const std::string& source) {
  if (!j.is_array() || j.size() != N) {
    throw FormatError(
        source, path + " is not an array of " + std::to_string(N) + " integers (" +
                    (j.is_array() ? std::to_string(j.size()) + " entries" : describe(j)) + ")");
  }
  std::array<std::int32_t, N> result{};
  for (std::size_t i = 0; i < N; ++i)
    result[i] = coordinate(j[i], path + "[" + std::to_string(i) + "]", source);
  return result;
}

/// A cell [x, y, z] at `path`.
inline geometry::Cell cell(const Json& j, const std::string& path, const std::string& source) {
  const auto [x, y, z] = coordinates<3>(j, path, source);
  return {x, y, z};
}

/// An array at `path`. @throws FormatError if not an array.
/// Refuses members of `object` (at `path`) not in `known`: a typo would otherwise be ignored.
inline void only(const Json& object, const std::string& path,
                 std::initializer_list<const char*> known, const std::string& source) {
  if (!object.is_object()) throw FormatError(source, path + " is not an object");
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) throw FormatError(source, "unknown field \"" + it.key() + "\" in " + path);
  }
}

inline const Json& array(const Json& j, const std::string& path, const std::string& source) {
  if (!j.is_array()) throw FormatError(source, path + " is not an array");
  return j;
}

}  // namespace voxplan::io::detail
