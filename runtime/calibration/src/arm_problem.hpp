// The one least-squares problem behind every Levenberg-Marquardt calibration
// (internal to the calibration component): the kept geometric error
// parameters, optionally one sensor frame per series (measurements in the
// instrument's own frame) and optionally the coefficients of chosen joint-term
// columns (kinematics/joint_terms.hpp), all identified in one Ceres solve.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen::calibration_detail {

// A sensor frame's six parameters: world_from_sensor's rotation vector, then its translation.
using FrameParameters = Eigen::Matrix<double, 6, 1>;
FrameParameters frame_parameters(const Eigen::Isometry3d& world_from_sensor);
Eigen::Isometry3d frame_isometry(const FrameParameters& s);

// Rows of joint_term_basis(model, q) restricted to `columns` (n x columns).
Eigen::MatrixXd selected_basis(const ChainModel& model, const Eigen::VectorXd& q, const std::vector<int>& columns);

// Weighted residual of measurement k (model minus measured, row_weights) with
// up to three parameter blocks, in this order: the kept geometric parameters
// (analytic Jacobian); the sensor frame, when `free_frame` (central
// differences); the joint-term coefficients, when `basis` has columns (the
// joint values become q + basis c; central differences through them).
class ArmCost final : public ceres::CostFunction {
 public:
  ArmCost(const Robot& robot, const Measurements& m, std::size_t k, const std::vector<int>& kept, bool free_frame,
          Eigen::MatrixXd basis);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::VectorXd at(const Eigen::VectorXd& q, const Eigen::VectorXd& eps, const FrameParameters& s) const;
  const Robot& robot_;
  const Measurements& m_;
  std::size_t k_;
  const std::vector<int>& kept_;
  bool free_frame_;
  Eigen::MatrixXd basis_;
};

// What to identify: every series' measurements, the kept geometric
// parameters, the joint-term columns, and whether each series is in its own
// (free) sensor frame or in the world frame.
struct ArmProblem {
  const std::vector<Measurements>& series;
  const std::vector<int>& kept;
  std::vector<int> columns;
  bool free_frames = false;
};

struct ArmSolution {
  Eigen::VectorXd geometric;            // values of the kept parameters
  std::vector<FrameParameters> frames;  // free frames: one per series
  Eigen::VectorXd terms;                // values of the columns
  Eigen::MatrixXd covariance;           // of [geometric; frames; terms] (with statistics)
  double sigma = 0;                     // noise level from the residuals (with statistics)
  int iterations = 0;
  bool converged = true;
  std::string message;  // the solver's, when it did not converge
};

// Solves from `start` (its frames start the free frames; empty geometric or
// terms start at zero). With `statistics`, also the covariance and sigma.
ArmSolution solve_arm(const Robot& robot, const ArmProblem& problem, ArmSolution start, int max_iterations, bool statistics);

}  // namespace kinegen::calibration_detail
