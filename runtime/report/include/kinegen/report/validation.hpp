// What `kinegen validate` says of a calibration on held-out rows, in one
// schema for every kind of row: the position error statistics of the nominal
// arm, of the nominal arm with the calibration's registration (its base and
// tool fitted alone on its own training rows, when the file stores one) and of
// the calibrated arm; with several points per pose, the same for each point
// and for all of them together. As JSON (validation_json) and text
// (validation_text). The workflows read the files (io) and score the rows;
// bad input is std::invalid_argument ("tool_points: ...", "series: ...") or FileError.
// Fixed-point contacts (spreads, not errors) and a loop's target poses have
// their own: fixed_point_validation_* here, loop_result.hpp.
#pragma once

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/calibration/fixed_points.hpp"

namespace kinegen::report {

struct ValidationRow {
  std::string name;  // a point's columns ("x1,y1,z1"), or "all"
  std::size_t rows = 0;
  ErrorStatistics nominal, calibrated;
  std::optional<ErrorStatistics> registration;
};

struct ValidationSummary {
  std::string robot, length_unit;
  std::string count_key = "poses";    // what the rows are counted as in the JSON ("poses", "measurements")
  ValidationRow all;                  // every row together
  std::vector<ValidationRow> points;  // several points per pose: each point
  std::string header;                 // the text's first line
  std::vector<std::string> notes;     // the readers' notes (stderr with the text)
  std::string remark;                 // a text line under the table, or ""
};

// The arm of a stored registration (registration_of: total errors, as a
// calibrated file's `errors` are): the nominal chain of `nominal` (a calibrated
// file given as the robot has its errors taken out) with `registration`, at
// its nominal joints (no joint terms). Validate's registration row is this arm
// on the validated rows, without any fit on them.
std::unique_ptr<Robot> registration_arm(const ChainModel& nominal, const Eigen::VectorXd& registration);

nlohmann::ordered_json validation_json(const ValidationSummary& s);
std::string validation_text(const ValidationSummary& s);

// validate's rows of one point per pose from rows already read (Python's
// validate of a calibration; validate_measurements reads the files): the
// nominal arm, the registration's arm (registration_arm; none: no row) and the
// calibrated arm on `rows`. With `sensor` the rows are in a sensor's frame: the
// calibrated arm's through frames.calibrated and the registration's through
// frames.registration (a frames file's), each registered in closed form on the
// rows when not given (a new set-up); the nominal arm through its own best rigid fit.
struct RowFrames {
  const Eigen::Isometry3d* calibrated = nullptr;
  const Eigen::Isometry3d* registration = nullptr;
};
ValidationSummary validate_rows(const Robot& nominal, const Robot& calibrated, const Robot* registration,
                                const Measurements& rows, bool sensor, RowFrames frames = {});

// Held-out measurement rows (validate --measurements): one file, through a
// tracker `format` when given; with `sensor` or `frames` measured in a sensor's
// frame (the calibrated arm through frame `series` of the `frames` file, or one
// registered in closed form; the nominal arm through its own best rigid fit).
// A format of several points per pose needs `tool_points` (calibrate --tool-points-out).
struct MeasurementValidation {
  std::string measurements, format, frames, tool_points;
  std::string calibration;  // the calibrated file's name (for the remark when it stores no registration)
  int series = 0;
  bool sensor = false;
  std::string name = "measurements";  // how messages name the measurement file (the CLI: "--measurements")
};
ValidationSummary validate_measurements(const Robot& nominal, const Robot& calibrated, const MeasurementValidation& in);

// Contacts at fixed points: the spread of every point and the error of every
// known distance, for the nominal arm, the nominal arm with the registration the
// calibrated file stores (its tool point fitted alone on the calibration's own
// contacts; none when it stores none) and the calibrated arm.
struct FixedPointValidation {
  std::string robot, length_unit;
  PointContacts contacts;
  PointEvaluation nominal, calibrated;
  std::optional<PointEvaluation> registration;
};
FixedPointValidation validate_fixed_points(const Robot& nominal, const Robot& calibrated, const std::string& points,
                                           const std::vector<KnownDistance>& distances,
                                           const std::string& distance_name = "distance ");
// The same from contacts already read (Python's validate_points of a
// calibration), with the registration's arm (registration_arm; none: no row).
FixedPointValidation validate_contacts(const Robot& nominal, const Robot& calibrated, const Robot* registration,
                                       const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                                       const std::string& distance_name = "distance ");
nlohmann::ordered_json fixed_point_validation_json(const FixedPointValidation& v);
std::string fixed_point_validation_text(const FixedPointValidation& v);

}  // namespace kinegen::report
