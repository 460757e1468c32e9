#include "json_cells.hpp"

#include <cstdint>

namespace voxplan::io::detail {

namespace {

// One step of the path to the value being parsed: an object key, or an array index.
struct PathStep {
  std::string key;        // empty for an array element
  std::size_t index = 0;  // for an array element: its index; for an array: the next index
  bool is_array = false;
};

class CellSaxHandler {
 public:
  CellSaxHandler(CellDocument& document, const std::vector<std::string_view>& patterns)
      : document_(document), patterns_(patterns) {}

  const std::string& error() const { return error_; }

  // --- scalars
  bool null() { return scalar(Json(nullptr)); }
  bool boolean(bool v) { return scalar(Json(v)); }
  bool number_integer(std::int64_t v) {
    return integer(v, v < -geometry::kMaxCoordinate || v > geometry::kMaxCoordinate, Json(v));
  }
  bool number_unsigned(std::uint64_t v) {
    return integer(static_cast<std::int64_t>(v), v > std::uint64_t{geometry::kMaxCoordinate},
                   Json(v));
  }
  bool number_float(double v, const std::string&) { return scalar(Json(v)); }
  bool string(std::string& v) { return scalar(Json(v)); }
  bool binary(Json::binary_t&) { return fail("unexpected binary value"); }  // never in JSON text

  // --- containers
  bool start_object(std::size_t) {
    if (in_cells_ > 0) return fail_in_cells("a JSON object");
    started_ = true;
    Json* value = add(Json::object());
    dom_stack_.push_back(value);
    path_.push_back({});
    return true;
  }
  bool key(std::string& k) {
    path_.back().key = k;
    return true;
  }
  bool end_object() {
    dom_stack_.pop_back();
    path_.pop_back();
    return finish_value();
  }
  bool start_array(std::size_t) {
    if (in_cells_ == 2) return fail_in_cells("a JSON array");
    if (in_cells_ == 1) {  // a cell begins
      in_cells_ = 2;
      component_ = 0;
      return true;
    }
    if (!started_) {
      started_ = true;
      return fail("a document must be a JSON object");
    }
    if (matches_cell_path()) {
      const std::size_t list = document_.cell_lists.size();
      document_.cell_lists.emplace_back();
      add(Json::binary({}, list));
      cells_ = &document_.cell_lists.back();
      in_cells_ = 1;
      cell_index_ = 0;
      return true;
    }
    Json* value = add(Json::array());
    dom_stack_.push_back(value);
    path_.push_back({"", 0, true});
    return true;
  }
  bool end_array() {
    if (in_cells_ == 2) {
      if (component_ != 3)
        return fail(cell_path() + " is not an array of 3 integers (" + std::to_string(component_) +
                    " entries)");
      cells_->push_back(cell_);
      ++cell_index_;
      in_cells_ = 1;
      return true;
    }
    if (in_cells_ == 1) {
      in_cells_ = 0;
      cells_ = nullptr;
      return finish_value();
    }
    dom_stack_.pop_back();
    path_.pop_back();
    return finish_value();
  }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    return fail("malformed JSON: " + without_exception_id(e.what()));
  }

 private:
  bool fail(const std::string& message) {
    if (error_.empty()) error_ = message;
    return false;
  }
  bool fail_in_cells(const std::string& what) {
    if (in_cells_ == 1) return fail(cell_path() + " is not an array of 3 integers (" + what + ")");
    return fail(component_path() + " is not an integer (" + what + ")");
  }

  bool scalar(Json value) {
    if (in_cells_ > 0) return fail_in_cells(describe(value));
    if (!started_) {
      started_ = true;
      return fail("a document must be a JSON object");
    }
    add(std::move(value));
    return finish_value();
  }
  bool integer(std::int64_t v, bool out_of_range, Json value) {
    if (in_cells_ == 2) {
      if (component_ >= 3)
        return fail(cell_path() + " is not an array of 3 integers (more entries)");
      if (out_of_range) {
        return fail(component_path() + " = " + value.dump() + " is out of range (|coordinate| <= " +
                    std::to_string(geometry::kMaxCoordinate) + ")");
      }
      const auto c = static_cast<std::int32_t>(v);
      (component_ == 0 ? cell_.x : component_ == 1 ? cell_.y : cell_.z) = c;
      ++component_;
      return true;
    }
    return scalar(std::move(value));
  }

  // Inserts a value into the innermost open container (or as the root); returns where it lives.
  Json* add(Json value) {
    if (dom_stack_.empty()) {
      document_.dom = std::move(value);
      return &document_.dom;
    }
    Json& top = *dom_stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(value));
      return &top.back();
    }
    Json& slot = top[path_.back().key];
    slot = std::move(value);
    return &slot;
  }
  // After a complete value inside an array, the next element gets the next index.
  bool finish_value() {
    if (!path_.empty() && path_.back().is_array) ++path_.back().index;
    return true;
  }

  bool matches_cell_path() const {
    for (const std::string_view pattern : patterns_) {
      std::size_t at = 0, depth = 0;
      bool ok = true;
      while (ok && at <= pattern.size()) {
        const std::size_t end = std::min(pattern.find('/', at), pattern.size());
        const std::string_view part = pattern.substr(at, end - at);
        ok = depth < path_.size() &&
             (path_[depth].is_array ? part == "#" : part == path_[depth].key);
        ++depth;
        at = end + 1;
      }
      if (ok && depth == path_.size()) return true;
    }
    return false;
  }
  std::string path_text() const {
    std::string text;
    for (const PathStep& step : path_) {
      if (step.is_array) {
        text += '[';
        text += std::to_string(step.index);
        text += ']';
      } else {
        if (!text.empty()) text += '.';
        text += step.key;
      }
    }
    return text;
  }
  std::string cell_path() const { return path_text() + "[" + std::to_string(cell_index_) + "]"; }
  std::string component_path() const {
    return cell_path() + "[" + std::to_string(component_) + "]";
  }

  CellDocument& document_;
  const std::vector<std::string_view>& patterns_;
  std::vector<Json*> dom_stack_;
  std::vector<PathStep> path_;
  bool started_ = false;
  int in_cells_ = 0;  // 0: not in a cell list; 1: in the list; 2: in one cell
  std::vector<geometry::Cell>* cells_ = nullptr;
  std::size_t cell_index_ = 0;
  int component_ = 0;
  geometry::Cell cell_;
  std::string error_;
};

}  // namespace

CellDocument parse_cell_document(const std::string& text, const std::string& source,
                                 const std::vector<std::string_view>& cell_paths) {
  CellDocument document;
  CellSaxHandler handler(document, cell_paths);
  if (!Json::sax_parse(text, &handler) || !handler.error().empty()) {
    throw FormatError(source, handler.error().empty() ? "malformed JSON" : handler.error());
  }
  return document;
}

const std::vector<geometry::Cell>& cell_list(const CellDocument& document, const Json& j,
                                             const std::string& what, const std::string& source) {
  if (!j.is_binary() || !j.get_binary().has_subtype() ||
      j.get_binary().subtype() >= document.cell_lists.size()) {
    throw FormatError(source, what + " is not an array");
  }
  return document.cell_lists[j.get_binary().subtype()];
}

}  // namespace voxplan::io::detail
