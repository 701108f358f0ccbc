// The calibrated robot file of a calibration, checked before it is written:
// it must read back as the arm the calibration fitted and reported (geometry
// and joint terms), for every file format (io's calibrated_robot_text) and term set.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"

namespace kinegen {

// Where a calibrated robot file departs from the arm a calibration fitted:
// the largest difference in tool position (length unit) and rotation (rad)
// over the configurations checked, and the row of the largest.
struct ReadBack {
  double position = 0, rotation = 0;
  std::size_t row = 0;
};

// `text` (a calibrated robot file for `robot`, read as `path` would be) against
// the arm the calibration fitted, robot with `errors` and the joint terms
// `terms` on robot's own (kinematics/joint_terms.hpp): the full model of the
// file (geometry and terms, as every command reads it) at each of `rows`.
// Throws FileError when the text does not parse.
ReadBack read_back(const Robot& robot, const Eigen::VectorXd& errors, const JointTerms& terms, const std::string& text,
                   const std::string& path, const std::vector<Eigen::VectorXd>& rows);

// The calibrated robot file of a calibration of `robot` (its errors and joint
// terms; calibrated_robot_text with `comment`), to be written to `path`:
// checked with read_back on the training rows `rows` (the zero and limit
// configurations too), to 1e-9 of the reach and 1e-9 rad. Throws
// CalibrationFailure, naming the largest difference, when the file would not
// reproduce the fit: then nothing is to be written.
std::string calibrated_file_text(const Robot& robot, const CalibrationResult& result, const std::vector<Eigen::VectorXd>& rows,
                                 const std::string& path, const std::string& comment);

}  // namespace kinegen
