#include "kinegen/core/file_error.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>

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

std::string utf8_problem(const std::string& text, std::size_t offset, int* line, std::size_t* at) {
  int l = 0;
  const std::size_t bad = invalid_utf8_at(text, l);
  if (bad == std::string::npos) return "";
  if (line) *line = l;
  if (at) *at = bad;
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
  return std::string("not UTF-8 text (byte ") + byte + " at offset " + std::to_string(offset + bad) + ")";
}

std::string printable_text(const std::string& text) {
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    int line = 0;
    const std::size_t bad = invalid_utf8_at(text.substr(at), line);
    const std::size_t good = bad == std::string::npos ? text.size() - at : bad;
    out.append(text, at, good);
    at += good;
    if (at == text.size()) break;
    const unsigned char c = static_cast<unsigned char>(text[at++]);
    char escape[8];
    std::snprintf(escape, sizeof escape, "\\x%02X", c);
    out += escape;
  }
  return out;
}

std::string input_file_problem(const std::string& path, const std::string& kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows symbolic links; opens nothing
  if (ec || !fs::exists(status)) return "cannot open the file: no such file";
  switch (status.type()) {
    case fs::file_type::regular: return "";
    case fs::file_type::directory:
      return std::string("is a directory, not a") + (kind.find_first_of("aeiou") == 0 ? "n " : " ") + kind;
    case fs::file_type::fifo: return "is a FIFO (named pipe), not a regular file";
    case fs::file_type::socket: return "is a socket, not a regular file";
    case fs::file_type::character:
    case fs::file_type::block: return "is a device, not a regular file";
    default: return "is not a regular file";
  }
}

FileError::FileError(std::string file, int line, int column, std::string key, const std::string& reason)
    : std::runtime_error(located(file, line, column, key, reason)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      reason_(reason) {}

}  // namespace kinegen
