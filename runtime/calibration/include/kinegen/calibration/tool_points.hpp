// Several points on the tool link measured in every pose (motion-capture
// markers, a tracker's reflectors; docs/calibration.md, "Several points per
// pose"): each point is unknown on the last link, with its own offset,
// identified with the arm's errors in one solve, in the world frame or in one
// sensor frame per series. A row may miss some points (a hidden marker).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrate.hpp"

namespace kinegen {

// series[s][p]: the rows of series s (one file, one instrument frame) that see point p.
using PointSeries = std::vector<std::vector<Measurements>>;

struct ToolPoint {
  // The point in the last link's frame (frame n, where the robot file's tool
  // xyz is given; length unit), and its standard deviations.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero(), stddev = Eigen::Vector3d::Zero();
  std::size_t rows = 0;  // rows that see it
  double rms_before = 0,
         rms_after = 0;  // its position residual RMS: the nominal arm (offsets and frames fitted alone), calibrated
  // PoseWeights::Estimated: its per-coordinate residual level, which weighted
  // its rows (length unit); 0 when not estimated.
  double estimated_sigma = 0;
};

struct ToolPointsCalibration {
  // The arm's errors (6(n+1)); E_n is 0: the points' offsets take its place.
  // rms_before and rms_after are over every point's rows.
  CalibrationResult arm;
  std::vector<ToolPoint> points;
  std::vector<SensorFrame> frames;  // in sensor frames: one per series; empty in the world frame
  // The registration baseline (validate's registration row; options.registration_baseline):
  // arm.registration (E_0 in the world frame, nothing in sensor frames) with
  // these points' offsets and frames, all fitted alone on the same rows at the
  // registration level. Empty without it.
  std::vector<Eigen::Vector3d> registration_points;
  std::vector<Eigen::Isometry3d> registration_frames;  // in sensor frames: one per series
};

// Point p's error vector on `robot`: `arm` with E_n's translation putting
// the tool point at `offset` (E_n's rotation 0), so that fk_errors gives the
// point's position.
Eigen::VectorXd point_errors(const ChainModel& model, const Eigen::VectorXd& arm, const Eigen::Vector3d& offset);

// The points' offsets (and, with `sensor`, each series' frame) that fit the
// rows best for the arm with errors `arm` (E_n ignored): alternating closed
// forms (the offsets' linear least squares, the frame's registration) from
// the robot file's tool point. Starts the calibration, and fits the nominal
// arm in validation. Throws std::invalid_argument when a series sees too few
// rows to register.
struct PointFit {
  std::vector<Eigen::Vector3d> offsets;
  std::vector<Eigen::Isometry3d> world_from_sensor;  // one per series; identities in the world frame
};
PointFit fit_tool_points(const Robot& robot, const Eigen::VectorXd& arm, const PointSeries& series, bool sensor);

// Several points scored as validate scores them: the position error of every
// point's rows (`world`: one Measurements per point, in the world frame) for the
// arm with errors `arm` (E_n ignored) and the points at `offsets`, and of all of
// them together.
struct PointScores {
  std::vector<ErrorStatistics> points;
  ErrorStatistics all;
};
PointScores score_tool_points(const Robot& robot, const Eigen::VectorXd& arm, const std::vector<Measurements>& world,
                              const std::vector<Eigen::Vector3d>& offsets);
// The sensor frame of one series' rows (one Measurements per point) for that
// arm and those offsets, registered in closed form on them (a new set-up).
Eigen::Isometry3d register_tool_points(const Robot& robot, const Eigen::VectorXd& arm, const std::vector<Measurements>& rows,
                                       const std::vector<Eigen::Vector3d>& offsets);

// Identifies the arm's errors and every point's offset (and one sensor frame
// per series with `sensor`). Levenberg-Marquardt without a robust loss or
// joint terms, at options.parameters (less options.fixed; registration: E_0 alone,
// or nothing in sensor frames, besides the offsets); options.pose_weights Estimated weights each point's rows by
// the inverse of its own residual level (variance components, re-estimated
// until they settle). Which arm errors the points identify: those of a pose
// measurement, less what a free frame on the last link (the offsets) and the
// sensor frames absorb, less what these rows leave undetermined (one point, or
// points on one line: rule "tool-points"). Throws std::invalid_argument for
// options it cannot use, series of different point counts, a point no row
// sees, and too few rows; CalibrationFailure as calibrate does. With
// options.registration_baseline, also the registration level on the same rows
// (ToolPointsCalibration::registration_points).
ToolPointsCalibration calibrate_tool_points(const Robot& robot, const PointSeries& series, bool sensor,
                                            const CalibrationOptions& options);

// Simulated rows of several points (`offsets`, in frame n) on the arm with
// errors `truth` (E_n included), each coordinate with Gaussian `noise`; each
// point hidden in a row with probability `hidden` (at least one seen).
std::vector<Measurements> simulate_tool_points(const Robot& robot, const Eigen::VectorXd& truth,
                                               const std::vector<Eigen::Vector3d>& offsets,
                                               const std::vector<Eigen::VectorXd>& configurations, double noise, double hidden,
                                               std::mt19937_64& rng);

}  // namespace kinegen
