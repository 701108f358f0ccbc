// Running another program (gnuplot for the reports, cmake and the compiler for
// `kinegen check`) from an argument vector: no shell sees the arguments, so a
// path with quotes, spaces or `;` in it is only a path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kinegen {

// Runs argv[0] (searched on PATH when it has no '/') with argv, its standard
// output and error appended to `output` (default: discarded), in `directory`
// when given. Returns its exit code; -1 when it could not be started or did
// not exit normally (a signal).
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& output = "/dev/null",
                const std::filesystem::path& directory = {});

}  // namespace kinegen
