// kinegen calibrate ROBOT.urdf --loop A:B --images ... (loop_camera_command.cpp;
// docs/trees.md, "Pixels"): a tree's loop from its own camera's images of a
// board, the camera on link A, the board on link B.
#pragma once

#include <string>
#include <vector>

#include "cli.hpp"

namespace kinegen::cli {

struct LoopCameraOptions {
  RobotArgument robot;
  std::string images, right_images, poses, cameras, cameras_out, board, out;
  double square = 0;
  std::vector<std::string> joints;  // --joint NAME=VALUE: a joint of the loop the postures file has no column for
  bool json = false;
};

int calibrate_loop_from_images(const LoopCameraOptions& o);

}  // namespace kinegen::cli
