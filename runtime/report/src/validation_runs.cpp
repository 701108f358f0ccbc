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

// The registration the calibration stored, its arm (none: the remark says why)
// and, with a frames file, the registration's own frame of that series.
struct StoredRegistration {
  std::unique_ptr<Robot> arm;
  std::optional<Eigen::Isometry3d> frame;
  std::string why;
};
StoredRegistration stored_registration(const Robot& nominal, const Robot& calibrated, const MeasurementValidation& in) {
  StoredRegistration out;
  const std::optional<Eigen::VectorXd> stored = registration_of(calibrated.model());
  out.why = in.calibration + " stores none (calibrate writes one into the calibrated file)";
  if (!stored || stored->size() != error_parameter_count(nominal.model().dof())) return out;
  if (!in.frames.empty()) {
    const std::vector<Eigen::Isometry3d> frames = read_registration_frames(in.frames);
    out.why = in.frames + " stores no registration frames (calibrate --frames-out writes them)";
    if (in.series < 0 || in.series >= static_cast<int>(frames.size())) return out;
    out.frame = frames[in.series];
  }
  out.arm = registration_arm(nominal.model(), *stored);
  return out;
}

ValidationSummary one_point(const Robot& nominal, const Robot& calibrated, const MeasurementValidation& in) {
  ReadMessages read;
  const Measurements rows = read_measurement_series(nominal.model(), {in.measurements}, in.format, &read, in.name).front();
  const bool sensor = in.sensor || !in.frames.empty();
  std::optional<Eigen::Isometry3d> frame;
  if (!in.frames.empty()) frame = frame_of(in.frames, in.series);
  const StoredRegistration r = stored_registration(nominal, calibrated, in);
  ValidationSummary s =
      validate_rows(nominal, calibrated, r.arm.get(), rows, sensor, {frame ? &*frame : nullptr, r.frame ? &*r.frame : nullptr});
  s.notes = read.notes;
  if (!s.all.registration) s.remark = "  (no registration row: " + r.why + ")";
  return s;
}

std::vector<Measurements> through(const std::vector<Measurements>& rows, const Eigen::Isometry3d& world_from_sensor) {
  std::vector<Measurements> out;
  for (const Measurements& m : rows) out.push_back(to_world(m, world_from_sensor));
  return out;
}

// Several points per pose: the stored registration (E_0, or nothing in a
// sensor's frame) with the points the registration fitted (the tool-points
// file's `registration` entries), through the registration's own frame of that
// series or, for a new set-up, one registered in closed form on these rows.
std::optional<PointScores> points_registration(const Robot& nominal, const Robot& calibrated, const std::vector<Measurements>& rows,
                                               const MeasurementValidation& in, std::string& why) {
  const StoredRegistration r = stored_registration(nominal, calibrated, in);
  why = r.why;
  if (!r.arm) return std::nullopt;
  const std::vector<Eigen::Vector3d> offsets = read_registration_tool_points(in.tool_points, nominal.model());
  why = in.tool_points + " stores no registration points (calibrate --tool-points-out writes them)";
  if (offsets.size() != rows.size()) return std::nullopt;
  Eigen::Isometry3d frame = r.frame ? *r.frame : Eigen::Isometry3d::Identity();
  if (!r.frame && in.sensor) frame = register_tool_points(*r.arm, {}, rows, offsets);
  return score_tool_points(*r.arm, {}, through(rows, frame), offsets);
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
  std::string why;
  const std::optional<PointScores> r = points_registration(nominal, calibrated, rows, in, why);
  s.all.nominal = a.all, s.all.calibrated = b.all;
  if (r) s.all.registration = r->all;
  else s.remark = "  (no registration row: " + why + ")";
  s.all.rows = joined_series(rows).size();
  for (std::size_t p = 0; p < offsets.size(); ++p) {
    const auto& c = format.positions[p];
    s.points.push_back({c[0] + "," + c[1] + "," + c[2], rows[p].size(), a.points[p], b.points[p],
                        r ? std::optional<ErrorStatistics>(r->points[p]) : std::nullopt});
  }
  return s;
}

}  // namespace

ValidationSummary validate_rows(const Robot& nominal, const Robot& calibrated, const Robot* registration,
                                const Measurements& rows, bool sensor, RowFrames frames) {
  const ChainModel& model = nominal.model();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  // In a sensor's frame: each arm through its frame, given or registered in closed form on the rows.
  auto seen_by = [&](const Robot& arm, const Eigen::Isometry3d* frame) { return sensor ? in_world_frame(arm, rows, frame) : rows; };
  const Measurements m = seen_by(calibrated, frames.calibrated);
  ValidationSummary s =
      summary_for(model, fmt::format("{}: position error on {} poses ({})", model.name, m.size(), to_string(model.length_unit)));
  s.all = {"all", m.size(), position_errors(nominal, zero, seen_by(nominal, nullptr)), position_errors(calibrated, zero, m),
           std::nullopt};
  if (registration) s.all.registration = position_errors(*registration, zero, seen_by(*registration, frames.registration));
  return s;
}

ValidationSummary validate_measurements(const Robot& nominal, const Robot& calibrated, const MeasurementValidation& in) {
  const bool points = !in.format.empty() && !read_tracker_format(in.format, nominal.model()).positions.empty();
  if (!points && !in.tool_points.empty()) {
    throw std::invalid_argument("tool_points: only with a format that gives several points per pose (positions)");
  }
  return points ? several_points(nominal, calibrated, in) : one_point(nominal, calibrated, in);
}

}  // namespace kinegen::report
