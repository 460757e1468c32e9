// The PLY check read_mesh runs before CGAL 5.5's PLY reader sees a file (internal to io/).
#pragma once

#include <string>

namespace voxplan::io::detail {

/// Reads the PLY file at `path` as CGAL 5.5's reader would — the header as it parses it (the
/// format from line 2 only), then every value of every element in order — and refuses, before
/// CGAL allocates anything, what that reader takes on trust: element counts the file cannot hold,
/// a property before any element, vertex coordinates that are not float or double, a header
/// without `end_header`, list counts that are negative or larger than the rest of the file, and a
/// body that is truncated or garbled (on which CGAL's reader goes on reading list counts from a
/// failed stream, that is uninitialised values, and sizes vectors by them). Accepts every file
/// CGAL reads in full. O(file size).
/// @throws FormatError naming the element, item and property at fault.
void check_ply_file(const std::string& path);

}  // namespace voxplan::io::detail
