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

// The files a glob pattern (*, ?, [...]) matches, directories left out, in
// sorted order; a directory alone stands for every file in it. The one
// expansion of --images and its kin, so that the output check
// (check_output_paths) protects exactly the files a command reads.
std::vector<std::string> sorted_glob(const std::string& pattern);

// `text` to standard output, or atomically to `path` (temporary file, then rename).
void print_or_write(const std::string& text, const std::string& path);

}  // namespace kinegen::cli
