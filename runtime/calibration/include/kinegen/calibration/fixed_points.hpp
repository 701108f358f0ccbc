// Calibration without an instrument: the tool point held at fixed points whose
// positions are unknown (a ball in a socket, a probe tip in a cone; MUKCa),
// optionally with known distances between the points. The points are
// parameter blocks of the one arm problem next to the arm's errors; the
// identifiability analysis counts them (point_identifiability.hpp: E_0 and
// what a rigid motion of the points imitates are eliminated, and the scale
// without a known distance).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/identification/point_identifiability.hpp"
#include "kinegen/io/point_file.hpp"

namespace kinegen {

struct FixedPointEstimate {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame, length unit
  Eigen::Vector3d stddev = Eigen::Vector3d::Zero();
  std::size_t rows = 0;
};

struct PointCalibration {
  // The arm: errors (E_0 and the other eliminated ones 0), covariance,
  // identifiability; rms_before/after are the RMS distances of the predicted
  // tool points from their point (the nominal arm: from each point's mean).
  CalibrationResult arm;
  std::vector<FixedPointEstimate> points;  // in contacts.names order
  // The registration baseline's own points (arm.registration: the tool point alone fitted), or none.
  std::vector<FixedPointEstimate> registration_points;
};

// Identifies the arm's errors and the points, and the joint terms of
// options.terms with them (Auto: k-fold cross-validation, the points
// re-identified in every fold). Levenberg-Marquardt without a robust loss
// (other options are refused). Throws
// std::invalid_argument for a distance naming an unknown point, a point with
// fewer than 2 rows, fewer equations than unknowns (it counts both), or
// contacts that leave parameters unidentifiable (it names them).
PointCalibration calibrate_with_fixed_points(const Robot& robot, const PointContacts& contacts,
                                             const std::vector<KnownDistance>& distances, const CalibrationOptions& options);

// How well a model (robot with errors eps, and joint terms on top of its own:
// joints_with_terms) keeps each point fixed: the spread
// of its predicted tool points (RMS distance from their mean), and each known
// distance between point means minus the expected one.
struct PointSpread {
  std::string name;
  std::size_t count = 0;
  double spread_rms = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
};
struct DistanceError {
  std::string a, b;
  double expected = 0, measured = 0, error = 0;  // error = measured - expected
};
struct PointEvaluation {
  std::vector<PointSpread> points;
  std::vector<DistanceError> distances;
  double spread_rms = 0;  // over every row
};
// With `terms`, the joints are the effective ones (kinematics/joint_terms.hpp).
PointEvaluation evaluate_points(const Robot& robot, const Eigen::VectorXd& eps, const PointContacts& contacts,
                                const std::vector<KnownDistance>& distances, const JointTerms& terms = {});

// The layout of contacts for the rank checks: each point's configurations,
// moved to hold the nominal tool exactly at the point the nominal arm gives
// them on average (so that the check sees the structure, not the arm's errors).
PointLayout layout_of(const ChainModel& model, const PointContacts& contacts, const std::vector<KnownDistance>& distances);

}  // namespace kinegen
