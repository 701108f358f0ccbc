// kinegen: the command line. This executable holds the kinematics commands
// (robots, fk, jacobian, check, model, ik, urdf, dh) and loads none of Ceres,
// OpenCV or GiNaC; every other command runs in a helper executable beside it
// (kinegen-calibration, kinegen-vision, kinegen-generate: the same directory
// in the build tree, ../libexec/kinegen/ when installed), which it replaces
// itself with. docs/benchmarks.md measures the start-up this saves.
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

// Replaces this process with the helper; returns only when it cannot.
int run_helper(const HelperCommand& helper, char** argv) {
  const std::string path = kinegen::cli::helper_executable(helper.executable);
  if (path.empty()) {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    std::cerr << "error: '" << helper.command << "' needs " << helper.executable << ", which is not installed beside "
              << self.parent_path().string() << " (nor in ../libexec/kinegen)\n";
    return 1;
  }
  ::execv(path.c_str(), argv);
  std::cerr << "error: cannot run " << path << ": " << std::strerror(errno) << "\n";
  return 1;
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
  if (argc > 1) {
    for (const HelperCommand& h : kHelperCommands) {
      if (std::strcmp(argv[1], h.command) == 0) return run_helper(h, argv);
    }
  }
  std::vector<std::pair<std::string, std::string>> listed;
  for (const HelperCommand& h : kHelperCommands) listed.emplace_back(h.command, h.description);
  return kinegen::cli::cli_main(argc, argv, {kinegen::cli::add_kinematics_commands, kinegen::cli::add_export_commands}, listed);
}
