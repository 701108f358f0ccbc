// Reading a whole input file (robot, camera, tracker-format file): a missing
// path, a directory, a file above the size limit and a binary file are
// refused as Error (a FileError such as RobotFileError) naming the file.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "kinegen/core/file_error.hpp"

namespace kinegen {

template <class Error>
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes, const std::string& kind) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw Error(path, 0, 0, "", "cannot open the file: no such file");
  if (std::filesystem::is_directory(status)) throw Error(path, 0, 0, "", "is a directory, not a " + kind);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, 0, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) {
      throw Error(path, 0, 0, "", "the file has " + std::to_string(size) + " bytes; a " + kind + " may have at most " +
                                      std::to_string(max_bytes >> 20) + " MiB");
    }
  }
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw Error(path, 0, 0, "", "more than " + std::to_string(max_bytes >> 20) + " MiB; a " + kind + " may not be larger");
    }
  }
  if (text.find('\0') != std::string::npos) throw Error(path, 0, 0, "", "a binary file (NUL bytes), not a " + kind);
  return text;
}

}  // namespace kinegen
