// A JSON reader for files dominated by long lists of cells (scenarios, orders): nlohmann's SAX
// interface builds a small DOM for everything else and reads the cell lists directly into vectors,
// which is several times faster and leaner than a full DOM of millions of 3-element arrays.
// Private to io/.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "json_common.hpp"

namespace voxplan::io::detail {

/// The parsed document: the DOM, in which every cell list is replaced by a marker, and the lists.
struct CellDocument {
  Json dom;
  std::vector<std::vector<geometry::Cell>> cell_lists;
};

/// Parses `text`. Arrays at the paths `cell_paths` — key names separated by '/', '#' for any array
/// index, e.g. "voxels" or "nodes/#/voxels" — must hold [x, y, z] integer triples within the
/// coordinate limits and are read as cell lists.
/// @throws FormatError naming `source`, the JSON path and the problem (malformed JSON with its
///         position; "voxels[3][1] is not an integer (0.5)"; ...). O(size of text).
CellDocument parse_cell_document(const std::string& text, const std::string& source,
                                 const std::vector<std::string_view>& cell_paths);

/// The cell list `j` stands for. @throws FormatError "<what> is not an array" if `j` is no cell
/// list.
const std::vector<geometry::Cell>& cell_list(const CellDocument& document, const Json& j,
                                             const std::string& what, const std::string& source);

}  // namespace voxplan::io::detail
