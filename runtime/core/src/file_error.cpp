#include "kinegen/core/file_error.hpp"

namespace kinegen {

namespace {

std::string located(const std::string& file, int line, int column, const std::string& key, const std::string& reason) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  if (line > 0 && column > 0) where += ":" + std::to_string(column);
  return where + ": " + (key.empty() ? "" : key + ": ") + reason;
}

}  // namespace

FileError::FileError(std::string file, int line, int column, std::string key, const std::string& reason)
    : std::runtime_error(located(file, line, column, key, reason)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)) {}

}  // namespace kinegen
