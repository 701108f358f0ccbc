#include "kinegen/registry/compiled_robot.hpp"

#include <dlfcn.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/run_program.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace kinegen {

namespace {

namespace fs = std::filesystem;

std::string find_in_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  const std::string rest = path ? path : "";
  for (std::size_t start = 0; start <= rest.size();) {
    const std::size_t end = std::min(rest.find(':', start), rest.size());
    const fs::path candidate = fs::path(rest.substr(start, end - start)) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

std::string tail(const fs::path& log) {
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  return text.size() > 2000 ? "..." + text.substr(text.size() - 2000) : text;
}

constexpr const char* kModuleProject = R"(cmake_minimum_required(VERSION 3.22)
project(kinegen_compiled_robot LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(kinegen REQUIRED COMPONENTS kinematics io)
if(KINEGEN_BASE OR KINEGEN_TIP)
  kinegen_add_robot(compiled "${KINEGEN_ROBOT_FILE}" BASE "${KINEGEN_BASE}" TIP "${KINEGEN_TIP}")
else()
  kinegen_add_robot(compiled "${KINEGEN_ROBOT_FILE}")
endif()
add_library(robot MODULE robot.cpp)
target_link_libraries(robot PRIVATE compiled kinegen::kinematics kinegen::io)
set_target_properties(robot PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(robot PRIVATE "KINEGEN_ROBOT_HEADER=<$<TARGET_PROPERTY:compiled,KINEGEN_ROBOT_HEADER>>"
                                         "KINEGEN_ROBOT_STRUCT=$<TARGET_PROPERTY:compiled,KINEGEN_ROBOT_STRUCT>")
)";

// The module's one entry point: the robot of the file, or nothing with the reason in `error`.
constexpr const char* kModuleSource = R"(#include <cstdio>
#include KINEGEN_ROBOT_HEADER
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/generated_robot.hpp"

extern "C" __attribute__((visibility("default"))) kinegen::Robot* kinegen_compiled_robot(const char* file, const char* base,
                                                                                       const char* tip, char* error,
                                                                                       unsigned long size) {
  try {
    return new kinegen::GeneratedRobot<kinegen::generated::KINEGEN_ROBOT_STRUCT>(kinegen::load_chain(file, base, tip));
  } catch (const std::exception& e) {
    std::snprintf(error, size, "%s", e.what());
    return nullptr;
  }
}
)";

using Factory = Robot* (*)(const char*, const char*, const char*, char*, unsigned long);

fs::path default_cache() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return fs::path(xdg) / "kinegen" / "robots";
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : fs::temp_directory_path().c_str()) / ".cache" / "kinegen" / "robots";
}

// Builds the module into `target` (through a temporary directory beside it, renamed in at the end).
void build_module(const Toolchain& tools, const std::string& file, const std::string& base, const std::string& tip,
                  const std::string& package, const fs::path& target) {
  make_output_directory(target.parent_path().string());
  std::string pattern = (target.parent_path() / ".build-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw CompileError(target.parent_path().string() + ": cannot create a build directory");
  const fs::path dir(pattern);
  std::ofstream(dir / "CMakeLists.txt") << kModuleProject;
  std::ofstream(dir / "robot.cpp") << kModuleSource;
  try {
    build_cmake_project(tools, dir, package, {"KINEGEN_ROBOT_FILE=" + file, "KINEGEN_BASE=" + base, "KINEGEN_TIP=" + tip},
                        "compiling " + file);
  } catch (const std::runtime_error& e) {
    fs::remove_all(dir);
    throw CompileError(e.what());
  }
  std::error_code ec;
  fs::rename(dir / "build" / "robot.so", target, ec);
  fs::remove_all(dir);
  if (ec) throw CompileError(target.string() + ": cannot write the compiled module: " + ec.message());
}

}  // namespace

std::string Toolchain::missing() const {
  if (cmake.empty() && cxx.empty()) return "cmake and a C++ compiler (set CXX or install g++)";
  if (cmake.empty()) return "cmake";
  if (cxx.empty()) return "a C++ compiler (set CXX or install g++)";
  return "";
}

Toolchain find_toolchain() {
  Toolchain t;
  t.cmake = find_in_path("cmake");
  const char* cxx = std::getenv("CXX");
  if (cxx && *cxx) t.cxx = find_in_path(cxx);
  for (const char* name : {"c++", "g++", "clang++"}) {
    if (t.cxx.empty()) t.cxx = find_in_path(name);
  }
  return t;
}

std::string find_package_dir(const fs::path& prefix) {
  for (const fs::path& dir : {prefix / "lib" / KINEGEN_LIBRARY_ARCHITECTURE / "cmake" / "kinegen",
                              prefix / "lib" / "cmake" / "kinegen", fs::path(KINEGEN_BUILD_PACKAGE_DIR)}) {
    if (fs::exists(dir / "kinegenConfig.cmake")) return dir.string();
  }
  return "";
}

void build_cmake_project(const Toolchain& tools, const fs::path& dir, const std::string& package,
                         const std::vector<std::string>& definitions, const std::string& what) {
  // Argument vectors, no shell: a file's path may hold any character.
  std::vector<std::string> configure = {tools.cmake, "-S", dir.string(), "-B", (dir / "build").string(),
                                        "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_CXX_COMPILER=" + tools.cxx,
                                        "-Dkinegen_DIR=" + package};
  for (const std::string& d : definitions) configure.push_back("-D" + d);
  const fs::path log = dir / "log.txt";
  if (run_program(configure, log) != 0 || run_program({tools.cmake, "--build", (dir / "build").string()}, log) != 0) {
    throw std::runtime_error(what + ": building the generated code failed:\n" + tail(log));
  }
}

std::shared_ptr<const Robot> compile_robot(const std::string& file_text, const std::string& base, const std::string& tip,
                                           const CompileOptions& options) {
  const ChainModel model = load_chain(file_text, base, tip);  // the file's own errors first, with their lines
  const Toolchain tools = find_toolchain();
  if (!tools.missing().empty() || options.package_dir.empty()) {
    throw CompileError("compiling " + file_text + " needs " +
                       (tools.missing().empty() ? "" : tools.missing() + (options.package_dir.empty() ? " and " : "")) +
                       (options.package_dir.empty() ? "kinegen's CMake package (Debian: libkinegen-dev)" : "") +
                       ", which this machine does not have; without compiling, kinegen.Robot(file) uses the numeric backend");
  }
  const std::string file = fs::absolute(file_text).string();
  const std::string key = content_hash(model.source_text + "\n" + base + "\n" + tip + "\n" + KINEGEN_VERSION + "\n" + tools.cxx +
                                       "\n" + options.package_dir);
  const fs::path target = (options.cache_dir.empty() ? default_cache() : fs::path(options.cache_dir)) / (key + ".so");
  if (!fs::exists(target)) build_module(tools, file, base, tip, options.package_dir, target);
  void* module = ::dlopen(target.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: its code runs every call
  if (!module) throw CompileError(target.string() + ": cannot load the compiled module: " + ::dlerror());
  const auto factory = reinterpret_cast<Factory>(::dlsym(module, "kinegen_compiled_robot"));
  if (!factory) throw CompileError(target.string() + ": not a kinegen compiled robot (no kinegen_compiled_robot)");
  char error[1024] = "";
  std::unique_ptr<Robot> robot(factory(file.c_str(), base.c_str(), tip.c_str(), error, sizeof error));
  if (!robot) throw CompileError(file_text + ": " + error);
  return std::shared_ptr<const Robot>(with_joint_terms(std::move(robot), model.joint_terms));
}

}  // namespace kinegen
