// The calibration report (`kinegen calibrate ... --report DIR`): report.html
// and report.json with the per-pose error before and after (plot), the error
// histogram, held-out validation when a validation set is given, the parameter
// table with standard deviations, the correlation matrix as an image, which
// parameters were eliminated and why, and ISO 9283 pose accuracy and
// repeatability where poses repeat. Plots by gnuplot.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/calibration/cross_validation.hpp"

namespace kinegen {
// ErrorStatistics in JSON (report.json, the CLI's --json): {rms, mean, p95, max}.
void to_json(nlohmann::ordered_json& j, const ErrorStatistics& s);
void from_json(const nlohmann::ordered_json& j, ErrorStatistics& s);
}  // namespace kinegen

namespace kinegen::report {

struct CalibrationReport {
  std::string sources;                       // the measurement files, for the title
  std::string method;                        // e.g. "lm, loss none"
  const Measurements* validation = nullptr;  // held-out measurements in the same frame, or none
  std::string validation_source;
  std::vector<std::string> notes;  // warnings and notes shown as a list
  // Measurements whose joint values agree within this are one commanded pose
  // for ISO 9283 (joint readings of one commanded UR10 pose differ by ~1e-5 rad).
  double repeat_tolerance = 1e-4;
  // calibrate --cross-validate sessions: its table and recommendation (report.json's "cross_validation"), or none.
  const SessionCrossValidation* cross_validation = nullptr;
  // The training and held-out rows as the registration baseline (result.registration)
  // sees them in the world frame, where that differs from `fit` and `validation`:
  // through its own sensor frames, at its own fixed points. nullptr: the same rows.
  const Measurements* registration_fit = nullptr;
  const Measurements* registration_validation = nullptr;
};

// The joint terms of a calibration as JSON (the cross-validation, the terms
// left out with their reasons, coefficients and standard deviations):
// report.json's "joint_terms" and the CLI's output.
nlohmann::ordered_json joint_terms_json(const CalibrationResult& r);

// How pose rows were weighted (PoseWeights): {"mode": "reach"} or, when
// estimated, the per-coordinate residual levels (position in the length unit,
// rotation in rad): report.json's "pose_weights" and the CLI's output.
nlohmann::ordered_json pose_weights_json(const CalibrationResult& r);

// Writes DIR/report.html, DIR/report.json and the plots (DIR is created), all
// of them or none. `fit` are the measurements the result was fitted to, in the
// robot's world frame. Throws OutputError when DIR cannot be written. Returns
// a note for each figure gnuplot could not draw (also listed in the report).
[[nodiscard]] std::vector<std::string> write_calibration_report(const std::string& dir, const Robot& robot, const Measurements& fit,
                                                                const CalibrationResult& result, const CalibrationReport& info);

}  // namespace kinegen::report
