// The commands that run in a helper executable beside `kinegen` (main.cpp):
// which helper, and the one-line description that both `kinegen --help` and the
// helper's own subcommand show (written once, here).
#pragma once

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace kinegen::cli {

struct HelperCommand {
  const char* command;
  const char* executable;
  const char* description;
};

inline constexpr HelperCommand kHelperCommands[] = {
    {"simulate", "kinegen-calibration", "Simulate a measurement campaign on an arm with hidden errors"},
    {"calibrate", "kinegen-calibration",
     "Identify the error parameters from measurements, fixed points or (--images) the arm's own cameras"},
    {"validate", "kinegen-calibration", "Nominal vs calibrated position error on held-out measurements"},
    {"plan-poses", "kinegen-calibration", "Choose calibration poses that maximize observability"},
    {"demo", "kinegen-vision", "The main job: the TA-40 calibrated vision pipeline on the simulated site, with a report"},
    {"calibrate-cameras", "kinegen-vision", "Stereo camera calibration from chessboard image pairs"},
    {"match", "kinegen-vision", "SIFT + Hough + RANSAC correspondence between two images"},
    {"locate", "kinegen-vision", "3D points of a stereo pair in the robot's base frame, with uncertainty"},
    {"reach", "kinegen-vision", "The operator's step: joint angles that put the tool on a picked image point"},
    {"hand-eye", "kinegen-vision", "The camera mount (the left camera in the tool frame) from board images at several arm poses"},
    {"generate", "kinegen-generate",
     "Generate kinematics code from a robot file (C++ with Eigen, C99, one standalone C++ header)"},
    {"view", "kinegen-generate", "An interactive 3D page of the robot (DIR/index.html, works offline)"},
};

// The path of a helper executable: beside this one (the build tree) or in
// ../libexec/kinegen (installed); "" when it is in neither.
inline std::string helper_executable(const char* executable) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  for (const fs::path& candidate :
       {self.parent_path() / executable, self.parent_path() / ".." / "libexec" / "kinegen" / executable}) {
    if (!ec && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

// The description of a helper command (throws std::logic_error for a name not in the table).
inline const char* helper_description(const char* command) {
  for (const HelperCommand& h : kHelperCommands) {
    if (std::strcmp(h.command, command) == 0) return h.description;
  }
  throw std::logic_error(std::string("no helper command named ") + command);
}

}  // namespace kinegen::cli
