// The toolchain compile_robot builds with, which `kinegen check FILE` builds its
// checker with too: finding cmake and the compilers, building a CMake project
// against kinegen's package. Build tooling, internal to kinegen (not installed).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kinegen {

// cmake and a C++ compiler (CXX, else c++, g++, clang++) found on PATH; empty for a missing one.
struct Toolchain {
  std::string cmake, cxx;
  std::string missing() const;  // "" or "cmake", "a C++ compiler (set CXX or install g++)", "cmake and ..."
};
Toolchain find_toolchain();
// A C compiler: CC, else cc, gcc or clang on PATH; "" when there is none.
std::string find_c_compiler();

// Configures and builds the CMake project of `dir` (its CMakeLists.txt) in
// dir/build, Release, with the toolchain, kinegen_DIR = `package` and the
// `definitions` (NAME=VALUE each, no shell); the tools' output goes to
// dir/log.txt. Throws std::runtime_error naming `what`, with the log's end.
void build_cmake_project(const Toolchain& tools, const std::filesystem::path& dir, const std::string& package,
                         const std::vector<std::string>& definitions, const std::string& what);

// The robot file as a CMake project may name it: `file` itself, or, when its
// path holds a ';' (which CMake splits lists at, even quoted), a copy in `dir`
// under its name with ';' replaced by '_'.
std::string cmake_safe_path(const std::string& file, const std::filesystem::path& dir);

}  // namespace kinegen
