// Calibration from the arm's own cameras: cameras rigidly on the tool see the
// known points of a fixed target (a board) at many arm poses. The arm's
// errors, the camera mount A_C (the reference camera in the tool frame) and the
// target's pose are identified together from reprojection residuals in pixels.
// The cameras come as projections (no OpenCV here: kinegen/pipelines builds
// them from the camera file), so a stereo pair is two projections of points in
// the reference camera's frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/identification/camera_identifiability.hpp"

namespace kinegen {

// A camera's pixel of a point given in the reference camera's frame (its
// offset from the reference camera inside); NaN for a point behind it. The
// image size tells planning what it sees.
using CameraProjection = std::function<Eigen::Vector2d(const Eigen::Vector3d&)>;
struct ViewCamera {
  CameraProjection project;
  double width = 0, height = 0;  // pixels
  // Inside the image, `margin` (a fraction of its size) from every border.
  bool sees(const Eigen::Vector2d& pixel, double margin = 0.05) const;
};

struct TargetView {
  Eigen::VectorXd q;                    // commanded joints
  int camera = 0;                       // index into CameraViews::cameras
  std::vector<int> points;              // which target points were seen
  std::vector<Eigen::Vector2d> pixels;  // where
};

// The tool point touching target point `point` at joints q (a pointer on a
// board corner): what ties the tool to the cameras. Without touches, the
// camera mount absorbs the last frame's error, so the tool point relative to
// the cameras stays the nominal one.
struct TargetTouch {
  Eigen::VectorXd q;
  int point = 0;
};

struct CameraViews {
  std::vector<ViewCamera> cameras;
  std::vector<Eigen::Vector3d> target;  // the target's points in its own frame
  std::vector<TargetView> views;
  std::vector<TargetTouch> touches;
  // A touch residual (length unit) weighs pixel_sigma / touch_sigma against a pixel.
  double pixel_sigma = 0.2, touch_sigma = 0.05;
  // Starting values (e.g. hand-eye calibration on the nominal arm).
  Eigen::Isometry3d tool_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_target = Eigen::Isometry3d::Identity();
  // Natural features instead of a board: the target's points are fixed
  // features of unknown position, `target` holds their starting positions in
  // the world frame (world_from_target is not used), and each is identified
  // with the arm (3 unknowns, eliminated by the Schur complement). The scale
  // then comes from a stereo pair: one camera is refused. No touches.
  bool unknown_points = false;
};

// A camera fit against its noise model: the reprojection RMS against
// CameraViews::pixel_sigma (the detector's noise), the touches' RMS distance
// against touch_sigma (their play) and, with natural features, the share of
// the observations left out as mismatches. Far outside: either RMS above
// kFarOutsideNoise times its noise (the variance 25 times: no noise of the
// declared size gives that, even for one residual the chance is below 1e-6,
// and a declared noise that is a guess keeps a factor of 5), or more than half
// the observations left out (a robust fit's breakdown point: the kept ones
// are then a minority of the data). `why` says what, expected against found.
inline constexpr double kFarOutsideNoise = 5;
struct CameraFitCheck {
  double pixel_sigma = 0, touch_sigma = 0;  // the noise model (px, length unit)
  double pixel_ratio = 0, touch_ratio = 0;  // RMS over the noise
  double rejected_fraction = 0;
  bool far_outside = false;
  std::string why;
};

struct CameraArmCalibration {
  CalibrationResult arm;  // errors, covariance, identifiability; rms_before/after in px
  Eigen::Isometry3d tool_from_camera = Eigen::Isometry3d::Identity(), world_from_target = Eigen::Isometry3d::Identity();
  // Standard deviations of (rotation vector x, y, z (rad), translation x, y, z), right perturbations.
  Eigen::Matrix<double, 6, 1> tool_from_camera_stddev = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> world_from_target_stddev = Eigen::Matrix<double, 6, 1>::Zero();
  // Reprojection RMS (px per coordinate): the nominal arm with its best mount
  // and target (what hand-eye calibration alone gives), then the calibrated arm.
  double rms_before_px = 0, rms_after_px = 0;
  // That nominal arm's best mount and target (the registration a calibration is compared with; not with unknown_points).
  Eigen::Isometry3d registered_tool_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d registered_world_from_target = Eigen::Isometry3d::Identity();
  double touch_rms = 0;             // the touches' tool point against the target's points (length unit), calibrated
  std::vector<double> view_rms_px;  // per view, calibrated
  // unknown_points: the features' identified positions (world frame; NaN for
  // one no kept observation sees), the observations used, and those left out
  // as mismatches (beyond 5 robust sigmas of the pixels).
  std::vector<Eigen::Vector3d> points;
  std::size_t observations = 0, rejected = 0;
  CameraFitCheck fit_check;  // the solution against the views' noise model (check_camera_fit)
};

// `unit`: the touches' length unit, for `why`.
CameraFitCheck check_camera_fit(const CameraViews& views, const CameraArmCalibration& c, const std::string& unit);

// Arm poses for camera views (the nominal arm, design's cameras, mount and
// target pose): every target point seen by every camera at a depth between
// near and far (the focus range), 5 % of the image from its borders, chosen greedily from `pool` such random
// poses to maximize the arm's information with the target and the mount
// unknown (D-optimal). Throws std::invalid_argument when too few poses see it.
// With `around`, the candidates are that configuration moved by up to
// `spread` rad per joint (inside the limits): a narrow lens sees the target
// from few random poses.
std::vector<Eigen::VectorXd> plan_camera_poses(const ChainModel& model, const CameraViews& design, int count, double near,
                                               double far, std::uint64_t seed = 1, int pool = 400,
                                               const Eigen::VectorXd& around = {}, double spread = 0.5);

// Identifies the arm's errors (and options.terms: none, compliance, harmonics
// or all; not auto), A_C and the target pose (or, with unknown_points, the
// features' positions), and judges the solution (fit_check: the caller refuses
// a fit far outside its noise model; pipelines says the likely cause). Throws std::invalid_argument for
// fewer equations than unknowns or views that leave parameters unidentifiable
// (named), and for options it does not support.
CameraArmCalibration calibrate_with_cameras(const Robot& robot, const CameraViews& views, const CalibrationOptions& options);

}  // namespace kinegen
