// An input file that cannot be used: robot files, measurement and camera files
// derive from it. what() reads "FILE:LINE:COLUMN: KEY: reason" (line and column
// 1-based; "FILE: KEY: reason" when the problem has no position). Commands map
// it to exit code 2.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace kinegen {

class FileError : public std::runtime_error {
 public:
  FileError(std::string file, int line, int column, std::string key, const std::string& reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
};

// The position of the first byte of `text` that is not valid UTF-8 text: an
// invalid sequence, or a control character other than tab, LF and CR
// (std::string::npos when it is all valid); `line` gets its 1-based line.
std::size_t invalid_utf8_at(const std::string& text, int& line);

// Throws Error(path, line, ...) when `text` is not valid UTF-8: input files are
// UTF-8 text (YAML requires it; XML parsers silently swallow markup after a
// stray lead byte).
template <class Error>
void expect_utf8(const std::string& text, const std::string& path) {
  int line = 0;
  const std::size_t at = invalid_utf8_at(text, line);
  if (at != std::string::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[at]));
    throw Error(path, line, 0, "", std::string("not UTF-8 text (byte ") + byte + " at offset " + std::to_string(at) + ")");
  }
}

// A robot file (YAML or URDF) that cannot be used.
class RobotFileError : public FileError {
 public:
  using FileError::FileError;
};

// A measurement or configuration file (CSV) that cannot be used.
class MeasurementFileError : public FileError {
 public:
  using FileError::FileError;
};

// An output that could not be written (a directory that is missing or not
// writable, a target that is not a regular file). Commands map it to exit code 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kinegen
