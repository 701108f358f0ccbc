#include "kinegen/registry/compiled_robot.hpp"
#include "kinegen/registry/internal/toolchain.hpp"

#include <dlfcn.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/internal/interrupt_cleanup.hpp"
#include "kinegen/core/internal/run_program.hpp"
#include "kinegen/io/robot_file.hpp"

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

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The end of a build log, for the message of a failed build.
std::string tail(const fs::path& log) {
  const std::string text = file_text(log);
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

// The user's own cache (never a shared directory such as /tmp: its modules are loaded into the process).
fs::path default_cache() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return fs::path(xdg) / "kinegen" / "robots";
  const char* home = std::getenv("HOME");
  if (home && *home) return fs::path(home) / ".cache" / "kinegen" / "robots";
  throw CompileError(
      "compiled robots are kept in $XDG_CACHE_HOME/kinegen or ~/.cache/kinegen, and neither "
      "XDG_CACHE_HOME nor HOME is set");
}

// A module is loaded only when its bytes hash to what was recorded beside it when it was built
// (a truncated or foreign file would crash the process inside dlopen).
bool intact(const fs::path& module) {
  std::error_code ec;
  if (!fs::is_regular_file(module, ec)) return false;
  return file_text(fs::path(module.string() + ".hash")) == content_hash(file_text(module));
}

// Builds the module into `target` (through a temporary directory beside it, renamed in at the end).
void build_module(const Toolchain& tools, const std::string& file, const std::string& base, const std::string& tip,
                  const std::string& package, const fs::path& target) {
  std::error_code made;
  fs::create_directories(target.parent_path(), made);  // the module cache's own tree (not a user's output)
  if (made) throw CompileError(target.parent_path().string() + ": cannot create the module cache: " + made.message());
  const RemovedOnSignal interrupted(RemovedOnSignal::Create::Directory, (target.parent_path() / ".build-XXXXXX").string());
  if (!interrupted.created()) throw CompileError(target.parent_path().string() + ": cannot create a build directory");
  const fs::path dir(interrupted.path());
  std::ofstream(dir / "CMakeLists.txt") << kModuleProject;
  std::ofstream(dir / "robot.cpp") << kModuleSource;
  try {
    build_cmake_project(tools, dir, package,
                        {"KINEGEN_ROBOT_FILE=" + cmake_safe_path(file, dir), "KINEGEN_BASE=" + base, "KINEGEN_TIP=" + tip},
                        "compiling " + file);
  } catch (const std::runtime_error& e) {
    fs::remove_all(dir);
    throw CompileError(e.what());
  }
  try {
    write_file_atomically(target.string() + ".hash", content_hash(file_text(dir / "build" / "robot.so")));
  } catch (const std::exception& e) {
    fs::remove_all(dir);
    throw CompileError(e.what());
  }
  std::error_code ec;
  fs::rename(dir / "build" / "robot.so", target, ec);
  fs::remove_all(dir);
  if (ec) throw CompileError(target.string() + ": cannot write the compiled module: " + ec.message());
}

}  // namespace

std::string cmake_safe_path(const std::string& file, const fs::path& dir) {
  if (file.find(';') == std::string::npos) return file;
  std::string name = fs::path(file).filename().string();
  for (char& c : name) c = c == ';' ? '_' : c;
  const fs::path copy = dir / name;
  std::error_code ec;
  fs::copy_file(file, copy, fs::copy_options::overwrite_existing, ec);
  if (ec) throw CompileError(file + ": cannot copy it to " + copy.string() + ": " + ec.message());
  return copy.string();
}

std::string Toolchain::missing() const {
  if (cmake.empty() && cxx.empty()) return "cmake and a C++ compiler (set CXX or install g++)";
  if (cmake.empty()) return "cmake";
  if (cxx.empty()) return "a C++ compiler (set CXX or install g++)";
  return "";
}

namespace {
// The variable's program (one that is not there is missing, not replaced by another), else the first of `names`.
std::string find_compiler(const char* variable, std::initializer_list<const char*> names) {
  const char* chosen = std::getenv(variable);
  if (chosen && *chosen) return find_in_path(chosen);
  for (const char* name : names) {
    if (const std::string found = find_in_path(name); !found.empty()) return found;
  }
  return "";
}
}  // namespace

Toolchain find_toolchain() {
  Toolchain t;
  t.cmake = find_in_path("cmake");
  t.cxx = find_compiler("CXX", {"c++", "g++", "clang++"});
  return t;
}

std::string find_c_compiler() { return find_compiler("CC", {"cc", "gcc", "clang"}); }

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
  std::vector<std::string> configure = {tools.cmake,
                                        "-S",
                                        dir.string(),
                                        "-B",
                                        (dir / "build").string(),
                                        "-DCMAKE_BUILD_TYPE=Release",
                                        "-DCMAKE_CXX_COMPILER=" + tools.cxx,
                                        "-Dkinegen_DIR=" + package};
  for (const std::string& d : definitions) configure.push_back("-D" + d);
  const fs::path log = dir / "log.txt";
  if (run_program(configure, log) != 0 || run_program({tools.cmake, "--build", (dir / "build").string()}, log) != 0) {
    throw std::runtime_error(what + ": building the generated code failed:\n" + tail(log));
  }
}

std::shared_ptr<const Robot> compile_robot(const std::string& path, const std::string& base, const std::string& tip,
                                           const CompileOptions& options) {
  const ChainModel model = load_chain(path, base, tip);  // the file's own errors first, with their lines
  const Toolchain tools = find_toolchain();
  if (!tools.missing().empty() || options.package_dir.empty()) {
    throw CompileError("compiling " + path + " needs " +
                       (tools.missing().empty() ? "" : tools.missing() + (options.package_dir.empty() ? " and " : "")) +
                       (options.package_dir.empty() ? "kinegen's CMake package (Debian: libkinegen-dev)" : "") +
                       ", which this machine does not have; without compiling, kinegen.Robot(file) uses the numeric backend");
  }
  const std::string file = fs::absolute(path).string();
  const std::string key = content_hash(model.source_text + "\n" + base + "\n" + tip + "\n" + KINEGEN_VERSION + "\n" + tools.cxx +
                                       "\n" + options.package_dir);
  const fs::path target = (options.cache_dir.empty() ? default_cache() : fs::path(options.cache_dir)) / (key + ".so");
  if (!intact(target)) build_module(tools, file, base, tip, options.package_dir, target);
  void* module = ::dlopen(target.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: its code runs every call
  if (!module) throw CompileError(target.string() + ": cannot load the compiled module: " + ::dlerror());
  const auto factory = reinterpret_cast<Factory>(::dlsym(module, "kinegen_compiled_robot"));
  if (!factory) throw CompileError(target.string() + ": not a kinegen compiled robot (no kinegen_compiled_robot)");
  char error[1024] = "";
  std::unique_ptr<Robot> robot(factory(file.c_str(), base.c_str(), tip.c_str(), error, sizeof error));
  if (!robot) throw CompileError(path + ": " + error);
  return std::shared_ptr<const Robot>(std::move(robot));
}

}  // namespace kinegen
