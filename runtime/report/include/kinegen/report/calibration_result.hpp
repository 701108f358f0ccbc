// One calibration result, one schema: what every calibrate mode (an instrument
// in the world frame, sensor frames, fixed points, the arm's cameras with a
// board or natural features, a tree's loop from target poses or from pixels)
// says, as JSON and as text, with the same keys for the same things: the
// parameters (estimate, standard deviation, unit), those held and eliminated
// with their rules, the joint terms, the prior, the mounts and points
// identified with the arm, the residuals, how the solve ended, the outputs and
// the units. What only one mode has goes in its own section ("fixed_points",
// "cameras", "loop"). docs/calibration-json.md describes it;
// docs/schema/calibration-result.schema.json checks it (test CalibrationSchema.*).
// The modes' builders: calibration_modes.hpp and loop_result.hpp.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"

namespace kinegen::report {

// The "schema" and "schema_version" of every calibrate --json.
inline constexpr const char* kCalibrationSchema = "kinegen-calibration-result";
inline constexpr int kCalibrationSchemaVersion = 1;

// A frame identified with the arm: a sensor's frame, a camera's mount, a target's pose.
struct IdentifiedMount {
  std::string kind;                                        // "sensor-frame", "camera" or "target"
  std::string name;                                        // the series' file, the camera, the board
  std::string parent;                                      // the frame it is given in: "world", "tool" or a link's name
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // parent_from_mount
  Eigen::Matrix<double, 6, 1> stddev = Eigen::Matrix<double, 6, 1>::Zero();  // rotation vector (rad), then translation
  std::size_t rows = 0;                                                      // the rows measured in it (0: not said)
  double rms_after = -1;                                                     // their residual RMS at the solution (< 0: not said)
};

// A point identified with the arm: a fixed point in the world, or a point
// measured on the tool link (several points per pose) in the last link's frame.
struct IdentifiedPoint {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), stddev = Eigen::Vector3d::Zero();
  std::size_t rows = 0;
  double spread_rms = -1;        // the calibrated arm's tool points about it (< 0: not said)
  std::string parent = "world";  // the frame it is given in: "world" or "last link"
  // Its rows' residual RMS, the nominal arm (its offset and frames fitted alone)
  // and at the solution, and the level that weighted them (< 0, 0: not said).
  double rms_before = -1, rms_after = -1, estimated_sigma = 0;
};

struct CalibrationSummary {
  const CalibrationResult* result = nullptr;  // the arm's (or loop's) solve
  std::string robot;
  CalibrationKind mode = CalibrationKind::Instrument;
  std::string length_unit = "m";
  bool pixels = false;               // the residuals are in pixels (units.pixels)
  std::string measurement;           // "position", "pose", "contacts", "pixels", "target poses"
  std::size_t measurements = 0;      // rows, contacts, camera views or target poses
  std::vector<std::string> sources;  // the files (or patterns) they came from
  CalibrationMethod method = CalibrationMethod::LevenbergMarquardt;
  RobustLoss loss = RobustLoss::None;
  // What the residuals are (e.g. "position residual RMS"), in which unit, before and after.
  std::string residual, residual_note, residual_unit;
  double rms_before = 0, rms_after = 0;
  // Error frame k in words (a loop's frames: what each is in the tree); empty: not said.
  std::function<std::string(int)> describe_frame;
  std::vector<IdentifiedMount> mounts;
  std::vector<IdentifiedPoint> points;
  // The rows were weighted per point (points' estimated_sigma) instead of by one
  // level for the arm (pose_weights {mode: "estimated", per_point: true}).
  bool weights_per_point = false;
  // (key, path) of the files written: "calibrated_robot" and "report" always (empty: none), then the mode's.
  std::vector<std::pair<std::string, std::string>> outputs = {{"calibrated_robot", ""}, {"report", ""}};
  std::vector<std::string> notes, warnings;
  std::string header;  // the text's first line(s)
  // The mode's own sections (key, JSON) and their lines in the text (after the mounts and points).
  std::vector<std::pair<std::string, nlohmann::ordered_json>> sections;
  std::string details_text;
};

// The parts every summary starts from: the robot and its unit, the result, its residuals (rms_before/after).
CalibrationSummary summary_of(const ChainModel& model, CalibrationKind mode, const CalibrationResult& result);
// Sets output `key` ("calibrated_robot", "report", "cameras", "sensor_frames", "tool_points") to `path`.
void set_output(CalibrationSummary& s, const std::string& key, const std::string& path);

nlohmann::ordered_json calibration_json(const CalibrationSummary& s);
// The text of the same (the notes and warnings are the caller's to print: stderr).
std::string calibration_text(const CalibrationSummary& s);

// Parts, also for the reports: the joint terms' lines, the pose weights' line
// (empty unless estimated), the relevance prior's JSON ({"kind": "none"} without one) and line.
std::string joint_terms_text(const CalibrationResult& r);
std::string pose_weights_text(const CalibrationResult& r, const std::string& length_unit);
nlohmann::ordered_json prior_json(const CalibrationResult& r);
std::string prior_text(const CalibrationResult& r);

}  // namespace kinegen::report
