// `kinegen check FILE` for any robot file: the generated code of a file that
// is not compiled into kinegen, built the way a user's project builds it
// (find_package(kinegen) + kinegen_add_robot, the system compiler), checked
// by the same check_against_reference as the compiled-in robots.
#include <fmt/format.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "kinegen/core/interrupt_cleanup.hpp"
#include "kinegen/core/run_program.hpp"
#include "kinegen/registry/compiled_robot.hpp"

namespace kinegen::cli {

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
  std::printf("{\"robot\": \"%s\", \"samples\": %d, \"seed\": %llu, \"reach\": %.17g, \"tolerance\": %.17g, \"pass\": %s, \"functions\": [",
              r.robot.c_str(), r.samples, static_cast<unsigned long long>(r.seed), r.reach, r.tolerance, r.pass ? "true" : "false");
  for (std::size_t i = 0; i < r.functions.size(); ++i) {
    const auto& f = r.functions[i];
    std::string note;
    for (char c : f.note) note += c == '"' || c == '\\' ? '\'' : c;
    std::printf("%s{\"function\": \"%s\", \"max_abs_length\": %.17g, \"max_rel_length\": %.17g, \"max_abs_unitless\": %.17g, "
                "\"mismatches\": %d, \"missed\": %d, \"exact_mismatches\": %d, \"exact_solved\": %d, \"note\": \"%s\", "
                "\"pass\": %s}",
                i ? ", " : "", f.function.c_str(), f.max_abs_length, f.max_rel_length, f.max_abs_unitless, f.mismatches,
                f.missed, f.exact_mismatches, f.exact_solved, note.c_str(), f.pass ? "true" : "false");
  }
  std::printf("]}\n");
  return 0;
}
)";

// This kinegen's CMake package: installed beside the executable, or the build tree's.
std::string package_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const std::string dir = find_package_dir(exe.parent_path().parent_path());
  if (dir.empty()) {
    throw UsageError("kinegen check FILE: kinegen's CMake package (kinegenConfig.cmake) is not installed beside " + exe.string() +
                     " (Debian: libkinegen-dev)");
  }
  return dir;
}

CheckReport parse_report(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  CheckReport r;
  r.robot = j["robot"].get<std::string>();
  r.samples = j["samples"].get<int>();
  r.seed = j["seed"].get<std::uint64_t>();
  r.reach = j["reach"].get<double>();
  r.tolerance = j["tolerance"].get<double>();
  r.pass = j["pass"].get<bool>();
  for (const auto& f : j["functions"]) {
    FunctionAgreement a;
    a.function = f["function"].get<std::string>();
    a.max_abs_length = f["max_abs_length"].get<double>();
    a.max_rel_length = f["max_rel_length"].get<double>();
    a.max_abs_unitless = f["max_abs_unitless"].get<double>();
    a.mismatches = f["mismatches"].get<int>();
    a.missed = f["missed"].get<int>();
    a.exact_mismatches = f["exact_mismatches"].get<int>();
    a.exact_solved = f["exact_solved"].get<int>();
    a.note = f["note"].get<std::string>();
    a.pass = f["pass"].get<bool>();
    r.functions.push_back(a);
  }
  return r;
}

}  // namespace

CheckReport check_robot_file(const RobotArgument& robot, int samples, std::uint64_t seed) {
  const Toolchain tools = find_toolchain();
  if (!tools.missing().empty()) {
    throw UsageError(fmt::format("kinegen check {}: the file is not compiled into kinegen, so its generated code must be "
                                 "built here, which needs cmake and a C++ compiler (set CXX or install g++); not found: {}",
                                 robot.file, tools.missing()));
  }
  const std::string package = package_dir();
  const RemovedOnSignal interrupted(RemovedOnSignal::Create::Directory,
                                    (fs::temp_directory_path() / "kinegen-check-XXXXXX").string());
  if (!interrupted.created()) throw std::runtime_error("cannot create a temporary directory");
  const fs::path dir(interrupted.path());
  std::ofstream(dir / "CMakeLists.txt") << kProject;
  std::ofstream(dir / "checker.cpp") << kChecker;
  const std::string file = cmake_safe_path(fs::absolute(robot.file).string(), dir);
  // --loop A:B: the loop's links as the chain's ends (kinegen_add_robot's LOOP A B).
  const bool loop = !robot.loop.empty();
  const auto [base, tip] = loop ? loop_links(robot) : std::pair{robot.base, robot.tip};
  std::cerr << "kinegen check: generating and compiling " << file << (loop ? " (loop " + robot.loop + ")" : "") << " with "
            << tools.cxx << " ...\n";
  try {
    build_cmake_project(tools, dir, package, {"KINEGEN_ROBOT_FILE=" + file, "KINEGEN_BASE=" + base, "KINEGEN_TIP=" + tip,
                                              std::string("KINEGEN_LOOP=") + (loop ? "ON" : "OFF")},
                        "kinegen check " + robot.file);
  } catch (const std::runtime_error&) {
    fs::remove_all(dir);
    throw;
  }
  const fs::path out = dir / "report.json";
  const int code = run_program({(dir / "build" / "checker").string(), file, std::to_string(samples), std::to_string(seed),
                                base, tip, loop ? "loop" : "chain"},
                               out);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  fs::remove_all(dir);
  if (code != 0) throw std::runtime_error("kinegen check " + robot.file + ": the checker failed: " + text);
  return parse_report(text);
}

}  // namespace kinegen::cli
