// validate --measurements (validation.hpp): rows in the world or a sensor's frame, one or several points per pose.
#include <fmt/format.h>

#include <stdexcept>

#include "kinegen/calibration/sensor_frame_file.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/tool_point_file.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/measurement_series.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/report/validation.hpp"

namespace kinegen::report {

namespace {

// Frame `series` of a sensor-frames file (std::invalid_argument "series: ..." outside it).
Eigen::Isometry3d frame_of(const std::string& frames, int series) {
  const std::vector<Eigen::Isometry3d> all = read_sensor_frames(frames);
  if (series < 0 || series >= static_cast<int>(all.size())) {
    throw std::invalid_argument(fmt::format("series: {} has frames 0 to {}", frames, all.size() - 1));
  }
  return all[series];
}

ValidationSummary summary_for(const ChainModel& model, const std::string& header) {
  ValidationSummary s;
  s.robot = model.name;
  s.length_unit = to_string(model.length_unit);
  s.header = header;
  return s;
}

ValidationSummary one_point(const Robot& nominal, const Robot& calibrated, const MeasurementValidation& in) {
  const ChainModel& model = nominal.model();
  ReadMessages read;
  const Measurements rows = read_measurement_series(model, {in.measurements}, in.format, &read, in.name).front();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  // In a sensor's frame: the calibrated arm through its identified frame (or one
  // registered in closed form), the nominal arm through its own best rigid fit.
  const bool sensor = in.sensor || !in.frames.empty();
  Measurements m = rows, m_nominal = rows;
  if (sensor) {
    const Eigen::Isometry3d frame = in.frames.empty() ? Eigen::Isometry3d::Identity() : frame_of(in.frames, in.series);
    m_nominal = in_world_frame(nominal, rows);
    m = in_world_frame(calibrated, rows, in.frames.empty() ? nullptr : &frame);
  }
  ValidationSummary s =
      summary_for(model, fmt::format("{}: position error on {} poses ({})", model.name, m.size(), to_string(model.length_unit)));
  s.notes = read.notes;
  s.all = {"all", m.size(), position_errors(nominal, zero, m_nominal), position_errors(calibrated, zero, m), std::nullopt};
  // The registration the calibration stored (its base and tool fitted alone on
  // its own training data), in the world frame only: in a sensor's frame it
  // would need a frame fitted on these rows.
  const std::optional<Eigen::VectorXd> stored = is_urdf_path(in.calibration) ? std::nullopt : registration_of(calibrated.model());
  if (!sensor && stored && stored->size() == zero.size()) s.all.registration = position_errors(nominal, *stored, m);
  if (!sensor && !s.all.registration) {
    s.remark = "  (no registration row: " + in.calibration + " stores none; calibrate writes one into a calibrated YAML)";
  }
  return s;
}

// Every point's rows and all of them together, for an arm with offsets (point p's error vector: point_errors).
void score(const Robot& robot, const std::vector<Measurements>& world, const std::vector<Eigen::Vector3d>& offsets,
           std::vector<ErrorStatistics>& points, ErrorStatistics& all) {
  std::vector<Measurements> moved;  // point p's rows moved so that point 0's errors give point p's distances
  const Eigen::VectorXd eps_0 = point_errors(robot.model(), {}, offsets[0]);
  for (std::size_t p = 0; p < world.size(); ++p) {
    const Eigen::VectorXd eps = point_errors(robot.model(), {}, offsets[p]);
    points.push_back(position_errors(robot, eps, world[p]));
    Measurements m = world[p];
    for (std::size_t k = 0; k < m.size(); ++k) {
      m.position[k] += robot.fk_errors(m.q[k], eps_0).translation() - robot.fk_errors(m.q[k], eps).translation();
    }
    moved.push_back(m);
  }
  all = position_errors(robot, eps_0, joined_series(moved));
}

std::vector<Measurements> through(const std::vector<Measurements>& rows, const Eigen::Isometry3d& world_from_sensor) {
  std::vector<Measurements> out;
  for (const Measurements& m : rows) out.push_back(to_world(m, world_from_sensor));
  return out;
}

// The calibrated arm's points registered in closed form on the rows (a sensor frame without a frames file).
Eigen::Isometry3d registered(const Robot& calibrated, const std::vector<Measurements>& rows,
                             const std::vector<Eigen::Vector3d>& offsets) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(calibrated.model().dof()));
  std::vector<Eigen::Vector3d> world, measured;
  for (std::size_t p = 0; p < offsets.size(); ++p) {
    for (std::size_t k = 0; k < rows[p].size(); ++k) {
      world.push_back(calibrated.fk_errors(rows[p].q[k], point_errors(calibrated.model(), zero, offsets[p])).translation());
      measured.push_back(rows[p].position[k]);
    }
  }
  return register_points(world, measured);
}

ValidationSummary several_points(const Robot& nominal, const Robot& calibrated, const MeasurementValidation& in) {
  const ChainModel& model = nominal.model();
  if (in.tool_points.empty()) {
    throw std::invalid_argument(
        "tool_points: a format with several points per pose (positions) needs the points calibrate wrote");
  }
  const TrackerFormat format = read_tracker_format(in.format, model);
  ReadMessages read;
  const std::vector<Measurements> rows = read_point_series(model, {in.measurements}, format, &read, in.name).front();
  const std::vector<Eigen::Vector3d> offsets = read_tool_points(in.tool_points, model);
  if (offsets.size() != format.positions.size()) {
    throw std::invalid_argument(
        fmt::format("tool_points: {} has {} points, the format {}", in.tool_points, offsets.size(), format.positions.size()));
  }
  const bool sensor = in.sensor || !in.frames.empty();
  const PointFit fit = fit_tool_points(nominal, Eigen::VectorXd::Zero(error_parameter_count(model.dof())), {rows}, sensor);
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  if (!in.frames.empty()) frame = frame_of(in.frames, in.series);
  else if (sensor) frame = registered(calibrated, rows, offsets);
  ValidationSummary s =
      summary_for(model, fmt::format("{}: position error of {} points per pose ({}; the nominal arm with offsets{} fitted "
                                     "on these rows)",
                                     model.name, offsets.size(), to_string(model.length_unit), sensor ? " and frame" : ""));
  s.count_key = "measurements";
  s.notes = read.notes;
  std::vector<ErrorStatistics> a, b;
  score(nominal, through(rows, fit.world_from_sensor[0]), fit.offsets, a, s.all.nominal);
  score(calibrated, through(rows, frame), offsets, b, s.all.calibrated);
  s.all.rows = joined_series(rows).size();
  for (std::size_t p = 0; p < offsets.size(); ++p) {
    const auto& c = format.positions[p];
    s.points.push_back({c[0] + "," + c[1] + "," + c[2], rows[p].size(), a[p], b[p], std::nullopt});
  }
  return s;
}

}  // namespace

ValidationSummary validate_measurements(const Robot& nominal, const Robot& calibrated, const MeasurementValidation& in) {
  const bool points = !in.format.empty() && !read_tracker_format(in.format, nominal.model()).positions.empty();
  if (!points && !in.tool_points.empty()) {
    throw std::invalid_argument("tool_points: only with a format that gives several points per pose (positions)");
  }
  return points ? several_points(nominal, calibrated, in) : one_point(nominal, calibrated, in);
}

}  // namespace kinegen::report
