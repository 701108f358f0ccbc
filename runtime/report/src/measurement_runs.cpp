// calibrate --measurements: in the world frame, in sensor frames, several points per pose (calibration_runs.hpp).
#include <fmt/format.h>

#include <optional>

#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/calibration/sensor_frame_file.hpp"
#include "kinegen/calibration/tool_point_file.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/measurement_series.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/calibration_runs.hpp"
#include "kinegen/report/cross_validation.hpp"
#include "run_parts.hpp"

namespace kinegen::report {

namespace {

std::vector<Eigen::VectorXd> rows_of(const std::vector<Measurements>& series) {
  std::vector<Eigen::VectorXd> rows;
  for (const Measurements& m : series) rows.insert(rows.end(), m.q.begin(), m.q.end());
  return rows;
}

std::string loss_note(const LossSelection& losses) {
  return std::string("loss ") + to_string(losses.chosen) + ", chosen by holding each session out in turn (" + losses.rule + ")";
}

// The options as given; with --loss auto, checked as a robust loss (huber) before any solve.
CalibrationOptions loss_checked(const MeasurementCalibration& in) {
  CalibrationOptions options = in.options;
  if (!in.choose_loss) return options;
  if (options.method == CalibrationMethod::Linear)
    throw std::invalid_argument("loss: auto compares robust losses, which need method lm; got method linear");
  if (options.terms != JointTermSet::None) {
    throw std::invalid_argument(std::string("loss: auto compares robust losses, which take no joint terms; got terms ") +
                                to_string(options.terms));
  }
  options.loss = RobustLoss::Huber;
  return options;
}

CalibrationRun in_world_frame(const Robot& robot, const MeasurementCalibration& in) {
  const ChainModel& model = robot.model();
  ReadMessages read;
  const std::vector<Measurements> series = read_measurement_series(model, in.files, in.format, &read, in.name);
  const Measurements m = joined_series(series, in.name);
  const std::string sources = joined_names(in.files);
  CalibrationOptions options = loss_checked(in);
  check_parameters(model, CalibrationKind::Instrument, m.kind, options);
  check_writable({in.out});
  std::optional<Measurements> validation;
  if (!in.validation.empty())
    validation = joined_series(read_measurement_series(model, {in.validation}, in.format, &read, in.name), in.name);
  std::optional<LossSelection> losses;
  if (in.choose_loss) losses = choose_loss_by_sessions(robot, series, in.files, options), options.loss = losses->chosen;
  const CalibrationResult r = calibrate(robot, m, options);
  std::optional<SessionCrossValidation> cv;
  if (in.cross_validate) cv = cross_validate_sessions(robot, series, in.files, options, SessionFrame::World);
  std::vector<std::string> warnings = read.warnings;
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  const CalibrationMethod method = options.method;
  const RobustLoss loss = options.loss;
  // Checked to reproduce the fit on these rows before anything is written.
  const std::string text =
      in.out.empty()
          ? ""
          : calibrated_file_text(robot, r, m.q, in.out,
                                 fmt::format("{} {} measurements from {}, method {}, loss {}, residual RMS {:.4g} -> {:.4g} {}",
                                             m.size(), to_string(m.kind), sources, to_string(method), to_string(loss),
                                             r.rms_before, r.rms_after, to_string(model.length_unit)));
  CalibrationRun run;
  if (!in.report.empty()) {
    CalibrationReport info{sources, fmt::format("{}, loss {}", to_string(method), to_string(loss)),
                           validation ? &*validation : nullptr, in.validation, read.notes};
    info.notes.insert(info.notes.end(), warnings.begin(), warnings.end());
    if (losses) info.notes.push_back(loss_note(*losses));
    if (cv) info.notes.insert(info.notes.end(), cv->warnings.begin(), cv->warnings.end()), info.cross_validation = &*cv;
    run.report_missing = write_calibration_report(in.report, robot, m, r, info);
  }
  if (!in.out.empty()) write_file_atomically(in.out, text);
  CalibrationSummary s = instrument_summary(model, m, r, method, loss, in.files);
  set_output(s, "calibrated_robot", in.out);
  set_output(s, "report", in.report);
  s.notes = read.notes;
  s.warnings = warnings;
  if (losses) add_loss_selection(s, *losses);
  if (cv) add_cross_validation(s, *cv);
  finish(run, s);
  for (const PoorlyObservable& p : r.poorly_observable) {
    run.details.push_back(fmt::format("  {:<8} poorly observable: variance inflated {}x by correlation", p.name,
                                      number_text(p.variance_inflation)));
  }
  return run;
}

CalibrationRun in_sensor_frames(const Robot& robot, const MeasurementCalibration& in) {
  const ChainModel& model = robot.model();
  ReadMessages read;
  const std::vector<Measurements> series = read_measurement_series(model, in.files, in.format, &read, in.name);
  std::optional<Measurements> validation;
  if (!in.validation.empty()) validation = read_measurement_series(model, {in.validation}, in.format, &read, in.name).front();
  check_writable({in.out, in.frames_out});
  CalibrationOptions options = loss_checked(in);
  check_parameters(model, CalibrationKind::SensorFrames, series.front().kind, options);
  std::optional<LossSelection> losses;
  if (in.choose_loss) {
    losses = choose_loss_by_sessions(robot, series, in.files, options, SessionFrame::Sensor);
    options.loss = losses->chosen;
  }
  const SeriesCalibration c = calibrate_with_sensor_frames(robot, series, options);
  std::optional<SessionCrossValidation> cv;
  if (in.cross_validate) cv = cross_validate_sessions(robot, series, in.files, options, SessionFrame::Sensor);
  // Every series in the world frame through its identified frame (for the report).
  std::vector<Measurements> in_world;
  for (std::size_t s = 0; s < series.size(); ++s) in_world.push_back(to_world(series[s], c.frames[s].world_from_sensor));
  // The file is checked to reproduce the fit on every row before anything is written.
  const std::string text = in.out.empty()
                               ? ""
                               : calibrated_file_text(robot, c.arm, rows_of(series), in.out,
                                                      fmt::format("{} series in the sensor's frame, residual RMS {:.4g} {}",
                                                                  series.size(), c.arm.rms_after, to_string(model.length_unit)));
  CalibrationRun run;
  if (!in.report.empty()) {
    // The registration baseline through its own frames (the same frame as the calibration's for the held-out rows).
    std::vector<Measurements> registered = series;
    std::optional<Measurements> registered_validation = validation;
    if (c.registration_frames.size() == series.size()) {
      for (std::size_t s = 0; s < series.size(); ++s) registered[s] = to_world(series[s], c.registration_frames[s]);
      if (validation) registered_validation = to_world(*validation, c.registration_frames.front());
    }
    const Measurements registered_fit = joined_series(registered, in.name);
    if (validation) validation = to_world(*validation, c.frames.front().world_from_sensor);
    std::vector<std::string> notes = read.notes;
    notes.insert(notes.end(), read.warnings.begin(), read.warnings.end());
    notes.push_back(
        fmt::format("{} sensor frame(s) identified with the arm; positions shown in the robot's world frame", series.size()));
    notes.insert(notes.end(), c.arm.warnings.begin(), c.arm.warnings.end());
    if (cv) notes.insert(notes.end(), cv->warnings.begin(), cv->warnings.end());
    if (losses) notes.push_back(loss_note(*losses));
    run.report_missing = write_calibration_report(
        in.report, robot, joined_series(in_world, in.name), c.arm,
        {joined_names(in.files),
         options.loss == RobustLoss::None ? std::string("lm, sensor frames")
                                          : fmt::format("lm, sensor frames, loss {}", to_string(options.loss)),
         validation ? &*validation : nullptr, in.validation, notes, 1e-4, cv ? &*cv : nullptr, &registered_fit,
         registered_validation ? &*registered_validation : nullptr});
  }
  if (!in.out.empty()) write_file_atomically(in.out, text);
  if (!in.frames_out.empty()) write_sensor_frames(in.frames_out, model, in.files, c);
  CalibrationSummary s = sensor_frames_summary(model, series, in.files, c);
  s.loss = options.loss;
  set_output(s, "calibrated_robot", in.out);
  set_output(s, "report", in.report);
  set_output(s, "sensor_frames", in.frames_out);
  with_read_messages(s, read);
  if (cv) add_cross_validation(s, *cv);
  if (losses) add_loss_selection(s, *losses);
  finish(run, s);
  return run;
}

CalibrationRun with_point_series(const Robot& robot, const MeasurementCalibration& in) {
  const ChainModel& model = robot.model();
  const TrackerFormat format = read_tracker_format(in.format, model);
  ReadMessages read;
  const PointSeries series = read_point_series(model, in.files, format, &read, in.name);
  check_writable({in.out, in.frames_out, in.points_out});
  check_parameters(model, in.sensor ? CalibrationKind::SensorFrames : CalibrationKind::Instrument, Measurement::Pose, in.options);
  std::optional<SessionCrossValidation> cv;  // first: it refuses a single session before any solve
  if (in.cross_validate) {
    cv = cross_validate_point_sessions(robot, series, in.files, in.options, in.sensor ? SessionFrame::Sensor : SessionFrame::World);
    for (const auto& columns : format.positions) cv->points.push_back(columns[0] + "," + columns[1] + "," + columns[2]);
  }
  const ToolPointsCalibration c = calibrate_tool_points(robot, series, in.sensor, in.options);
  std::vector<Eigen::VectorXd> rows;  // the file is checked to reproduce the arm on every row before anything is written
  for (const auto& s : series) {
    const std::vector<Eigen::VectorXd> more = rows_of(s);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  const std::string text =
      in.out.empty()
          ? ""
          : calibrated_file_text(robot, c.arm, rows, in.out,
                                 fmt::format("{} points per pose ({} frame), residual RMS {:.4g} {}; the points: {}",
                                             c.points.size(), in.sensor ? "sensor" : "world", c.arm.rms_after,
                                             to_string(model.length_unit), in.points_out.empty() ? "not written" : in.points_out));
  if (!in.out.empty()) write_file_atomically(in.out, text);
  if (!in.points_out.empty()) write_tool_points(in.points_out, model, format.positions, c);
  if (!in.frames_out.empty()) write_sensor_frames(in.frames_out, model, in.files, {c.arm, c.frames, c.registration_frames});
  CalibrationSummary s = tool_points_summary(model, format.positions, in.files, c);
  set_output(s, "calibrated_robot", in.out);
  set_output(s, "sensor_frames", in.frames_out);
  set_output(s, "tool_points", in.points_out);
  with_read_messages(s, read);
  if (cv) add_cross_validation(s, *cv);
  CalibrationRun run;
  finish(run, s);
  return run;
}

}  // namespace

bool gives_point_series(const std::string& format, const ChainModel& model) {
  return !format.empty() && !read_tracker_format(format, model).positions.empty();
}

CalibrationRun calibrate_measurements(const Robot& robot, const MeasurementCalibration& in) {
  if (in.choose_loss && gives_point_series(in.format, robot.model())) {
    throw std::invalid_argument("loss: auto is for one point per pose (the solve of several points per pose has no robust loss)");
  }
  if (gives_point_series(in.format, robot.model())) return with_point_series(robot, in);
  return in.sensor ? in_sensor_frames(robot, in) : in_world_frame(robot, in);
}

}  // namespace kinegen::report
