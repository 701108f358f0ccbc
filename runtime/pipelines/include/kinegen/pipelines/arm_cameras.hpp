// Calibration of the arm from its own cameras' images (the CLI's
// `calibrate --images` and the demo): board corners found in every image, a
// hand-eye calibration on the nominal arm to start, then the arm's errors, the
// mount A_C and the board pose identified together from the pixels
// (calibration/camera_arm.hpp); the right camera of a stereo pair through the
// rig's calibrated right_from_left.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/camera_calibration.hpp"

namespace kinegen::pipelines {

// One arm pose: its joints and what each camera saw there (nullopt: no board found, or no image).
struct ArmCameraPose {
  Eigen::VectorXd q;
  std::optional<std::vector<Eigen::Vector2d>> left, right;
};

struct ArmCameraResult {
  CameraArmCalibration calibration;
  std::vector<std::size_t> board_missing;  // poses whose left image shows no board
  std::size_t views = 0;                   // camera views used (left and right)
};

// The rig's two cameras as projections of points in the left camera's frame
// (the right one through right_from_left), with their image sizes.
std::vector<ViewCamera> rig_cameras(const vision::StereoRig& rig);

// The views' problem for calibrate_with_cameras: the rig's cameras as
// projections from the left camera's frame, the board's corners as the target,
// starting values from hand-eye calibration on the nominal arm.
CameraViews camera_views(const Robot& robot, const vision::StereoRig& rig, const vision::Board& board,
                         const std::vector<ArmCameraPose>& poses, std::vector<std::size_t>* missing);

// Throws std::invalid_argument when fewer than `minimum_poses` poses show the board (it names the others).
ArmCameraResult calibrate_arm_from_cameras(const Robot& robot, const vision::StereoRig& rig, const vision::Board& board,
                                           const std::vector<ArmCameraPose>& poses, const std::vector<TargetTouch>& touches,
                                           const CalibrationOptions& options, int minimum_poses = 10);

}  // namespace kinegen::pipelines
