#include "arguments.hpp"

#include <fmt/format.h>
#include <glob.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "kinegen/core/atomic_file.hpp"

namespace kinegen::cli {

std::vector<std::string> sorted_glob(const std::string& pattern) {
  std::error_code ec;
  const std::string expanded = std::filesystem::is_directory(pattern, ec) ? pattern + "/*" : pattern;
  std::vector<std::string> files;
  glob_t found{};
  if (::glob(expanded.c_str(), 0, nullptr, &found) == 0) {
    for (std::size_t i = 0; i < found.gl_pathc; ++i) {
      if (!std::filesystem::is_directory(found.gl_pathv[i], ec)) files.emplace_back(found.gl_pathv[i]);
    }
  }
  ::globfree(&found);
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<double> parse_numbers(const std::string& text, int count, const std::string& option, bool keep_non_finite) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0') {
      throw std::invalid_argument(fmt::format("{}: '{}' is not a number (value {})", option, item, values.size() + 1));
    }
    if (!std::isfinite(v) && !keep_non_finite)
      throw std::invalid_argument(fmt::format("{}: value {} is not finite", option, values.size() + 1));
    values.push_back(v);
    start = comma + 1;
  }
  if (count >= 0 && static_cast<int>(values.size()) != count) {
    throw std::invalid_argument(fmt::format("{}: expected {} values, got {}", option, count, values.size()));
  }
  return values;
}

void print_or_write(const std::string& text, const std::string& path) {
  if (path.empty()) {
    std::cout << text;
    return;
  }
  write_file_atomically(path, text);
  std::cerr << "wrote " << path << "\n";
}

}  // namespace kinegen::cli
