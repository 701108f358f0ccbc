// calibrate --frame sensor and validate with sensor frames (sensor_frame_commands.cpp):
// measurements in the instrument's own frame, one frame per file.
#pragma once

#include <string>
#include <vector>

#include "cli.hpp"
#include "kinegen/calibration/sensor_frame_file.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "parameter_options.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/calibration_result.hpp"
#include "kinegen/io/tracker_file.hpp"

namespace kinegen::cli {

// What reading measurement files said: warnings (a joint value outside its
// limits) and notes (the columns a tracker format leaves unused).
struct ReadMessages {
  std::vector<std::string> warnings, notes;
};
// Prints them on standard error, "note: ..." then "warning: ...".
void print_read_messages(const ReadMessages& messages);
// A calibration's answer (report/calibration_result.hpp: the one schema) on
// standard output, as JSON or text, with the readers' notes and warnings before
// the solve's (in the JSON; the text's solve warnings on standard error).
void print_calibration_summary(report::CalibrationSummary s, const ReadMessages& read, bool as_json);

// The measurements of each file: through the --format file when given, else the
// CSV of docs/calibration.md. The same file given twice (by its identity) or a
// measurement repeated from an earlier file (repeated_series_problem) is refused.
// UsageError when two --measurements files are the same (by name or identity): its rows would count twice.
void check_distinct_files(const std::vector<std::string>& files);
std::vector<Measurements> read_series(const ChainModel& model, const std::vector<std::string>& files,
                                      const std::string& format, ReadMessages* messages);

// Measurements of several files in one frame, as one campaign (UsageError when
// they measure different things or only some give standard deviations).
Measurements joined(const std::vector<Measurements>& series);

// The non-geometric joint terms of a calibration (--terms) as text lines (as
// JSON: report::joint_terms_json).
std::string joint_terms_text(const CalibrationResult& r);
using report::joint_terms_json;
// The estimated pose weights (PoseWeights::Estimated) as a text line, nothing
// otherwise (as JSON: report::pose_weights_json).
std::string pose_weights_text(const CalibrationResult& r, const ChainModel& model);
using report::pose_weights_json;

struct SensorFrameOutputs {
  std::vector<std::string> files;  // one series per file
  std::string format, out, frames_out, report, validation;
  JointTermSet terms = JointTermSet::None;
  PoseWeights pose_weights = PoseWeights::Reach;
  // Refused by CalibrationOptions::validate unless lm without a loss (the frames are solved with the arm).
  CalibrationMethod method = CalibrationMethod::LevenbergMarquardt;
  RobustLoss loss = RobustLoss::None;
  ParameterOptions parameters;
  bool cross_validate = false;  // --cross-validate sessions: each file held out in turn
};

// Prints (text or JSON) and writes the calibration with one sensor frame per
// file: the calibrated robot file to `out`, the frames to `frames_out`, the
// report to `report` (held-out `validation` taken in the first series' frame).
int calibrate_in_sensor_frames(const Robot& robot, const SensorFrameOutputs& outputs, bool as_json);

}  // namespace kinegen::cli
