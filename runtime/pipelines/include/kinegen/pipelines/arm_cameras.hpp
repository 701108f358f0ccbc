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
#include "kinegen/calibration/loop_cameras.hpp"
#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/camera_calibration.hpp"

namespace kinegen::pipelines {

// One arm pose: its joints and what each camera saw there (nullopt: no board found, or no image).
struct ArmCameraPose {
  Eigen::VectorXd q;
  std::optional<std::vector<Eigen::Vector2d>> left, right;
};

// The noise model a camera fit is judged against (calibration/camera_arm.hpp,
// check_camera_fit): the corner or feature detector's noise (px) and the
// touches' play (RMS distance of the tool point from its corner, length unit;
// 0: 0.05 mm in the robot's unit).
struct CameraNoise {
  double pixel_sigma = 0.2, touch_play = 0;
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

// Each pose's joints (`qs`) and the board corners found in its images (one
// file per pose; vision::read_image at the rig's sizes): left, and right when
// `right` is not empty.
std::vector<ArmCameraPose> board_poses(const std::vector<Eigen::VectorXd>& qs, const std::vector<std::string>& left,
                                       const std::vector<std::string>& right, const vision::StereoRig& rig,
                                       const vision::Board& board);

// The touches file (calibrate --images --touches: q1..qn,corner, the tool
// point on that inner corner of `board`, row by row from 0; io's
// read_corner_touches) as the calibration's touches; none for an empty path.
std::vector<TargetTouch> read_board_touches(const std::string& path, const ChainModel& model, const vision::Board& board);

// The views of a hand-eye calibration (vision::calibrate_hand_eye): for each
// image file (one per configuration of `qs`) the board's corners found in it
// (vision::read_image, of the size `camera` was calibrated for) and the tool's
// pose fk_errors(q, eps); images without the board are left out (found false).
struct HandEyeViews {
  std::vector<Eigen::Isometry3d> tools;
  std::vector<std::vector<Eigen::Vector2d>> corners;
  std::vector<bool> found;  // per image, in order
};
HandEyeViews hand_eye_views(const Robot& robot, const Eigen::VectorXd& eps, const std::vector<Eigen::VectorXd>& qs,
                            const std::vector<std::string>& images, const vision::Camera& camera, const vision::Board& board);

// "" or why the board's square size looks like another unit than the robot
// file's (mm for m or m for mm): with it, the board (solvePnP in the left
// camera, the median over the views) would lie closer than 1/100 of the arm's
// reach to the camera, or farther than 100 reaches; a factor 1000 puts it
// there, a camera on the arm looking at its workspace does not. Begins
// "square: " (the argument; the CLI's --square).
std::string board_scale_problem(const ChainModel& model, const vision::Camera& left, const vision::Board& board,
                                const std::vector<std::vector<Eigen::Vector2d>>& corners);

// Throws std::invalid_argument when fewer than `minimum_poses` poses show the
// board (it names the others), the square size is in another unit
// (board_scale_problem), for inputs that contradict each other (a baseline
// longer than the arm's reach, right images that show what the left ones
// show) and for a fit far outside `noise` (check_camera_fit), with its likely
// cause (the camera file's unit, the two cameras' images swapped, touches that
// name other corners than the tool was at); vision::VisionError for a square
// size the arm's motion contradicts (calibrate_hand_eye).
ArmCameraResult calibrate_arm_from_cameras(const Robot& robot, const vision::StereoRig& rig, const vision::Board& board,
                                           const std::vector<ArmCameraPose>& poses, const std::vector<TargetTouch>& touches,
                                           const CalibrationOptions& options, int minimum_poses = 10,
                                           const CameraNoise& noise = {});

// A loop A:B of a tree seen by its own camera on link A, of a board on link B
// (calibration/loop_cameras.hpp): calibrate_arm_from_cameras on the loop B:A,
// given back as the loop A:B's errors. The poses' joints are in ab's order.
struct LoopCameraResult {
  TreeChain reversed;  // B:A, on which the pixels were fitted
  LoopCameraCalibration loop;
  std::vector<std::size_t> board_missing;
  std::size_t views = 0;
};
LoopCameraResult calibrate_loop_from_cameras(const TreeModel& tree, const TreeChain& ab, const vision::StereoRig& rig,
                                             const vision::Board& board, const std::vector<ArmCameraPose>& poses,
                                             const CalibrationOptions& options, int minimum_poses = 10);

// One arm pose and its images (right: empty when there is none).
struct ArmImages {
  Eigen::VectorXd q;
  cv::Mat left, right;
};

// Each pose's joints (`qs`) and its image pair (`left`, `right` files, one per
// pose; vision::read_image at the rig's sizes) in grey: SIFT needs no colour,
// and a long campaign keeps a third of the memory.
std::vector<ArmImages> read_arm_images(const std::vector<Eigen::VectorXd>& qs, const std::vector<std::string>& left,
                                       const std::vector<std::string>& right, const vision::StereoRig& rig);

struct ArmFeatureResult {
  CameraArmCalibration calibration;
  // Images that matched too little of the reference image to be used: 2k is
  // the left image of pose k, 2k + 1 its right one.
  std::vector<std::size_t> unmatched;
  std::vector<std::size_t> view_images;  // the image of each calibration view, numbered as above
  std::size_t views = 0, features = 0;
};

// Natural features instead of a board (calibrate --images --features): SIFT
// in every image, each image matched to the first pose's left image (Lowe's
// ratio test, Hough clusters, fundamental-matrix RANSAC), one feature per
// reference keypoint matched in `min_views` images or more, started where the
// nominal arm and the rig's mount (rig.tool_from_left: the design's, or a
// hand-eye result) triangulate it; then calibrate_with_cameras with the
// features' positions unknown. Needs both cameras of the rig in every pose.
// Throws std::invalid_argument for no mount, a missing right image, fewer than
// `minimum_poses` poses matched, too few features, a baseline longer than the
// arm's reach, right images equal to the left ones, or a fit far outside
// `noise` (check_camera_fit).
ArmFeatureResult calibrate_arm_from_features(const Robot& robot, const vision::StereoRig& rig,
                                             const std::vector<ArmImages>& poses, const CalibrationOptions& options,
                                             int min_views = 4, int minimum_poses = 10, const CameraNoise& noise = {});

}  // namespace kinegen::pipelines
