// The error of every reader in io/: one line naming the source and the problem.
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>

#include "voxplan/error.hpp"

namespace voxplan::io {

/// Thrown by readers for unreadable files and malformed or invalid content. `what()` is one line:
/// "<source>: <problem>".
class FormatError : public Error {
 public:
  FormatError(const std::string& source, const std::string& problem)
      : Error(source + ": " + problem) {}
};

/// The whole content of a file. @throws FormatError if it cannot be opened or read.
std::string read_text_file(const std::string& path);

/// The file opened for reading (binary), for readers that stream it. @throws FormatError if it is a
/// directory or cannot be opened.
std::ifstream open_text_file(const std::string& path);

}  // namespace voxplan::io
