// The main job (seed section 4.9): a simulated TA-40 with hidden kinematic and
// camera-mount errors at a subsea work site. Joint calibration, camera and
// hand-eye calibration, stereo correspondence and triangulation into the base
// frame, multi-view refinement, an operator's image point turned into an IK
// target on the calibrated arm, and execution on the true arm, with the
// nominal (uncalibrated, stereo-only) pipeline side by side.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace kinegen::demo {

struct DemoOptions {
  std::string robot = "ta40";
  std::string out_dir = "out/demo";
  std::uint64_t seed = 1;
  std::optional<Eigen::Vector2d> pixel;  // operator's pick in the left image; default: valve V-102's hub
  // How the joints are calibrated: "cameras" (the arm's own stereo rig and a
  // board on the site, the default) or "tracker" (a simulated laser tracker).
  std::string joint_calibration = "cameras";
  // Size of the run (the test suite uses a smaller one).
  int calibration_poses = 40;  // tracker poses, or camera poses (each a stereo pair)
  int board_views = 10;        // per camera, for camera calibration
  int hand_eye_views = 10;
  int extra_poses = 4;  // multi-view refinement
  int supersampling = 3;
  int image_width = 960;
};

// The smaller run of `kinegen demo --quick` and the test suite: fewer poses and views (the camera
// intrinsics carry into the arm's calibration), 2x2 anti-aliasing.
void use_quick_size(DemoOptions& options);

// The names of every file a run may write into out_dir (the pictures, the plots with their data and scripts,
// the calibrated files and the reports): checked before the first stage, so that a target that cannot take its
// file is refused at once, not after the run.
const std::vector<std::string>& output_files();

// Runs every stage, writes report.json, report.html and the pictures into
// out_dir, prints one progress line per stage through `progress`, and returns
// the report. Throws std::invalid_argument for a robot or pixel the scene
// cannot use, std::runtime_error when a stage cannot go on (the message says
// which and why).
nlohmann::ordered_json run_demo(const DemoOptions& options, const std::function<void(const std::string&)>& progress);

}  // namespace kinegen::demo
