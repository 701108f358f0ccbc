// Weights of pose measurements' rotation rows against their position rows,
// estimated from the residuals (PoseWeights::Estimated; internal to the
// calibration component: calibrate.cpp and sensor_frames.cpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrate.hpp"

namespace kinegen::calibration_detail {

// True when options ask for estimated weights and they apply: pose
// measurements, none of which carries per-row standard deviations.
// Throws std::invalid_argument ("pose_weights: ...") when Estimated is asked of
// series it cannot weigh: positions only, or rows that give their own sigmas.
bool estimates_pose_weights(const CalibrationOptions& options, const std::vector<Measurements>& series);

// Per-coordinate noise levels of the position residuals (length unit) and of
// the rotation residuals (rad) of every series, each through its frame
// (world_from_sensor; the world frame when `frames` is empty): each kind's
// residual sum of squares over its coordinates less the degrees of freedom the
// fit took from them (`fit_dof`, CalibrationResult::fit_dof), as in Helmert's
// estimate of variance components. A fit with many parameters on few poses
// absorbs more of one kind's noise than of the other's; without the
// correction the kind it absorbs more would look more precise, weigh more and
// be absorbed more still.
Eigen::Vector2d residual_levels(const Robot& robot, const std::vector<Measurements>& series, const Eigen::VectorXd& eps,
                                const JointTerms& terms, const std::vector<Eigen::Isometry3d>& frames,
                                const Eigen::Vector2d& fit_dof = Eigen::Vector2d::Zero());

// The series weighted by variance components: `levels_of_solve` solves from
// the given series and returns residual_levels of its solution; the series are
// re-weighted by those levels (every row's sigmas set to them) until the ratio
// of the two changes by under 1 % (at most 6 solves). `levels` receives the
// final levels; exact data (a level under 1e-12 of the reach) keep the reach
// weighting, with levels 0.
std::vector<Measurements> weighted_by_levels(const std::vector<Measurements>& series, double reach,
                                             const std::function<Eigen::Vector2d(const std::vector<Measurements>&)>& levels_of_solve,
                                             Eigen::Vector2d& levels);

// The arm's part of a calibration's result, and the sensor frames its rows were
// measured in (none: the world frame), for with_estimated_weights.
inline CalibrationResult& arm_of(CalibrationResult& r) { return r; }
inline CalibrationResult& arm_of(SeriesCalibration& c) { return c.arm; }
inline std::vector<Eigen::Isometry3d> frames_of(const CalibrationResult&) { return {}; }
std::vector<Eigen::Isometry3d> frames_of(const SeriesCalibration& c);

// PoseWeights::Estimated, for calibrate and calibrate_with_sensor_frames alike:
// geometric solves (`solve(series, options)` with reach weights and no joint
// terms) re-weight the rows until the levels settle (weighted_by_levels), then
// the whole calibration runs on the weighted rows; the levels go into the result.
template <class Result, class Solve>
Result with_estimated_weights(const Robot& robot, const std::vector<Measurements>& series, const CalibrationOptions& options,
                              const Solve& solve) {
  CalibrationOptions fixed = options;
  fixed.pose_weights = PoseWeights::Reach;
  CalibrationOptions geometric = fixed;
  geometric.terms = JointTermSet::None;
  geometric.registration_baseline = false;  // the last run, on the weighted rows, fits it
  Eigen::Vector2d levels;
  const auto weighted = weighted_by_levels(
      series, robot.model().reach(),
      [&](const std::vector<Measurements>& s) {
        Result r = solve(s, geometric);
        return residual_levels(robot, s, arm_of(r).errors, {}, frames_of(r), arm_of(r).fit_dof);
      },
      levels);
  Result out = solve(weighted, fixed);
  arm_of(out).estimated_position_sigma = levels[0];
  arm_of(out).estimated_rotation_sigma = levels[1];
  return out;
}

}  // namespace kinegen::calibration_detail
