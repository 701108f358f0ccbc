// `kinegen check FILE` for any robot file: the generated code of a file that
// is not compiled into kinegen, built the way a user's project builds it
// (find_package(kinegen) + kinegen_add_robot, the system compiler), checked
// by the same check_against_reference as the compiled-in robots.
#include "kinegen/check/robot_file_check.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/internal/interrupt_cleanup.hpp"
#include "kinegen/core/internal/run_program.hpp"
#include "kinegen/registry/compiled_robot.hpp"
#include "kinegen/registry/internal/toolchain.hpp"

namespace kinegen {

namespace {

namespace fs = std::filesystem;

constexpr const char* kProject = R"(cmake_minimum_required(VERSION 3.22)
project(kinegen_check LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(kinegen REQUIRED COMPONENTS kinematics io ik)
if(KINEGEN_LOOP)
  kinegen_add_robot(checked "${KINEGEN_ROBOT_FILE}" LOOP "${KINEGEN_BASE}" "${KINEGEN_TIP}")
elseif(KINEGEN_BASE OR KINEGEN_TIP)
  kinegen_add_robot(checked "${KINEGEN_ROBOT_FILE}" BASE "${KINEGEN_BASE}" TIP "${KINEGEN_TIP}")
else()
  kinegen_add_robot(checked "${KINEGEN_ROBOT_FILE}")
endif()
add_executable(checker checker.cpp)
target_link_libraries(checker PRIVATE checked kinegen::kinematics kinegen::io kinegen::ik)
target_compile_definitions(checker PRIVATE "KINEGEN_ROBOT_HEADER=<$<TARGET_PROPERTY:checked,KINEGEN_ROBOT_HEADER>>"
                                           "KINEGEN_ROBOT_STRUCT=$<TARGET_PROPERTY:checked,KINEGEN_ROBOT_STRUCT>")
)";

constexpr const char* kChecker = R"(#include <cstdio>
#include <cstdlib>
#include <string>
#include KINEGEN_ROBOT_HEADER
#include "kinegen/io/robot_file.hpp"
#include "kinegen/ik/check_ik.hpp"
#include "kinegen/kinematics/check.hpp"
#include "kinegen/kinematics/generated_robot.hpp"

int main(int argc, char** argv) {
  const std::string file = argv[1], base = argv[4], tip = argv[5];
  const kinegen::ChainModel model = kinegen::load_chain(file, base, tip, std::string(argv[6]) == "loop");
  const kinegen::GeneratedRobot<kinegen::generated::KINEGEN_ROBOT_STRUCT> robot(model);
  auto r = kinegen::check_against_reference(robot, std::atoi(argv[2]), std::strtoull(argv[3], nullptr, 10));
  r.functions.push_back(kinegen::check_ik(robot, std::atoi(argv[2]), std::strtoull(argv[3], nullptr, 10)));
  r.pass = r.pass && r.functions.back().pass;
  std::fputs(kinegen::check_report_json(r).c_str(), stdout);
  return 0;
}
)";

}  // namespace

CheckReport check_robot_file(const std::string& robot_file, const std::string& base, const std::string& tip, bool loop,
                             int samples, std::uint64_t seed, const std::string& package) {
  const Toolchain tools = find_toolchain();
  if (!tools.missing().empty()) {
    throw std::invalid_argument(
        fmt::format("kinegen check {}: the file is not compiled into kinegen, so its generated code must "
                    "be built here, which needs cmake and a C++ compiler (set CXX or install g++); not "
                    "found: {}",
                    robot_file, tools.missing()));
  }
  const RemovedOnSignal interrupted(RemovedOnSignal::Create::Directory,
                                    (fs::temp_directory_path() / "kinegen-check-XXXXXX").string());
  if (!interrupted.created()) throw std::runtime_error("cannot create a temporary directory");
  const fs::path dir(interrupted.path());
  write_file_atomically((dir / "CMakeLists.txt").string(), kProject);
  write_file_atomically((dir / "checker.cpp").string(), kChecker);
  const std::string file = cmake_safe_path(fs::absolute(robot_file).string(), dir);
  std::cerr << "kinegen check: generating and compiling " << file << (loop ? " (loop " + base + ":" + tip + ")" : "") << " with "
            << tools.cxx << " ...\n";
  try {
    build_cmake_project(tools, dir, package,
                        {"KINEGEN_ROBOT_FILE=" + file, "KINEGEN_BASE=" + base, "KINEGEN_TIP=" + tip,
                         std::string("KINEGEN_LOOP=") + (loop ? "ON" : "OFF")},
                        "kinegen check " + robot_file);
  } catch (const std::runtime_error&) {
    fs::remove_all(dir);
    throw;
  }
  const fs::path out = dir / "report.json";
  const int code = run_program({(dir / "build" / "checker").string(), file, std::to_string(samples), std::to_string(seed), base,
                                tip, loop ? "loop" : "chain"},
                               out);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  fs::remove_all(dir);
  if (code != 0) throw std::runtime_error("kinegen check " + robot_file + ": the checker failed: " + text);
  return check_report_from_json(text);
}

}  // namespace kinegen
