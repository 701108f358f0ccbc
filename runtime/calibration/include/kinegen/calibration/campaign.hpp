// Simulated measurement campaigns: an arm with hidden errors measured by an
// instrument with noise and outliers, for testing calibration against a known truth.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

// Hidden "true" errors of a simulated arm: Gaussian, per frame, translations
// with `translation_sigma` (length unit) and rotations with `rotation_sigma` (rad).
Eigen::VectorXd draw_errors(const ChainModel& model, double translation_sigma, double rotation_sigma, std::mt19937_64& rng);

struct SimulationOptions {
  Measurement kind = Measurement::Position;
  double noise = 0;            // Gaussian per coordinate (length unit; rad / reach-scaled for orientation)
  double rotation_noise = -1;  // pose measurements: Gaussian per rotation coordinate (rad); negative: noise / reach
  double outlier_fraction = 0;
  double outlier_size = 0;  // extra Gaussian error of an outlier (length unit)
  JointTerms terms;         // the true arm's non-geometric terms (compliance sag, harmonics)
};
// "" or why a simulation is refused before any work (the CLI's option ranges):
// noise and outlier size from 0 to 1e6 (length unit), a rotation noise up to
// 1 rad (or negative: the default), the outlier fraction
// from 0 to 1, compliance within 1 (a calibrated file may have a small negative one) and harmonics finite within
// limits::kMaxAngle, `truth` of 6(n+1) finite errors (translations within
// core/value_checks.hpp's length range, rotations within kMaxAngle), and every
// configuration of the robot's joint count within the joint value ranges.
std::string simulation_problem(const ChainModel& model, const Eigen::VectorXd& truth,
                               const std::vector<Eigen::VectorXd>& configurations, const SimulationOptions& options);
// Measurements of the arm with errors `truth` (exact rigid error transforms)
// and the joint terms of `options`: the measured joint values are the
// commanded ones, the arm moves as q + delta(q).
Measurements simulate_measurements(const Robot& robot, const Eigen::VectorXd& truth,
                                   const std::vector<Eigen::VectorXd>& configurations, const SimulationOptions& options,
                                   std::mt19937_64& rng);

}  // namespace kinegen
