// The vision commands' inputs: board shapes and images, checked against the
// limits (docs/limits.md) with a message naming the option or file.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "cli.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/camera_calibration.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/vision/image_file.hpp"

namespace kinegen::cli {

// Binds a vision subcommand: vision errors (an unreadable image, too few
// features) are bad input, exit 2.
template <class Options>
void on_vision_run(CLI::App* sub, Command& command, const std::shared_ptr<Options>& options, int (*run)(const Options&)) {
  sub->callback([&command, options, run] {
    command = [options, run] {
      try {
        return run(*options);
      } catch (const vision::VisionError& e) {
        throw UsageError(e.what());
      }
    };
  });
}

// calibrate --images (arm_camera_command.cpp): the arm from its own cameras.
void add_arm_camera_calibration(CLI::App& app, Command& command);

// The left and right (when `right_images` is given) image files in sorted
// order, one per each of `count` poses (read from `poses`); UsageError otherwise.
void match_images(const std::string& images, const std::string& right_images, const std::string& poses, std::size_t count,
                  std::vector<std::string>& left, std::vector<std::string>& right);
using pipelines::board_poses;  // pipelines/arm_cameras.hpp
// The left images (one per pose) in which the --board `board` was not found; UsageError when it is in none.
std::vector<std::string> boards_missing(const std::vector<pipelines::ArmCameraPose>& poses,
                                        const std::vector<std::string>& images, const std::string& board);

// --board COLSxROWS (inner corners) and --square (length unit); UsageError otherwise.
vision::Board parse_board(const std::string& board_text, double square);

using vision::read_image;  // vision/image_file.hpp

// A camera file read for `model`: its baseline and A_C in the robot's length
// unit (vision::in_length_unit), whatever unit the file states.
vision::StereoRig read_rig(const std::string& path, const ChainModel& model);
// `rig` (read_rig's) with the camera mount `tool_from_left` written to `out`, in the unit the camera file
// `cameras` states (the file keeps its unit).
void write_camera_mount(vision::StereoRig rig, const Eigen::Isometry3d& tool_from_left, const std::string& cameras,
                        const std::string& out);

}  // namespace kinegen::cli
