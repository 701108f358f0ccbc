#include "tool_point_commands.hpp"

#include <fmt/format.h>

#include <iostream>
#include <utility>

#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/sensor_frame_file.hpp"
#include "kinegen/calibration/tool_point_file.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "arguments.hpp"
#include "sensor_frame_commands.hpp"

namespace kinegen::cli {

bool gives_tool_points(const std::string& format, const ChainModel& model) {
  return !format.empty() && !read_tracker_format(format, model).positions.empty();
}

namespace {

std::string columns_of(const std::array<std::string, 3>& c) { return c[0] + "," + c[1] + "," + c[2]; }

// Every file's points (read_tracker_points), a measurement repeated in another file refused per point.
PointSeries read_points(const ChainModel& model, const std::vector<std::string>& files, const TrackerFormat& format,
                        ReadMessages& read) {
  check_distinct_files(files);
  PointSeries series;
  for (const std::string& file : files) series.push_back(read_tracker_points(file, model, format, &read.notes));
  for (std::size_t p = 0; p < format.positions.size(); ++p) {
    std::vector<Measurements> same;
    for (const auto& s : series) same.push_back(s[p]);
    if (const std::string problem = repeated_series_problem(same, files); !problem.empty()) {
      throw UsageError("--measurements: point " + columns_of(format.positions[p]) + ": " + problem);
    }
  }
  return series;
}

// The answer (report/calibration_result.hpp: the one schema), as JSON or text.
void print_calibration(const ChainModel& model, const ToolPointInputs& in, const TrackerFormat& format, const ToolPointsCalibration& c,
                       const ReadMessages& read, bool as_json) {
  report::CalibrationSummary s = report::tool_points_summary(model, format.positions, in.files, c);
  report::set_output(s, "calibrated_robot", in.out);
  report::set_output(s, "sensor_frames", in.frames_out);
  report::set_output(s, "tool_points", in.points_out);
  if (!as_json) print_read_messages(read);
  print_calibration_summary(std::move(s), read, as_json);
}

}  // namespace

int calibrate_with_tool_points(const Robot& robot, const ToolPointInputs& in, bool as_json) {
  const ChainModel& model = robot.model();
  const TrackerFormat format = read_tracker_format(in.format, model);
  ReadMessages read;
  const PointSeries series = read_points(model, in.files, format, read);
  check_writable({in.out, in.frames_out, in.points_out});
  CalibrationOptions options;
  options.pose_weights = in.pose_weights;
  ToolPointsCalibration c;
  try {
    c = calibrate_tool_points(robot, series, in.sensor, options);
  } catch (const std::invalid_argument& e) {
    throw option_error(e, {{"pose_weights", "--pose-weights"}});
  }
  std::vector<Eigen::VectorXd> rows;  // the file is checked to reproduce the arm on every row before anything is written
  for (const auto& s : series) {
    for (const Measurements& m : s) rows.insert(rows.end(), m.q.begin(), m.q.end());
  }
  const std::string text = in.out.empty() ? "" : calibrated_file_text(robot, c.arm, rows, in.out,
      fmt::format("{} points per pose ({} frame), residual RMS {:.4g} {}; the points: {}", c.points.size(),
                  in.sensor ? "sensor" : "world", c.arm.rms_after, to_string(model.length_unit),
                  in.points_out.empty() ? "not written" : in.points_out));
  if (!in.out.empty()) write_file_atomically(in.out, text);
  if (!in.points_out.empty()) write_tool_points(in.points_out, model, format.positions, c);
  if (!in.frames_out.empty()) write_sensor_frames(in.frames_out, model, in.files, {c.arm, c.frames});
  print_calibration(model, in, format, c, read, as_json);
  return 0;
}

namespace {

// Point p's rows moved so that point 0's errors give point p's distances (for
// the statistics of every point together: position_errors takes one arm).
Measurements as_point_zero(const Robot& robot, const Measurements& m, const Eigen::VectorXd& eps_p, const Eigen::VectorXd& eps_0) {
  Measurements out = m;
  for (std::size_t k = 0; k < m.size(); ++k) {
    out.position[k] += robot.fk_errors(m.q[k], eps_0).translation() - robot.fk_errors(m.q[k], eps_p).translation();
  }
  return out;
}

struct Scores {
  std::vector<ErrorStatistics> points;
  ErrorStatistics all;
};

Scores scores(const Robot& robot, const std::vector<Measurements>& world, const std::vector<Eigen::Vector3d>& offsets) {
  Scores s;
  std::vector<Measurements> moved;
  const Eigen::VectorXd eps_0 = point_errors(robot.model(), {}, offsets[0]);
  for (std::size_t p = 0; p < world.size(); ++p) {
    const Eigen::VectorXd eps = point_errors(robot.model(), {}, offsets[p]);
    s.points.push_back(position_errors(robot, eps, world[p]));
    moved.push_back(as_point_zero(robot, world[p], eps, eps_0));
  }
  s.all = position_errors(robot, eps_0, joined(moved));
  return s;
}

std::vector<Measurements> through(const std::vector<Measurements>& rows, const Eigen::Isometry3d& world_from_sensor) {
  std::vector<Measurements> out;
  for (const Measurements& m : rows) out.push_back(to_world(m, world_from_sensor));
  return out;
}

}  // namespace

int validate_with_tool_points(const Robot& nominal, const Robot& calibrated, const ToolPointValidation& v, bool as_json) {
  const ChainModel& model = nominal.model();
  if (v.points.empty()) throw UsageError("a --format with several points per pose (positions): give --tool-points (written by calibrate --tool-points-out)");
  const TrackerFormat format = read_tracker_format(v.format, model);
  ReadMessages read;
  const PointSeries rows = read_points(model, {v.measurements}, format, read);
  const std::vector<Eigen::Vector3d> offsets = read_tool_points(v.points, model);
  if (offsets.size() != format.positions.size()) {
    throw UsageError(fmt::format("--tool-points: {} has {} points, the format {}", v.points, offsets.size(), format.positions.size()));
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  const bool sensor = v.sensor || !v.frames.empty();
  const PointFit fit = fit_tool_points(nominal, zero, rows, sensor);  // the nominal arm's best offsets (and frame) on these rows
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  if (!v.frames.empty()) {
    const auto frames = read_sensor_frames(v.frames);
    if (v.series < 0 || v.series >= static_cast<int>(frames.size())) throw UsageError(fmt::format("--series: {} has frames 0 to {}", v.frames, frames.size() - 1));
    frame = frames[v.series];
  } else if (sensor) {
    std::vector<Eigen::Vector3d> world, measured;  // the calibrated arm's points registered in closed form
    for (std::size_t p = 0; p < offsets.size(); ++p) {
      for (std::size_t k = 0; k < rows[0][p].size(); ++k) {
        world.push_back(calibrated.fk_errors(rows[0][p].q[k], point_errors(model, zero, offsets[p])).translation());
        measured.push_back(rows[0][p].position[k]);
      }
    }
    frame = register_points(world, measured);
  }
  const Scores a = scores(nominal, through(rows[0], fit.world_from_sensor[0]), fit.offsets);
  const Scores b = scores(calibrated, through(rows[0], frame), offsets);
  const std::string unit = to_string(model.length_unit);
  if (as_json) {
    json points = json::array();
    for (std::size_t p = 0; p < offsets.size(); ++p) {
      points.push_back({{"columns", format.positions[p]}, {"poses", rows[0][p].size()}, {"nominal", a.points[p]}, {"calibrated", b.points[p]},
                        {"improvement_rms", a.points[p].rms / b.points[p].rms}});
    }
    std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"measurements", joined(rows[0]).size()},
                      {"points", points}, {"nominal", a.all}, {"calibrated", b.all}, {"improvement_rms", a.all.rms / b.all.rms},
                      {"notes", read.notes}}
                     .dump(2)
              << "\n";
    return 0;
  }
  print_read_messages(read);
  std::cout << fmt::format("{}: position error of {} points per pose ({}; the nominal arm with offsets{} fitted on these rows)\n",
                           model.name, offsets.size(), unit, sensor ? " and frame" : "");
  std::cout << fmt::format("  {:<24} {:>6} {:>10} {:>10} {:>10} {:>10}\n", "", "rows", "rms", "mean", "p95", "max");
  auto line = [&](const std::string& name, std::size_t n, const ErrorStatistics& e) {
    std::cout << fmt::format("  {:<24} {:>6} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g}\n", name, n, e.rms, e.mean, e.p95, e.max);
  };
  for (std::size_t p = 0; p < offsets.size(); ++p) {
    line(fmt::format("point {} nominal", p + 1), rows[0][p].size(), a.points[p]);
    line(fmt::format("point {} calibrated", p + 1), rows[0][p].size(), b.points[p]);
  }
  line("all nominal", joined(rows[0]).size(), a.all);
  line("all calibrated", joined(rows[0]).size(), b.all);
  std::cout << fmt::format("calibration {} the RMS error of every point together {:.3g}x\n", a.all.rms >= b.all.rms ? "reduces" : "INCREASES",
                           a.all.rms >= b.all.rms ? a.all.rms / std::max(b.all.rms, 1e-300) : b.all.rms / std::max(a.all.rms, 1e-300));
  return 0;
}

std::string simulated_markers_csv(const Robot& robot, const Eigen::VectorXd& truth, const std::vector<Eigen::VectorXd>& qs,
                                  const std::vector<std::string>& markers, double noise, double hidden, std::mt19937_64& rng) {
  const ChainModel& model = robot.model();
  std::vector<Eigen::Vector3d> offsets;
  for (const std::string& m : markers) {
    const std::vector<double> v = parse_numbers(m, 3, "--marker");
    offsets.emplace_back(v[0], v[1], v[2]);
    check_target_range(offsets.back(), Eigen::Vector3d::Zero(), model, "--marker");
  }
  std::string text = joint_header(model);
  for (std::size_t p = 1; p <= offsets.size(); ++p) text += fmt::format(",x{0},y{0},z{0}", p);
  text += "\n";
  for (const Eigen::VectorXd& q : qs) {
    // One pose at a time, so that each row holds every point it sees.
    const std::vector<Measurements> row = simulate_tool_points(robot, truth, offsets, {q}, noise, hidden, rng);
    for (int i = 0; i < model.dof(); ++i) text += (i ? "," : "") + number_text(q[i]);
    for (const Measurements& m : row) {
      if (m.size() == 0) {
        text += ",,,";
        continue;
      }
      for (int c = 0; c < 3; ++c) text += "," + number_text(m.position[0][c]);
    }
    text += "\n";
  }
  return text;
}

}  // namespace kinegen::cli
