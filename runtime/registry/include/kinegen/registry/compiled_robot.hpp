// A robot file that is not compiled into kinegen, at generated speed: its code
// generated and built with the system compiler against kinegen's CMake package,
// as a user's project builds it (find_package(kinegen) + kinegen_add_robot),
// into a shared module that is loaded and kept in a cache by content.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

// kinegen's CMake package (the directory of kinegenConfig.cmake): under
// `prefix`/lib/<arch>/cmake/kinegen or `prefix`/lib/cmake/kinegen (an installed
// kinegen), else this build tree's; "" when there is none (no libkinegen-dev).
std::string find_package_dir(const std::filesystem::path& prefix);

// Thrown when a compiled robot cannot be had here: the tools or the package are
// missing (the message names them and the Debian packages), or the build failed.
struct CompileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CompileOptions {
  std::string package_dir;  // kinegen's CMake package (find_package_dir); required
  std::string cache_dir;    // default: $XDG_CACHE_HOME/kinegen/robots, else ~/.cache/kinegen/robots
};

// The robot of `file` (URDF: along base and tip) from its generated code,
// compiled once: the module is kept in the cache under a hash of the file's
// content, the chain, kinegen's version and the compiler, so the next call
// with the same file loads it in milliseconds; a module whose bytes no longer
// hash to what was recorded beside it (<hash>.so.hash) is rebuilt, never loaded.
// A calibrated file's joint terms are in its generated code (codegen/joint_terms.hpp).
// A cache without XDG_CACHE_HOME or HOME is refused. Modules stay loaded for the process's life.
std::shared_ptr<const Robot> compile_robot(const std::string& file, const std::string& base, const std::string& tip,
                                           const CompileOptions& options);

}  // namespace kinegen
