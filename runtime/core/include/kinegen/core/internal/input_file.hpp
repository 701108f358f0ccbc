// Reading a whole input file (robot, camera, tracker-format file): a missing
// path, anything but a regular file (a directory, a FIFO, a device:
// input_file_problem), a file above the size limit and a binary file are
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
  if (const std::string problem = input_file_problem(path, kind); !problem.empty()) throw Error(path, 0, 0, "", problem);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw Error(path, 0, 0, "",
                "the file has " + std::to_string(size) + " bytes; a " + kind + " may have at most " +
                    std::to_string(max_bytes >> 20) + " MiB");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, 0, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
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
