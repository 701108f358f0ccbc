// The vision commands' workflows and their answers as JSON or text (kinegen
// calibrate-cameras, match, locate, reach, hand-eye; the CLI prints them,
// Python and the demo can call them): each JSON object ends in a newline and
// states its units.
#pragma once

#include <string>
#include <vector>

#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/pipelines/stereo_arm.hpp"
#include "kinegen/vision/camera_calibration.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/vision/image_file.hpp"

namespace kinegen::pipelines {

// calibrate-cameras: the board found in each pair of image files (sorted, as many left as right), both cameras
// and the pair calibrated, the rig in `length_unit` (the board's square's). Throws std::invalid_argument for no
// files or unpaired ones, vision::VisionError for too few views.
struct StereoCalibrationRun {
  std::vector<std::string> left_files, right_files;
  vision::StereoBoardViews found;
  vision::StereoCalibration result;
  vision::StereoRig rig;  // result.rig in length_unit
};
StereoCalibrationRun calibrate_cameras(const vision::Board& board, const std::vector<std::string>& left_files,
                                       const std::vector<std::string>& right_files, const std::string& length_unit);
// `out`: the camera file written.
std::string stereo_calibration_json(const StereoCalibrationRun& run, const std::string& out);
std::string stereo_calibration_text(const StereoCalibrationRun& run, const std::string& out);

// match: the correspondence (keypoints, Hough clusters, inliers, the model's matrix).
std::string match_json(const vision::MatchResult& result);
std::string match_text(const vision::MatchResult& result);

// locate: base-frame points with their 1-sigma, in `length_unit`.
std::string located_points_json(const LocatedPoints& located, const std::string& length_unit);
std::string located_points_text(const LocatedPoints& located, const std::string& length_unit);

// reach: the surface point, the approach and the chosen IK solution, or why not (reachable false).
std::string reach_json(const ReachResult& reach, const std::string& length_unit);
std::string reach_text(const ReachResult& reach, const std::string& length_unit);

// hand-eye: the board's views in `images` (one per configuration of `qs`, tool poses from fk_errors(q, eps)) and
// A_C calibrated from them. Throws std::invalid_argument beginning "square: " for a square size in another unit
// than the robot file's (board_scale_problem), vision::VisionError for too few views.
struct HandEyeRun {
  std::vector<std::string> images;
  HandEyeViews seen;
  vision::HandEyeResult result;
};
HandEyeRun calibrate_hand_eye_from_images(const Robot& robot, const Eigen::VectorXd& eps, const std::vector<Eigen::VectorXd>& qs,
                                          const std::vector<std::string>& images, const vision::Camera& camera,
                                          const vision::Board& board);
// `length_unit`: the rig's (the robot's); `out`: the camera file written.
std::string hand_eye_json(const HandEyeRun& run, const std::string& length_unit, const std::string& out);
std::string hand_eye_text(const HandEyeRun& run, const std::string& length_unit, const std::string& out);

// What plan_camera_poses plans for (calibration/camera_arm.hpp): `rig`'s two cameras on the mount
// `tool_from_camera` seeing `board`'s corners at about `world_from_board` (plan-poses --cameras, the demo's site board).
CameraViews board_view_design(const vision::StereoRig& rig, const vision::Board& board, const Eigen::Isometry3d& tool_from_camera,
                              const Eigen::Isometry3d& world_from_board);

}  // namespace kinegen::pipelines
