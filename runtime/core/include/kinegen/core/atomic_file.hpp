// Output that never leaves a half-written or clobbered file: the text goes to a
// temporary file in the target's directory, which is renamed over the target
// only once it is complete. A failure leaves an existing target untouched and
// no temporary behind.
#pragma once

#include <string>
#include <vector>

namespace kinegen {

// Throws OutputError (file_error.hpp) naming the path and the cause: a missing
// or unwritable directory, a target that exists but is not a regular file, a
// failed write.
void write_file_atomically(const std::string& path, const std::string& text);

// Checks up front that each path can be written (for commands that write
// several files: refuse before anything is written). Throws OutputError.
void check_writable(const std::vector<std::string>& paths);

// Creates the directory `dir` (and its parents) for outputs. Throws OutputError
// naming it when a file of that name (or of a parent's name) is in the way or
// the directory cannot be created.
void make_output_directory(const std::string& dir);

}  // namespace kinegen
