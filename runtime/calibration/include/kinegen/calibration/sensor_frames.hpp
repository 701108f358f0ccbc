// Calibration in the instrument's own frame: a laser tracker measures in its
// frame, meters away and turned arbitrarily, and is moved between series. Each
// series gets its own sensor-to-world transform, identified together with the
// arm's errors; a closed-form registration (Kabsch / Umeyama without scale, on
// the nominal model) starts the solve, so it converges from any relative pose.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"

namespace kinegen {

struct SensorFrame {
  Eigen::Isometry3d world_from_sensor = Eigen::Isometry3d::Identity();
  // Standard deviations of (rotation vector x, y, z (rad), translation x, y, z (length unit)),
  // the rotation as a right perturbation of world_from_sensor.
  Eigen::Matrix<double, 6, 1> stddev = Eigen::Matrix<double, 6, 1>::Zero();
  double rms_after = 0;  // position residual RMS of the series at the solution
  std::size_t rows = 0;
};

struct SeriesCalibration {
  CalibrationResult arm;            // errors of the arm; E_0 is absorbed by the frames (0)
  std::vector<SensorFrame> frames;  // one per series, in order
  // The registration baseline's own frames (arm.registration: the frames and the
  // tool point alone fitted on the same series), one per series, or none.
  std::vector<Eigen::Isometry3d> registration_frames;
};

// The rigid transform that best maps `sensor` points onto `world` points
// (least squares; a proper rotation). Needs 3 points not on one line.
Eigen::Isometry3d register_points(const std::vector<Eigen::Vector3d>& world, const std::vector<Eigen::Vector3d>& sensor);

// The sensor frame of a series for an arm with errors eps (and joint terms on
// top of its own: joints_with_terms), in closed form (positions only): for
// validating held-out measurements of a new set-up.
Eigen::Isometry3d register_series(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& series,
                                  const JointTerms& terms = {});

// Measurements expressed in the world frame through world_from_sensor.
Measurements to_world(const Measurements& series, const Eigen::Isometry3d& world_from_sensor);

// Identifies the arm's errors and one sensor frame per series (measurements in
// each sensor's frame), and the joint terms of options.terms with them: frames,
// geometric errors and terms in one solve; Auto chooses the terms by
// cross-validation that re-identifies the frames in every fold. Levenberg-
// Marquardt only, with options.loss as calibrate applies it (iteratively
// reweighted, on each row's residual; no joint terms with it). The base error
// E_0 is replaced by the frames; error parameters that a frame makes
// unidentifiable (e.g. joint 1's offset, when joint 1 turns about the base z
// axis) are eliminated with the rule "sensor-frame". Throws
// std::invalid_argument as calibrate does.
SeriesCalibration calibrate_with_sensor_frames(const Robot& robot, const std::vector<Measurements>& series,
                                               const CalibrationOptions& options);

}  // namespace kinegen
