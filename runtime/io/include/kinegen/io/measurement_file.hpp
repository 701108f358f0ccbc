// Measurement campaigns on disk: CSV files of joint configurations and of
// measured tool positions or poses (docs/calibration.md). Errors name the file,
// line, column and column name (MeasurementFileError, core/file_error.hpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/core/file_error.hpp"

namespace kinegen {

// Measured tool positions (and, for pose measurements, orientations as a
// rotation vector in the world frame, radians) at joint configurations.
struct Measurements {
  Measurement kind = Measurement::Position;
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> position;
  std::vector<Eigen::Vector3d> rotation;  // pose measurements only
  // Per-row standard deviations of the position (length unit) and rotation
  // (rad) coordinates, from a tracker file that gives them; empty otherwise.
  std::vector<Eigen::Vector3d> position_sigma, rotation_sigma;
  double sigma_reference = 0;  // the median position sigma: weights are relative to it
  std::size_t size() const { return q.size(); }
};

// "" or why measurements given in memory (the Python module, a caller's own
// arrays) are refused, with the file readers' reasons: no rows, rows of
// different lengths, a joint value or position out of range or not finite
// (core/value_checks.hpp, 20 reaches from the first position included), a
// rotation vector beyond limits::kMaxAngle, a sigma that is not positive and finite.
std::string measurements_problem(const ChainModel& model, const Measurements& m);

// "" or why series measured together (several --measurements, the Python
// series) repeat a measurement: a row of one series with exactly the values of
// a row of an earlier one (the same file given twice, or a copy of it) would
// count twice and shrink the standard deviations. `names` names each series.
std::string repeated_series_problem(const std::vector<Measurements>& series, const std::vector<std::string>& names);

// Several series as one campaign in one frame, rows in order (the first
// series' sigma_reference). Throws std::invalid_argument "measurements: ..." when they
// measure different things (positions, poses) or only some give standard deviations.
Measurements joined_series(const std::vector<Measurements>& series);

// The median of every position sigma coordinate (Measurements::sigma_reference); 0 without sigmas.
double median_position_sigma(const Measurements& m);

// CSV (docs/calibration.md): a header line, then one row per pose:
// q1..qn, x, y, z [, rx, ry, rz]. The header decides position or pose.
// Joint values outside the limits are accepted with a warning in `warnings`.
Measurements read_measurements(const std::string& path, const ChainModel& model, std::vector<std::string>* warnings);
// Joint configurations only (q1..qn), e.g. planned poses.
std::vector<Eigen::VectorXd> read_configurations(const std::string& path, const ChainModel& model);
void write_measurements(const std::string& path, const ChainModel& model, const Measurements& m);
void write_configurations(const std::string& path, const ChainModel& model, const std::vector<Eigen::VectorXd>& qs);

// A CSV whose header is exactly `columns` (names and order), one row of finite
// numbers per line after it (blank lines skipped). Throws MeasurementFileError
// "FILE:LINE:COLUMN: column: reason" for another header, a short or long row,
// a cell that is not a number, or no rows.
std::vector<Eigen::VectorXd> read_rows(const std::string& path, const std::vector<std::string>& columns);
// "q1", ..., "qn".
std::vector<std::string> joint_columns(const ChainModel& model);

// The joint-name header of a CSV: "q1,q2,...,qn".
std::string joint_header(const ChainModel& model);
// Shortest text that reads back to the same double.
std::string number_text(double value);

}  // namespace kinegen
