// Argument parsing and output helpers shared by the CLI's commands.
#pragma once

#include <string>
#include <vector>

namespace kinegen::cli {

// Comma-separated finite numbers; `count` of them unless count < 0. Throws
// std::invalid_argument naming the option and the value (exit code 2).
// keep_non_finite: NaN and infinities are returned for the caller's own
// check (parse_joints names the joint), else refused here.
std::vector<double> parse_numbers(const std::string& text, int count, const std::string& option, bool keep_non_finite = false);

// `text` to standard output, or atomically to `path` (temporary file, then rename).
void print_or_write(const std::string& text, const std::string& path);

}  // namespace kinegen::cli
