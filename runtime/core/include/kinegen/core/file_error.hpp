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
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string reason_;
};

// The position of the first byte of `text` that is not valid UTF-8 text: an
// invalid sequence, or a control character other than tab, LF and CR
// (std::string::npos when it is all valid); `line` gets its 1-based line.
std::size_t invalid_utf8_at(const std::string& text, int& line);

// `text` with every byte invalid_utf8_at refuses written as \xHH (a message
// quoting a user's bytes prints no raw binary or terminal control codes).
std::string printable_text(const std::string& text);

// "" when `path` is a regular file (after symbolic links), else why it cannot
// be read as a `kind` ("robot file", "CSV file"): missing, a directory, a FIFO,
// a device or a socket. Nothing is opened: a FIFO without a writer would block.
std::string input_file_problem(const std::string& path, const std::string& kind);

// "" when `text` is valid UTF-8 text, else "not UTF-8 text (byte 0xHH at
// offset N)", N counted from `offset` (where `text` starts in its file); `line`
// gets the byte's 1-based line in `text` and `at` its position.
std::string utf8_problem(const std::string& text, std::size_t offset = 0, int* line = nullptr, std::size_t* at = nullptr);

// Throws Error(path, line, ...) when `text` is not valid UTF-8: input files are
// UTF-8 text (YAML requires it; XML parsers silently swallow markup after a
// stray lead byte).
template <class Error>
void expect_utf8(const std::string& text, const std::string& path) {
  int line = 0;
  if (const std::string problem = utf8_problem(text, 0, &line); !problem.empty()) throw Error(path, line, 0, "", problem);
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
