#include "sensor_frame_commands.hpp"

#include <optional>

#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/cross_validation.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <utility>

#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/sensor_frame_file.hpp"
#include "kinegen/core/atomic_file.hpp"

namespace kinegen::cli {

void print_read_messages(const ReadMessages& messages) {
  for (const auto& n : messages.notes) std::cerr << "note: " << n << "\n";
  for (const auto& w : messages.warnings) std::cerr << "warning: " << w << "\n";
}

void print_calibration_summary(report::CalibrationSummary s, const ReadMessages& read, bool as_json) {
  const std::vector<std::string> solve = s.warnings;  // summary_of: the result's
  s.notes = read.notes;
  s.warnings = read.warnings;
  s.warnings.insert(s.warnings.end(), solve.begin(), solve.end());
  if (as_json) {
    std::cout << report::calibration_json(s).dump(2) << "\n";
    return;
  }
  for (const auto& w : solve) std::cerr << "warning: " << w << "\n";
  std::cout << report::calibration_text(s);
}

void check_distinct_files(const std::vector<std::string>& files) {
  for (std::size_t i = 0; i < files.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (files[i] == files[j] || std::filesystem::equivalent(files[i], files[j], ec)) {
        throw UsageError(fmt::format("--measurements '{}' and '{}' are the same file: its rows would count twice (and shrink the "
                                     "standard deviations)", files[j], files[i]));
      }
    }
  }
}

std::vector<Measurements> read_series(const ChainModel& model, const std::vector<std::string>& files,
                                      const std::string& format, ReadMessages* messages) {
  check_distinct_files(files);
  std::vector<Measurements> series;
  const std::optional<TrackerFormat> f = format.empty() ? std::nullopt : std::optional(read_tracker_format(format, model));
  for (const std::string& file : files) {
    series.push_back(f ? read_tracker_measurements(file, model, *f, messages ? &messages->notes : nullptr)
                       : read_measurements(file, model, messages ? &messages->warnings : nullptr));
  }
  if (const std::string problem = repeated_series_problem(series, files); !problem.empty()) throw UsageError("--measurements: " + problem);
  return series;
}

namespace {

// The answer (report/calibration_result.hpp: the one schema), as JSON or text.
void print(const ChainModel& model, const std::vector<Measurements>& series, const SensorFrameOutputs& o, const SeriesCalibration& c,
           const ReadMessages& read, bool as_json, const SessionCrossValidation* cv) {
  report::CalibrationSummary s = report::sensor_frames_summary(model, series, o.files, c);
  if (cv) report::add_cross_validation(s, *cv);
  report::set_output(s, "calibrated_robot", o.out);
  report::set_output(s, "report", o.report);
  report::set_output(s, "sensor_frames", o.frames_out);
  print_calibration_summary(std::move(s), read, as_json);
}

}  // namespace

Measurements joined(const std::vector<Measurements>& series) {
  return usage_errors([&] { return joined_series(series); }, "--");
}

int calibrate_in_sensor_frames(const Robot& robot, const SensorFrameOutputs& o, bool as_json) {
  const ChainModel& model = robot.model();
  ReadMessages read;
  const std::vector<Measurements> series = read_series(model, o.files, o.format, &read);
  std::optional<Measurements> validation;
  if (!o.validation.empty()) validation = read_series(model, {o.validation}, o.format, &read).front();
  check_writable({o.out, o.frames_out});
  CalibrationOptions options;
  options.terms = o.terms;
  options.pose_weights = o.pose_weights;
  options.method = o.method;
  options.loss = o.loss;
  use_parameters(o.parameters, model, CalibrationKind::SensorFrames, series.front().kind, options);
  const SeriesCalibration c = usage_errors([&] { return calibrate_with_sensor_frames(robot, series, options); }, "", "",
                                            {{"pose_weights", "--pose-weights"}});
  std::optional<SessionCrossValidation> cv;
  if (o.cross_validate) cv = usage_errors([&] { return cross_validate_sessions(robot, series, o.files, options, SessionFrame::Sensor); }, "--");
  if (!as_json) print_read_messages(read);
  std::vector<std::string> notes = read.notes;
  notes.insert(notes.end(), read.warnings.begin(), read.warnings.end());
  // Every series in the world frame through its identified frame (for the report).
  std::vector<Measurements> in_world;
  for (std::size_t s = 0; s < series.size(); ++s) in_world.push_back(to_world(series[s], c.frames[s].world_from_sensor));
  const Measurements world = joined(in_world);
  std::vector<Eigen::VectorXd> rows;  // the file is checked to reproduce the fit on them before anything is written
  for (const Measurements& m : series) rows.insert(rows.end(), m.q.begin(), m.q.end());
  const std::string text = o.out.empty() ? "" : calibrated_file_text(robot, c.arm, rows, o.out,
      fmt::format("{} series in the sensor's frame, residual RMS {:.4g} {}", series.size(), c.arm.rms_after, to_string(model.length_unit)));
  if (!o.report.empty()) {
    if (validation) validation = to_world(*validation, c.frames.front().world_from_sensor);
    std::string sources;
    for (const auto& f : o.files) sources += (sources.empty() ? "" : ", ") + f;
    notes.push_back(fmt::format("{} sensor frame(s) identified with the arm; positions shown in the robot's world frame", series.size()));
    notes.insert(notes.end(), c.arm.warnings.begin(), c.arm.warnings.end());
    if (cv) notes.insert(notes.end(), cv->warnings.begin(), cv->warnings.end());
    for (const std::string& missing : report::write_calibration_report(o.report, robot, world, c.arm,
                                     {sources, "lm, sensor frames", validation ? &*validation : nullptr, o.validation, notes, 1e-4,
                                      cv ? &*cv : nullptr})) {
      std::cerr << "warning: report: " << missing << "\n";
    }
  }
  if (!o.out.empty()) write_file_atomically(o.out, text);
  if (!o.frames_out.empty()) write_sensor_frames(o.frames_out, model, o.files, c);
  print(model, series, o, c, read, as_json, cv ? &*cv : nullptr);
  return 0;
}

}  // namespace kinegen::cli
