// The sensor-frames file (calibration/sensor_frame_file.hpp).
#include "kinegen/calibration/sensor_frame_file.hpp"

#include <fmt/format.h>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/internal/input_file.hpp"
#include "kinegen/core/internal/yaml_reader.hpp"

namespace kinegen {

std::string sensor_frames_text(const ChainModel& model, const std::vector<std::string>& files, const SeriesCalibration& c) {
  std::string text = fmt::format(
      "# kinegen sensor frames: world_from_sensor of each measurement series (x_world = R x_sensor + t),\n"
      "# identified with the arm's errors; rpy as in URDF, stddev = (rotation x, y, z in rad, translation x, y, z).\n"
      "units: {{length: {}, angle: rad}}\nframes:\n",
      to_string(model.length_unit));
  for (std::size_t s = 0; s < c.frames.size(); ++s) {
    const SensorFrame& f = c.frames[s];
    const Eigen::Vector3d t = f.world_from_sensor.translation(), r = rpy_of(f.world_from_sensor.linear());
    text += fmt::format(
        "  - {{series: \"{}\", xyz: [{:.17g}, {:.17g}, {:.17g}], rpy: [{:.17g}, {:.17g}, {:.17g}],\n"
        "     stddev: [{:.6g}, {:.6g}, {:.6g}, {:.6g}, {:.6g}, {:.6g}], rms: {:.6g}, rows: {}}}\n",
        files[s], t.x(), t.y(), t.z(), r.x(), r.y(), r.z(), f.stddev[0], f.stddev[1], f.stddev[2], f.stddev[3], f.stddev[4],
        f.stddev[5], f.rms_after, f.rows);
  }
  return text;
}

void write_sensor_frames(const std::string& path, const ChainModel& model, const std::vector<std::string>& series,
                         const SeriesCalibration& c) {
  write_file_atomically(path, sensor_frames_text(model, series, c));
}

std::vector<Eigen::Isometry3d> read_sensor_frames(const std::string& path) {
  const YamlReader<MeasurementFileError> r(path);
  const YAML::Node root = r.load(read_input_file<MeasurementFileError>(path, 1u << 20, "sensor-frames file"));
  r.expect_map(root, "", {"units", "frames"});
  const YAML::Node frames = r.required(root, "", "frames");
  if (!frames.IsSequence()) r.fail(frames, "frames", "expected a list of frames");
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string key = "frames[" + std::to_string(i) + "]";
    r.expect_map(frames[i], key, {"series", "xyz", "rpy", "stddev", "rms", "rows"});
    out.push_back(xyz_rpy(r.vector3(r.required(frames[i], key, "xyz"), key + ".xyz"),
                          r.vector3(r.required(frames[i], key, "rpy"), key + ".rpy")));
  }
  return out;
}

Measurements in_world_frame(const Robot& robot, const Measurements& series, const Eigen::Isometry3d* world_from_sensor) {
  if (world_from_sensor) return to_world(series, *world_from_sensor);
  return to_world(series, register_series(robot, Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof())), series));
}

}  // namespace kinegen
