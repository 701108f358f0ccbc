#include "sensor_frame_commands.hpp"

#include <optional>

#include "kinegen/report/calibration_report.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/sensor_frame_file.hpp"
#include "kinegen/core/atomic_file.hpp"

namespace kinegen::cli {

void print_read_messages(const ReadMessages& messages) {
  for (const auto& n : messages.notes) std::cerr << "note: " << n << "\n";
  for (const auto& w : messages.warnings) std::cerr << "warning: " << w << "\n";
}

std::vector<Measurements> read_series(const ChainModel& model, const std::vector<std::string>& files,
                                      const std::string& format, ReadMessages* messages) {
  for (std::size_t i = 0; i < files.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (files[i] == files[j] || std::filesystem::equivalent(files[i], files[j], ec)) {
        throw UsageError(fmt::format("--measurements '{}' and '{}' are the same file: its rows would count twice (and shrink the "
                                     "standard deviations)", files[j], files[i]));
      }
    }
  }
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

void print(const ChainModel& model, const std::vector<std::string>& files, const SeriesCalibration& c, const ReadMessages& read,
           bool as_json) {
  const std::string unit = to_string(model.length_unit);
  if (as_json) {
    json frames = json::array();
    for (std::size_t s = 0; s < c.frames.size(); ++s) {
      const SensorFrame& f = c.frames[s];
      frames.push_back({{"series", files[s]}, {"rows", f.rows}, {"rms_after", f.rms_after},
                        {"world_from_sensor", matrix_json(f.world_from_sensor.matrix().topRows(3))},
                        {"stddev", std::vector<double>(f.stddev.data(), f.stddev.data() + 6)}});
    }
    json parameters = json::array();
    for (int k : c.arm.identifiability.kept) {
      parameters.push_back({{"name", error_parameter_name(k)}, {"estimate", c.arm.errors[k]}, {"stddev", c.arm.stddev[k]},
                            {"unit", is_rotation_parameter(k) ? "rad" : unit}});
    }
    std::vector<std::string> warnings = read.warnings;
    warnings.insert(warnings.end(), c.arm.warnings.begin(), c.arm.warnings.end());
    std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"frame", "sensor"}, {"frames", frames},
                      {"identifiable", c.arm.identifiability.kept.size()}, {"rms_before", c.arm.rms_before},
                      {"rms_after", c.arm.rms_after}, {"sigma", c.arm.sigma}, {"converged", c.arm.converged()},
                      {"parameters", parameters}, {"joint_terms", joint_terms_json(c.arm)},
                      {"pose_weights", pose_weights_json(c.arm)}, {"notes", read.notes}, {"warnings", warnings}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << fmt::format("{}: {} series in the sensor's frame, {} identifiable arm parameters\n", model.name, c.frames.size(),
                           c.arm.identifiability.kept.size());
  for (std::size_t s = 0; s < c.frames.size(); ++s) {
    const SensorFrame& f = c.frames[s];
    const Eigen::Vector3d t = f.world_from_sensor.translation(), r = rpy_of(f.world_from_sensor.linear());
    std::cout << fmt::format("  sensor frame {} ({} rows): xyz ({:.4f}, {:.4f}, {:.4f}) +- ({:.2g}, {:.2g}, {:.2g}) {}, rpy "
                             "({:.6f}, {:.6f}, {:.6f}) rad, residual RMS {:.4g} {}\n",
                             files[s], f.rows, t.x(), t.y(), t.z(), f.stddev[3], f.stddev[4], f.stddev[5], unit, r.x(), r.y(),
                             r.z(), f.rms_after, unit);
  }
  for (int k : c.arm.identifiability.kept) {
    std::cout << fmt::format("  {:<8} {:>14.6g} +- {:<11.3g} {}\n", error_parameter_name(k), c.arm.errors[k], c.arm.stddev[k],
                             is_rotation_parameter(k) ? "rad" : unit);
  }
  std::cout << joint_terms_text(c.arm) << pose_weights_text(c.arm, model);
  std::cout << fmt::format("position residual RMS {:.4g} -> {:.4g} {} (the nominal arm in the identified frames first)\n",
                           c.arm.rms_before, c.arm.rms_after, unit);
  for (const auto& w : c.arm.warnings) std::cerr << "warning: " << w << "\n";
}

}  // namespace

Measurements joined(const std::vector<Measurements>& series) {
  Measurements all = series.front();
  for (std::size_t s = 1; s < series.size(); ++s) {
    if (series[s].kind != all.kind) throw UsageError("--measurements: every file must measure the same (positions or poses)");
    all.q.insert(all.q.end(), series[s].q.begin(), series[s].q.end());
    all.position.insert(all.position.end(), series[s].position.begin(), series[s].position.end());
    all.rotation.insert(all.rotation.end(), series[s].rotation.begin(), series[s].rotation.end());
    if (series[s].position_sigma.empty() != all.position_sigma.empty() || series[s].rotation_sigma.empty() != all.rotation_sigma.empty()) {
      throw UsageError("--measurements: either every file gives standard deviations or none does");
    }
    all.position_sigma.insert(all.position_sigma.end(), series[s].position_sigma.begin(), series[s].position_sigma.end());
    all.rotation_sigma.insert(all.rotation_sigma.end(), series[s].rotation_sigma.begin(), series[s].rotation_sigma.end());
  }
  return all;
}

std::string joint_terms_text(const CalibrationResult& r) {
  std::string text;
  for (const auto& c : r.term_selection) {
    text += fmt::format("  terms {:<22} cross-validated RMS {:.4g}{}\n", c.name, c.cv_rms, c.chosen ? "  (kept)" : "");
  }
  auto lines = [&](const char* name, const Eigen::VectorXd& v, const Eigen::VectorXd& sd) {
    for (int i = 0; i < v.size(); ++i) {
      if (sd.size() && sd[i] > 0) text += fmt::format("  {}_{:<5} {:>14.6g} +- {:.3g}\n", name, i + 1, v[i], sd[i]);
    }
  };
  lines("compliance", r.joint_terms.compliance, r.joint_terms_stddev.compliance);
  lines("sine", r.joint_terms.sine, r.joint_terms_stddev.sine);
  lines("cosine", r.joint_terms.cosine, r.joint_terms_stddev.cosine);
  // One line per reason: the terms it left out.
  for (std::size_t i = 0; i < r.terms_eliminated.size(); ++i) {
    const TermElimination& e = r.terms_eliminated[i];
    bool first = true;
    for (std::size_t j = 0; j < i && first; ++j) first = r.terms_eliminated[j].rule != e.rule;
    if (!first) continue;
    std::string names;
    for (const TermElimination& o : r.terms_eliminated) {
      if (o.rule != e.rule) continue;
      names += (names.empty() ? "" : ", ") + o.name;
      if (o.rule == "undetermined") names += fmt::format(" ({:.3g} +- {:.3g})", o.estimate, o.stddev);
    }
    text += fmt::format("  terms left out ({}: {}): {}\n", e.rule, e.explanation, names);
  }
  return text;
}

std::string pose_weights_text(const CalibrationResult& r, const ChainModel& model) {
  if (r.estimated_position_sigma <= 0) return "";
  return fmt::format("  pose rows weighted by their residual levels: position {:.4g} {}, rotation {:.4g} rad per coordinate\n",
                     r.estimated_position_sigma, to_string(model.length_unit), r.estimated_rotation_sigma);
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
  SeriesCalibration c;
  try {
    c = calibrate_with_sensor_frames(robot, series, options);
  } catch (const std::invalid_argument& e) {
    throw option_error(e, {{"pose_weights", "--pose-weights"}});
  }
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
    for (const std::string& missing : report::write_calibration_report(o.report, robot, world, c.arm,
                                     {sources, "lm, sensor frames", validation ? &*validation : nullptr, o.validation, notes})) {
      std::cerr << "warning: report: " << missing << "\n";
    }
  }
  if (!o.out.empty()) write_file_atomically(o.out, text);
  if (!o.frames_out.empty()) write_sensor_frames(o.frames_out, model, o.files, c);
  print(model, o.files, c, read, as_json);
  if (!as_json && !o.report.empty()) std::cout << "report written to " << o.report << "/report.html\n";
  return 0;
}

}  // namespace kinegen::cli
