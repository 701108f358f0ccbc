#include "kinegen/core/file_error.hpp"

#include <cstdint>

namespace kinegen {

namespace {

std::string located(const std::string& file, int line, int column, const std::string& key, const std::string& reason) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  if (line > 0 && column > 0) where += ":" + std::to_string(column);
  return where + ": " + (key.empty() ? "" : key + ": ") + reason;
}

}  // namespace

std::size_t invalid_utf8_at(const std::string& text, int& line) {
  line = 1;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c == '\n') ++line;
    std::size_t extra = 0;
    std::uint32_t code = c;
    if (c < 0x80) {
      // Control characters other than tab, LF and CR (and DEL) are not text:
      // YAML forbids them, XML all but DEL.
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) return i;
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1, code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2, code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3, code = c & 0x07;
    } else {
      return i;
    }
    if (i + extra >= n) return i;  // truncated sequence
    for (std::size_t k = 1; k <= extra; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return i;
      code = (code << 6) | (s[i + k] & 0x3F);
    }
    // Overlong forms, surrogates and code points above U+10FFFF are invalid too.
    static const std::uint32_t kMinimum[] = {0, 0x80, 0x800, 0x10000};
    if (code < kMinimum[extra] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return i;
    i += extra + 1;
  }
  return std::string::npos;
}

FileError::FileError(std::string file, int line, int column, std::string key, const std::string& reason)
    : std::runtime_error(located(file, line, column, key, reason)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)) {}

}  // namespace kinegen
