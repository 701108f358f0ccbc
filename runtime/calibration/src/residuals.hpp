// The residual of one measurement and its Jacobian with respect to the kept
// error parameters (internal to the calibration component: solver.cpp and
// sensor_frames.cpp).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen::calibration_detail {

// Tool position (and rotation) residual of measurement k, orientation weighted
// by the reach: model minus measured.
Eigen::VectorXd residual(const Robot& robot, const Measurements& m, std::size_t k, const Eigen::VectorXd& eps);
// d residual / d (kept parameters), additive in eps.
Eigen::MatrixXd residual_jacobian(const Robot& robot, Measurement kind, const Eigen::VectorXd& q, const Eigen::VectorXd& eps,
                                  const std::vector<int>& kept);

}  // namespace kinegen::calibration_detail
