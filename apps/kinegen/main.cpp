// kinegen: the command line. This executable holds the kinematics commands
// (robots, fk, jacobian, check, model, ik, urdf, dh) and loads none of Ceres,
// OpenCV or GiNaC; every other command runs in a helper executable beside it
// (kinegen-calibration, kinegen-vision, kinegen-generate: the same directory
// in the build tree, ../libexec/kinegen/ when installed), which it replaces
// itself with. docs/benchmarks.md measures the start-up this saves.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "helper_commands.hpp"

using kinegen::cli::HelperCommand;
using kinegen::cli::kHelperCommands;

namespace {

// The helper's executable (helper_executable), empty with the reason printed when there is none.
std::string helper_path(const HelperCommand& helper) {
  const std::string path = kinegen::cli::helper_executable(helper.executable);
  if (path.empty()) {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    std::cerr << "error: '" << helper.command << "' needs " << helper.executable << ", which is not installed beside "
              << self.parent_path().string() << " (nor in ../libexec/kinegen)\n";
  }
  return path;
}

// Replaces this process with the helper; returns only when it cannot.
int run_helper(const HelperCommand& helper, char** argv) {
  const std::string path = helper_path(helper);
  if (path.empty()) return 1;
  ::execv(path.c_str(), argv);
  std::cerr << "error: cannot run " << path << ": " << std::strerror(errno) << "\n";
  return 1;
}

// `calibrate --help` and `plan-poses --help`: the options of both helpers that
// run the command (measurements and fixed points; the arm's own cameras), one after the other.
int print_both_helps(char** argv) {
  int status = 0;
  for (const char* executable : {"kinegen-calibration", "kinegen-vision"}) {
    const std::string path = helper_path({argv[1], executable, ""});
    if (path.empty()) return 1;
    if (std::strcmp(executable, "kinegen-vision") == 0) {
      std::cout << "\nWith " << (std::strcmp(argv[1], "calibrate") == 0 ? "--images" : "--cameras")
                << " (the arm's own cameras), these options:\n"
                << std::flush;
    }
    pid_t pid = 0;
    if (::posix_spawn(&pid, path.c_str(), nullptr, nullptr, argv, environ) != 0 || ::waitpid(pid, &status, 0) < 0) return 1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return 1;
  }
  return 0;
}

// `calibrate --images ...` and `plan-poses --cameras ...` (the arm's own
// cameras) need OpenCV: kinegen-vision.
bool with_option(int argc, char** argv, const char* command, const char* option) {
  if (argc < 2 || std::strcmp(argv[1], command) != 0) return false;
  const std::size_t n = std::strlen(option);
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], option) == 0 || (std::strncmp(argv[i], option, n) == 0 && argv[i][n] == '=')) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (with_option(argc, argv, "calibrate", "--images") || with_option(argc, argv, "plan-poses", "--cameras")) {
    return run_helper({argv[1], "kinegen-vision", ""}, argv);
  }
  for (const char* command : {"calibrate", "plan-poses"}) {
    if (with_option(argc, argv, command, "--help") || with_option(argc, argv, command, "-h")) return print_both_helps(argv);
  }
  if (argc > 1) {
    for (const HelperCommand& h : kHelperCommands) {
      if (std::strcmp(argv[1], h.command) == 0) return run_helper(h, argv);
    }
  }
  std::vector<std::pair<std::string, std::string>> listed;
  for (const HelperCommand& h : kHelperCommands) listed.emplace_back(h.command, h.description);
  return kinegen::cli::cli_main(argc, argv, {kinegen::cli::add_kinematics_commands, kinegen::cli::add_export_commands}, listed);
}
