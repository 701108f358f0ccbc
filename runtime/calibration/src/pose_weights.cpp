#include "pose_weights.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinegen/kinematics/joint_terms.hpp"
#include "residuals.hpp"

namespace kinegen::calibration_detail {

std::vector<Eigen::Isometry3d> frames_of(const SeriesCalibration& c) {
  std::vector<Eigen::Isometry3d> frames;
  for (const SensorFrame& f : c.frames) frames.push_back(f.world_from_sensor);
  return frames;
}

bool estimates_pose_weights(const CalibrationOptions& options, const std::vector<Measurements>& series) {
  if (options.pose_weights != PoseWeights::Estimated) return false;
  // Estimated weights would do nothing here: refused, not ignored.
  for (const Measurements& m : series) {
    if (m.kind != Measurement::Pose) {
      throw std::invalid_argument(
          "pose_weights: estimated weighs rotation rows against position rows; these measurements are "
          "positions only");
    }
    if (!m.position_sigma.empty() || !m.rotation_sigma.empty()) {
      throw std::invalid_argument(
          "pose_weights: estimated is for rows without standard deviations; these give their own, "
          "which weight the rows");
    }
  }
  return !series.empty();
}

Eigen::Vector2d residual_levels(const Robot& robot, const std::vector<Measurements>& series, const Eigen::VectorXd& eps,
                                const JointTerms& terms, const std::vector<Eigen::Isometry3d>& frames,
                                const Eigen::Vector2d& fit_dof) {
  const double reach = robot.model().reach();
  double position = 0, rotation = 0;
  std::size_t rows = 0;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const Measurements& m = series[s];
    const Eigen::Isometry3d S = frames.empty() ? Eigen::Isometry3d::Identity() : frames[s];
    for (std::size_t k = 0; k < m.size(); ++k, ++rows) {
      const Eigen::Isometry3d T = robot.fk_errors(joints_with_terms(robot, terms, m.q[k]), eps);
      const Eigen::VectorXd r = residual(T, m, k, reach, S);  // rotation rows scaled by the reach
      position += r.head<3>().squaredNorm();
      rotation += r.tail<3>().squaredNorm() / (reach * reach);
    }
  }
  // At least one coordinate of each kind stays the residuals' own.
  const double coordinates = 3.0 * static_cast<double>(rows);
  const double position_dof = std::max(1.0, coordinates - fit_dof[0]), rotation_dof = std::max(1.0, coordinates - fit_dof[1]);
  return Eigen::Vector2d(std::sqrt(position / position_dof), std::sqrt(rotation / rotation_dof));
}

namespace {

std::vector<Measurements> with_sigmas(const std::vector<Measurements>& series, const Eigen::Vector2d& levels) {
  std::vector<Measurements> out = series;
  for (Measurements& m : out) {
    m.position_sigma.assign(m.size(), Eigen::Vector3d::Constant(levels[0]));
    m.rotation_sigma.assign(m.size(), Eigen::Vector3d::Constant(levels[1]));
    m.sigma_reference = levels[0];
  }
  return out;
}

}  // namespace

std::vector<Measurements> weighted_by_levels(const std::vector<Measurements>& series, double reach,
                                             const std::function<Eigen::Vector2d(const std::vector<Measurements>&)>& levels_of_solve,
                                             Eigen::Vector2d& levels) {
  levels = levels_of_solve(series);
  if (levels.minCoeff() <= 1e-12 * reach) {
    levels.setZero();
    return series;
  }
  std::vector<Measurements> weighted = with_sigmas(series, levels);
  for (int solve = 1; solve < 6; ++solve) {
    const Eigen::Vector2d next = levels_of_solve(weighted);
    const double ratio = levels[1] / levels[0], next_ratio = next[1] / next[0];
    levels = next;
    weighted = with_sigmas(series, levels);
    if (std::abs(next_ratio - ratio) <= 0.01 * ratio) break;
  }
  return weighted;
}

}  // namespace kinegen::calibration_detail
