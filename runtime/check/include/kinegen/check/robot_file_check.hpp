// `kinegen check FILE` for a robot file that is not compiled in: its generated
// code built the way a user's project builds it (find_package(kinegen) +
// kinegen_add_robot, the system compiler) into a checker program that runs the
// same check_against_reference and check_ik as the compiled-in robots.
#pragma once

#include <cstdint>
#include <string>

#include "kinegen/kinematics/check.hpp"

namespace kinegen {

// The checker's report for `file` (a URDF along `base` and `tip`, empty for a
// YAML file or the file's own chain; with `loop`, the loop from link `base`
// to link `tip` of a tree, kinegen_add_robot's LOOP A B), built against kinegen's CMake package
// `package_dir` (find_package_dir). std::invalid_argument when cmake or a C++
// compiler is missing; std::runtime_error when the build or the checker fails.
CheckReport check_robot_file(const std::string& file, const std::string& base, const std::string& tip, bool loop, int samples,
                             std::uint64_t seed, const std::string& package_dir);

}  // namespace kinegen
