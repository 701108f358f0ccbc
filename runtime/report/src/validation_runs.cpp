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

// The registration the calibration stored (the nominal joints with its base, or
// sensor frames, and tool fitted alone on its own training rows): in the world
// frame on `world` as they are; in a sensor's frame through the registration's
// own frame of that series (a frames file), or, for a new set-up, through one
// registered in closed form on these rows as the calibrated arm's is.
void registration_row(const Robot& nominal, const Robot& calibrated, const Measurements& rows, const Measurements& world,
                      const MeasurementValidation& in, ValidationSummary& s) {
  const std::optional<Eigen::VectorXd> stored = registration_of(calibrated.model());
  const bool sensor = in.sensor || !in.frames.empty();
  std::string why = in.calibration + " stores none (calibrate writes one into the calibrated file)";
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(nominal.model().dof()));
  if (stored && stored->size() == zero.size()) {
    const std::unique_ptr<Robot> arm = registration_arm(nominal.model(), *stored);
    if (!sensor) {
      s.all.registration = position_errors(*arm, zero, world);
    } else if (in.frames.empty()) {
      s.all.registration = position_errors(*arm, zero, to_world(rows, register_series(*arm, zero, rows)));
    } else if (const std::vector<Eigen::Isometry3d> frames = read_registration_frames(in.frames); !frames.empty()) {
      if (in.series >= 0 && in.series < static_cast<int>(frames.size()))
        s.all.registration = position_errors(*arm, zero, to_world(rows, frames[in.series]));
    } else {
      why = in.frames + " stores no registration frames (calibrate --frames-out writes them)";
    }
  }
  if (!s.all.registration) s.remark = "  (no registration row: " + why + ")";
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
  registration_row(nominal, calibrated, rows, m, in, s);
  return s;
}

std::vector<Measurements> through(const std::vector<Measurements>& rows, const Eigen::Isometry3d& world_from_sensor) {
  std::vector<Measurements> out;
  for (const Measurements& m : rows) out.push_back(to_world(m, world_from_sensor));
  return out;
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
  else if (sensor) frame = register_tool_points(calibrated, {}, rows, offsets);
  ValidationSummary s =
      summary_for(model, fmt::format("{}: position error of {} points per pose ({}; the nominal arm with offsets{} fitted "
                                     "on these rows)",
                                     model.name, offsets.size(), to_string(model.length_unit), sensor ? " and frame" : ""));
  s.count_key = "measurements";
  s.notes = read.notes;
  const PointScores a = score_tool_points(nominal, {}, through(rows, fit.world_from_sensor[0]), fit.offsets);
  const PointScores b = score_tool_points(calibrated, {}, through(rows, frame), offsets);
  s.all.nominal = a.all, s.all.calibrated = b.all;
  s.all.rows = joined_series(rows).size();
  for (std::size_t p = 0; p < offsets.size(); ++p) {
    const auto& c = format.positions[p];
    s.points.push_back({c[0] + "," + c[1] + "," + c[2], rows[p].size(), a.points[p], b.points[p], std::nullopt});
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
