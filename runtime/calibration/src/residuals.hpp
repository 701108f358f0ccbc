// The residual of one measurement and its Jacobian with respect to the kept
// error parameters (internal to the calibration component: calibrate.cpp and
// sensor_frames.cpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "kinegen/core/error_model.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen::calibration_detail {

// Tool position (and rotation) residual of measurement k, orientation weighted
// by the reach: model minus measured.
Eigen::VectorXd residual(const Robot& robot, const Measurements& m, std::size_t k, const Eigen::VectorXd& eps);
// The same for the model's tool pose T, the measurement taken in a sensor frame
// (world_from_sensor maps it into the world).
Eigen::VectorXd residual(const Eigen::Isometry3d& T, const Measurements& m, std::size_t k, double reach,
                         const Eigen::Isometry3d& world_from_sensor);
// d residual / d (kept parameters), additive in eps.
Eigen::MatrixXd residual_jacobian(const Robot& robot, Measurement kind, const Eigen::VectorXd& q, const Eigen::VectorXd& eps,
                                  const std::vector<int>& kept);

// Weights of measurement k's residual rows from its standard deviations (a
// tracker file's sigma columns): position rows sigma_ref / sigma, rotation rows
// sigma_ref / (sigma * reach), so that a one-sigma error of either weighs like
// a sigma_ref position error; all ones without sigmas. sigma_ref is the
// median position sigma, so residuals stay in the length unit.
Eigen::VectorXd row_weights(const Measurements& m, std::size_t k, double reach);

// The full error vector (6(n+1) entries) from the values of the kept
// parameters; an entry -1 in `kept` is an unknown this chain does not have
// (ArmProblem::chains).
inline Eigen::VectorXd expand_kept(const double* values, const std::vector<int>& kept, int dof) {
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(error_parameter_count(dof));
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (kept[i] >= 0) eps[kept[i]] = values[i];
  }
  return eps;
}

// The distances position_errors summarizes, one per measurement.
std::vector<double> position_distances(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& measurements,
                                       const JointTerms& terms = {});

}  // namespace kinegen::calibration_detail
