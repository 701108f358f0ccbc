#include "kinegen/report/calibration_modes.hpp"

#include <fmt/format.h>

namespace kinegen::report {

using json = nlohmann::ordered_json;

namespace {

// Each series' frame (named by its file) as a mount "sensor-frame" in the world.
void add_sensor_frames(CalibrationSummary& s, const std::vector<std::string>& files, const std::vector<SensorFrame>& frames) {
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const SensorFrame& f = frames[k];
    s.mounts.push_back({"sensor-frame", k < files.size() ? files[k] : std::to_string(k), "world", f.world_from_sensor, f.stddev,
                        f.rows, f.rms_after});
  }
}

}  // namespace

CalibrationSummary instrument_summary(const ChainModel& model, const Measurements& m, const CalibrationResult& r,
                                      CalibrationMethod method, RobustLoss loss, const std::vector<std::string>& sources) {
  CalibrationSummary s = summary_of(model, CalibrationKind::Instrument, r);
  s.measurement = to_string(m.kind);
  s.measurements = m.size();
  s.sources = sources;
  s.method = method;
  s.loss = loss;
  s.header = fmt::format("{}: {} {} measurements, {} identifiable parameters, method {} (loss {})\n", model.name, m.size(),
                         to_string(m.kind), r.identifiability.kept.size(), to_string(method), to_string(loss));
  return s;
}

CalibrationSummary sensor_frames_summary(const ChainModel& model, const std::vector<Measurements>& series,
                                         const std::vector<std::string>& files, const SeriesCalibration& c) {
  CalibrationSummary s = summary_of(model, CalibrationKind::SensorFrames, c.arm);
  s.measurement = to_string(series.empty() ? Measurement::Position : series.front().kind);
  for (const Measurements& m : series) s.measurements += m.size();
  s.sources = files;
  s.residual_note = "the nominal arm in the identified frames first";
  add_sensor_frames(s, files, c.frames);
  s.header = fmt::format("{}: {} series in the sensor's frame, {} identifiable arm parameters\n", model.name, c.frames.size(),
                         c.arm.identifiability.kept.size());
  return s;
}

CalibrationSummary tool_points_summary(const ChainModel& model, const std::vector<std::array<std::string, 3>>& columns,
                                       const std::vector<std::string>& files, const ToolPointsCalibration& c) {
  const bool sensor = !c.frames.empty();
  CalibrationSummary s = summary_of(model, sensor ? CalibrationKind::SensorFrames : CalibrationKind::Instrument, c.arm);
  s.measurement = to_string(Measurement::Position);
  s.sources = files;
  s.residual_note =
      fmt::format("over every point; the nominal arm with the points' offsets{} fitted first", sensor ? " and the frames" : "");
  for (std::size_t p = 0; p < c.points.size(); ++p) {
    const ToolPoint& t = c.points[p];
    IdentifiedPoint point{p < columns.size() ? columns[p][0] + "," + columns[p][1] + "," + columns[p][2] : std::to_string(p + 1),
                          t.offset, t.stddev, t.rows};
    point.parent = "last link";
    point.rms_before = t.rms_before;
    point.rms_after = t.rms_after;
    point.estimated_sigma = t.estimated_sigma;
    s.weights_per_point = s.weights_per_point || t.estimated_sigma > 0;
    s.measurements += t.rows;
    s.points.push_back(point);
  }
  add_sensor_frames(s, files, c.frames);
  s.header = fmt::format("{}: {} points per pose in {} file(s) ({} frame), {} identifiable arm parameters\n", model.name,
                         c.points.size(), files.size(), sensor ? "sensor" : "world", c.arm.identifiability.kept.size());
  return s;
}

json point_evaluation_json(const PointEvaluation& e) {
  json points = json::object(), distances = json::array();
  for (const PointSpread& p : e.points) points[p.name] = {{"spread_rms", p.spread_rms}, {"count", p.count}};
  for (const DistanceError& d : e.distances) {
    distances.push_back({{"between", {d.a, d.b}}, {"expected", d.expected}, {"measured", d.measured}, {"error", d.error}});
  }
  return {{"points", points}, {"distances", distances}, {"spread_rms", e.spread_rms}};
}

CalibrationSummary fixed_points_summary(const ChainModel& model, const PointContacts& contacts, std::size_t known_distances,
                                        const PointCalibration& c, const PointEvaluation& after) {
  CalibrationSummary s = summary_of(model, CalibrationKind::FixedPoints, c.arm);
  s.measurement = "contacts";
  s.measurements = contacts.size();
  if (!contacts.path.empty()) s.sources = {contacts.path};
  s.residual = "spread RMS";
  for (std::size_t p = 0; p < c.points.size(); ++p) {
    const FixedPointEstimate& e = c.points[p];
    s.points.push_back({e.name, e.position, e.stddev, e.rows, p < after.points.size() ? after.points[p].spread_rms : -1});
  }
  s.sections.emplace_back("fixed_points", json{{"contacts", contacts.size()},
                                               {"points", contacts.names.size()},
                                               {"known_distances", known_distances},
                                               {"after", point_evaluation_json(after)}});
  for (const DistanceError& d : after.distances) {
    s.details_text += fmt::format("  distance {}-{}: {:.6g} {} (expected {:.6g}, error {:+.3g})\n", d.a, d.b, d.measured,
                                  s.length_unit, d.expected, d.error);
  }
  s.header = fmt::format("{}: {} contacts at {} fixed points, {} known distance(s), {} identifiable parameters\n", model.name,
                         contacts.size(), contacts.names.size(), known_distances, c.arm.identifiability.kept.size());
  return s;
}

namespace {

json camera_section_json(const CameraArmCalibration& c, const CameraViewsSeen& seen) {
  json j = {{"target", seen.features ? "natural features" : "board"}, {"images", seen.images}, {"views", seen.views}};
  if (seen.features) {
    j["features"] = seen.features_found;
    j["observations"] = c.observations;
    j["rejected_observations"] = c.rejected;
    j["unmatched_images"] = seen.left_out;
  } else {
    j["board"] = seen.board;
    j["board_not_found"] = seen.left_out;
    if (seen.touches) j["touch_rms"] = c.touch_rms;
  }
  j["reprojection_rms_before_px"] = c.rms_before_px;
  j["reprojection_rms_after_px"] = c.rms_after_px;
  j["noise_model"] = {{"pixel_sigma_px", c.fit_check.pixel_sigma},
                      {"touch_play", c.fit_check.touch_sigma},
                      {"reprojection_over_noise", c.fit_check.pixel_ratio},
                      {"touches_over_play", c.fit_check.touch_ratio},
                      {"refused_beyond", kFarOutsideNoise}};
  return j;
}

}  // namespace

void add_camera_views(CalibrationSummary& s, const CameraArmCalibration& c, const CameraViewsSeen& seen) {
  s.pixels = true;
  s.measurement = "pixels";
  s.measurements = seen.views;
  s.sources = {seen.images};
  s.residual = "reprojection RMS";
  s.residual_unit = "px";
  s.rms_before = c.rms_before_px;
  s.rms_after = c.rms_after_px;
  s.sections.emplace_back("cameras", camera_section_json(c, seen));
}

CalibrationSummary camera_summary(const ChainModel& model, const CameraArmCalibration& c, const CameraViewsSeen& seen) {
  CalibrationSummary s = summary_of(model, CalibrationKind::Cameras, c.arm);
  add_camera_views(s, c, seen);
  s.residual_note = seen.features ? "the nominal arm with its best mount and features first"
                                  : "the nominal arm with its best mount and board first";
  s.mounts.push_back({"camera", "left camera", "tool", c.tool_from_camera, c.tool_from_camera_stddev});
  if (!seen.features) s.mounts.push_back({"target", "board", "world", c.world_from_target, c.world_from_target_stddev});
  if (seen.features) {
    s.header = fmt::format(
        "{}: {} camera views of {} natural features ({} observations, {} left out as mismatches), {} "
        "identifiable parameters\n",
        model.name, seen.views, seen.features_found, c.observations, c.rejected, c.arm.identifiability.kept.size());
    for (const std::string& m : seen.left_out) s.header += "  matched too little of the first image: " + m + "\n";
  } else {
    s.header = fmt::format("{}: {} camera views of a board ({}), {} identifiable parameters\n", model.name, seen.views,
                           seen.board, c.arm.identifiability.kept.size());
    for (const std::string& m : seen.left_out) s.header += "  board not found: " + m + "\n";
  }
  if (seen.touches) {
    s.details_text = fmt::format("touches: tool point RMS {:.4g} {} from the board's corners\n", c.touch_rms, s.length_unit);
  }
  return s;
}

}  // namespace kinegen::report
