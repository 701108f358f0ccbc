// Weights of pose measurements' rotation rows against their position rows,
// estimated from the residuals (PoseWeights::Estimated; internal to the
// calibration component: solver.cpp and sensor_frames.cpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "kinegen/calibration/solver.hpp"

namespace kinegen::calibration_detail {

// True when options ask for estimated weights and they apply: pose
// measurements, none of which carries per-row standard deviations.
bool estimates_pose_weights(const CalibrationOptions& options, const std::vector<Measurements>& series);

// Per-coordinate RMS of the position residuals (length unit) and of the
// rotation residuals (rad) of every series, each through its frame
// (world_from_sensor; the world frame when `frames` is empty).
Eigen::Vector2d residual_levels(const Robot& robot, const std::vector<Measurements>& series, const Eigen::VectorXd& eps,
                                const JointTerms& terms, const std::vector<Eigen::Isometry3d>& frames);

// The series weighted by variance components: `levels_of_solve` solves from
// the given series and returns residual_levels of its solution; the series are
// re-weighted by those levels (every row's sigmas set to them) until the ratio
// of the two changes by under 1 % (at most 6 solves). `levels` receives the
// final levels; exact data (a level under 1e-12 of the reach) keep the reach
// weighting, with levels 0.
std::vector<Measurements> weighted_by_levels(const std::vector<Measurements>& series, double reach,
                                             const std::function<Eigen::Vector2d(const std::vector<Measurements>&)>& levels_of_solve,
                                             Eigen::Vector2d& levels);

}  // namespace kinegen::calibration_detail
