// The calibrate modes as whole workflows, for the CLI (and any caller that has
// files): read the inputs, check that the outputs can be written, solve, write
// the calibrated robot file (checked to reproduce the fit first), the HTML
// report and the mode's own files, and hand back the answer in the one schema
// (calibration_result.hpp) as JSON and as text. Nothing is written when
// anything is refused. Bad input: std::invalid_argument (a leading
// "parameters: ", "fix: ", "pose_weights: " names the option, as
// CalibrationOptions::validate does), FileError, OutputError.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/point_file.hpp"

namespace kinegen::report {

// A calibration's answer: stdout's JSON or text; the notes and warnings for
// standard error with the text (the JSON holds them); the figures gnuplot could
// not draw (report_missing); the poorly observable parameters in words (details).
struct CalibrationRun {
  nlohmann::ordered_json json;
  std::string text;
  std::vector<std::string> notes, warnings, report_missing, details;
};

// The parameters chosen in `options` (level, names, fixed) checked for this
// chain and kind before any solve: std::invalid_argument "parameters: ..." or "fix: ...".
void check_parameters(const ChainModel& model, CalibrationKind kind, Measurement measurement, const CalibrationOptions& options);

// Measurement files (calibrate --measurements ...): in the world frame, in one
// sensor frame per file (`sensor`), or with a `format` of several points per
// pose (gives_point_series), in either frame.
struct MeasurementCalibration {
  std::vector<std::string> files;  // one series per file
  std::string format;              // a tracker format file, or "" (docs/calibration.md)
  std::string validation;          // held-out measurements for the report (not with several points per pose)
  bool sensor = false;
  CalibrationOptions options;
  // Outputs ("": none): the calibrated robot file, the report's directory, the
  // sensor frames (with `sensor`), each point on the last link (several points per pose).
  std::string out, report, frames_out, points_out;
  std::string name = "measurements";  // how messages name the files (the CLI: "--measurements")
  // Each file held out in turn at every level (cross_validation.hpp; with several points per pose,
  // each point scored too): the table, warnings and recommendation in the answer and the report.
  bool cross_validate = false;
  // calibrate --loss auto (world frame, two files or more): the robust loss chosen by holding each file out in
  // turn (choose_loss_by_sessions; options.loss is replaced), then the calibration on every file with it.
  bool choose_loss = false;
};
CalibrationRun calibrate_measurements(const Robot& robot, const MeasurementCalibration& in);

// Whether a tracker format file gives several points per pose (its `positions`; "" gives none).
bool gives_point_series(const std::string& format, const ChainModel& model);

// Contacts at fixed points of unknown position (calibrate --points) and known distances between them.
struct FixedPointCalibration {
  std::string points;  // the contacts file (q1..qn,point)
  std::vector<KnownDistance> distances;
  CalibrationOptions options;
  std::string out, report;
  std::string distance_name = "distance ";  // how messages name a distance (the CLI: "--distance ")
  bool cross_validate = false;              // each placement (points joined by distances) held out in turn
};
CalibrationRun calibrate_fixed_points(const Robot& robot, const FixedPointCalibration& in);

// A loop of a tree from target poses (calibrate ROBOT.urdf --loop A:B
// --target-poses FILE): its outputs checked before the solve, written after it
// (loop_result.hpp); the JSON says which code evaluated the loop ("backend").
struct LoopCalibrationRun {
  const TreeModel& tree;
  const TreeChain& loop;
  const Measurements& poses;
  std::string source;  // where the poses came from
  CalibrationOptions options;
  std::string out, report;
};
CalibrationRun calibrate_loop_poses(const LoopCalibrationRun& in);

}  // namespace kinegen::report
