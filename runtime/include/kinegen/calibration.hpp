// Kinematic calibration: measurement campaigns (files and simulation),
// identification of the error parameters, validation and pose planning. Every
// function takes any robot through the Robot interface.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinegen/identifiability.hpp"
#include "kinegen/robot.hpp"

namespace kinegen {

// Measured tool positions (and, for pose measurements, orientations as a
// rotation vector in the world frame, radians) at joint configurations.
struct Measurements {
  Measurement kind = Measurement::Position;
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> position;
  std::vector<Eigen::Vector3d> rotation;  // pose measurements only
  std::size_t size() const { return q.size(); }
};

// A measurement file that cannot be used: what() reads "FILE:LINE:COLUMN: reason".
class MeasurementFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// CSV (docs/calibration.md): a header line, then one row per pose:
// q1..qn, x, y, z [, rx, ry, rz]. The header decides position or pose.
// Joint values outside the limits are accepted with a warning in `warnings`.
Measurements read_measurements(const std::string& path, const ChainModel& model, std::vector<std::string>* warnings);
// Joint configurations only (q1..qn), e.g. planned poses.
std::vector<Eigen::VectorXd> read_configurations(const std::string& path, const ChainModel& model);
void write_measurements(const std::string& path, const ChainModel& model, const Measurements& m);
void write_configurations(const std::string& path, const ChainModel& model, const std::vector<Eigen::VectorXd>& qs);

// Hidden "true" errors of a simulated arm: Gaussian, per frame, translations
// with `translation_sigma` (length unit) and rotations with `rotation_sigma` (rad).
Eigen::VectorXd draw_errors(const ChainModel& model, double translation_sigma, double rotation_sigma,
                            std::mt19937_64& rng);

struct SimulationOptions {
  Measurement kind = Measurement::Position;
  double noise = 0;            // Gaussian per coordinate (length unit; rad / reach-scaled for orientation)
  double outlier_fraction = 0;
  double outlier_size = 0;     // extra Gaussian error of an outlier (length unit)
};
// Measurements of the arm with errors `truth` (exact rigid error transforms).
Measurements simulate_measurements(const Robot& robot, const Eigen::VectorXd& truth,
                                   const std::vector<Eigen::VectorXd>& configurations, const SimulationOptions& options,
                                   std::mt19937_64& rng);

enum class CalibrationMethod { Linear, LevenbergMarquardt };
enum class RobustLoss { None, Huber, Cauchy };

struct CalibrationOptions {
  CalibrationMethod method = CalibrationMethod::LevenbergMarquardt;
  RobustLoss loss = RobustLoss::None;
  int max_iterations = 50;
};

struct CalibrationResult {
  IdentifiabilityReport identifiability;  // which parameters were estimated
  Eigen::VectorXd errors;                  // all 6(n+1); eliminated ones 0
  Eigen::VectorXd stddev;                  // all 6(n+1); eliminated ones 0
  Eigen::MatrixXd covariance;              // of the kept parameters, in identifiability.kept order
  double sigma = 0;                        // noise level estimated from the residuals
  double rms_before = 0, rms_after = 0;    // position residual RMS (length unit)
  int iterations = 0;
  std::vector<std::string> warnings;
};

// Identifies the error parameters from measurements. Throws std::invalid_argument
// for too few measurements or poses that leave parameters unidentifiable (it
// names them).
CalibrationResult calibrate(const Robot& robot, const Measurements& measurements, const CalibrationOptions& options);

// d(tool pose)/d delta of the chain with errors `eps`, where delta perturbs each
// E_k on its right (6 x 6(n+1), position rows then rotation rows, world frame).
Eigen::MatrixXd error_jacobian_at(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps);

struct ErrorStatistics {
  double rms = 0, mean = 0, max = 0, p95 = 0;
};
// Distances between the model's tool position (with errors eps) and the measured one.
ErrorStatistics position_errors(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& measurements);

// Text of a calibrated robot file: the nominal file with an `errors` section
// (file units), replacing one written before.
std::string calibrated_robot_text(const ChainModel& model, const Eigen::VectorXd& errors, const std::string& comment);

enum class PlanCriterion { O1, O3, O5 };
// Configurations inside the limits that maximize an observability index of the
// identification matrix: greedy selection from a candidate set, then exchange.
std::vector<Eigen::VectorXd> plan_poses(const ChainModel& model, Measurement kind, int count, PlanCriterion criterion,
                                        std::uint64_t seed, int candidates = 1500);

}  // namespace kinegen
