#include "voxplan/io/format_error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace voxplan::io {

std::ifstream open_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FormatError(path, "cannot read file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, std::string("cannot open file: ") + std::strerror(errno));
  return in;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in = open_text_file(path);
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw FormatError(path, "cannot read file");
  return std::move(content).str();
}

}  // namespace voxplan::io
