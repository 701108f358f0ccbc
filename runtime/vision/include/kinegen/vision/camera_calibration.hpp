// Camera calibration (Zhang's method through cv::calibrateCamera and
// cv::stereoCalibrate, seed section 4.7) and hand-eye calibration of A_C
// (cv::calibrateHandEye, every method, then a joint refinement).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/vision/camera.hpp"

namespace kinegen::vision {

struct Board {
  int inner_cols = 9, inner_rows = 6;
  double square = 1;                             // length unit
  std::vector<Eigen::Vector3d> corners() const;  // board frame, row by row
};

// Inner corners of the board at sub-pixel accuracy, in a consistent order
// (when the board's two orientations are distinguishable by colour: the
// square diagonally outside the first corner is black). nullopt when the
// board is not found.
std::optional<std::vector<Eigen::Vector2d>> find_board(const cv::Mat& image, const Board& board);

struct CameraCalibration {
  Camera camera;
  double rms_px = 0;
  // Standard deviations of fx, fy, cx, cy (pixels) from OpenCV's covariance.
  Eigen::Vector4d intrinsics_sigma = Eigen::Vector4d::Zero();
  std::vector<double> view_rms_px;
  std::vector<Eigen::Isometry3d> camera_from_board;  // per view
};

// Zhang's method from board views (each: the detected corners). At least 3
// views (the seed uses 8 or more). Distortion k1, k2, p1, p2; k3 only when
// `estimate_k3` (a 6th-order term is for wide-angle lenses and, with a narrow
// field of view, trades off against the principal point). Throws VisionError.
CameraCalibration calibrate_camera(const Board& board, const std::vector<std::vector<Eigen::Vector2d>>& views,
                                   cv::Size image_size, bool estimate_k3 = false);

struct StereoCalibration {
  StereoRig rig;
  CameraCalibration left, right;
  double stereo_rms_px = 0;
  int pairs = 0;
};

// Each camera on its own views, then the pair (pairs where both found the
// board) with intrinsics fixed. Throws VisionError.
StereoCalibration calibrate_stereo(const Board& board, const std::vector<std::optional<std::vector<Eigen::Vector2d>>>& left,
                                   const std::vector<std::optional<std::vector<Eigen::Vector2d>>>& right, cv::Size left_size,
                                   cv::Size right_size, bool estimate_k3 = false);

// Camera pose relative to a board from one view (solvePnP, iterative).
Eigen::Isometry3d camera_from_board(const Camera& camera, const Board& board, const std::vector<Eigen::Vector2d>& corners);

// The board's scale that the arm's motion shows: base_from_board = base_from_tool_k * tool_from_camera *
// camera_from_board_k at every view, where PnP's camera_from_board_k translations come out in the given
// square's scale. Their translations are linear in the board's position, the mount's translation and the
// scale s of the camera translations (the mount's rotation fixed: rotations do not depend on the scale);
// least squares over the views, `stddev` from the residuals (which carry the arm's own errors). s is the
// true square over the given one: 0.8 when a 20 mm board is given as 25 mm.
struct BoardScale {
  double scale = 1, stddev = 0;
};
// calibrate_hand_eye refuses a scale more than this many standard deviations from 1 (VisionError naming the square
// that fits): a right square lands there with a chance below 6e-7.
inline constexpr double kFarOutsideScale = 5;
BoardScale board_scale_from_motion(const std::vector<Eigen::Isometry3d>& base_from_tool,
                                   const std::vector<Eigen::Isometry3d>& camera_from_board,
                                   const Eigen::Matrix3d& tool_from_camera_rotation);

struct HandEyeResult {
  Eigen::Isometry3d tool_from_camera = Eigen::Isometry3d::Identity();  // the refined A_C
  Eigen::Isometry3d base_from_board = Eigen::Isometry3d::Identity();   // by-product of the refinement
  std::map<std::string, Eigen::Isometry3d> by_method;                  // cv::calibrateHandEye, each method
  double rms_px = 0;                                                   // of the joint refinement
  // Covariance of A_C's (rotation vector, translation) from the refinement,
  // scaled by the residual variance: what carries into base-frame points.
  Eigen::Matrix<double, 6, 6> tool_from_camera_covariance = Eigen::Matrix<double, 6, 6>::Zero();
  int views = 0;
  // The board's scale the arm's motion shows (board_scale_from_motion): the true square over the given one.
  BoardScale board_scale;
};

// A_C from views of a fixed board at several arm poses: base_from_tool from the
// (calibrated) forward kinematics, corners from the camera. Every OpenCV
// method (Tsai, Park, Horaud, Andreff, Daniilidis) is run; the joint
// refinement (Ceres: A_C and the board pose, minimizing corner reprojection
// over all views) starts from Tsai's result. At least 3 views with
// non-parallel rotation axes. Throws VisionError, also for a board whose
// scale the arm's motion contradicts (board_scale_from_motion: a wrong --square).
HandEyeResult calibrate_hand_eye(const Camera& camera, const Board& board, const std::vector<Eigen::Isometry3d>& base_from_tool,
                                 const std::vector<std::vector<Eigen::Vector2d>>& corners);

}  // namespace kinegen::vision
