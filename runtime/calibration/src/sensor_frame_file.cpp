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
      "# identified with the arm's errors; rpy as in URDF, stddev = (rotation x, y, z in rad, translation x, y, z);\n"
      "# registration: the frame of the registration baseline (validate's registration row), when fitted.\n"
      "units: {{length: {}, angle: rad}}\nframes:\n",
      to_string(model.length_unit));
  const bool registered = c.registration_frames.size() == c.frames.size();
  for (std::size_t s = 0; s < c.frames.size(); ++s) {
    const SensorFrame& f = c.frames[s];
    const Eigen::Vector3d t = f.world_from_sensor.translation(), r = rpy_of(f.world_from_sensor.linear());
    text += fmt::format(
        "  - {{series: \"{}\", xyz: [{:.17g}, {:.17g}, {:.17g}], rpy: [{:.17g}, {:.17g}, {:.17g}],\n"
        "     stddev: [{:.6g}, {:.6g}, {:.6g}, {:.6g}, {:.6g}, {:.6g}], rms: {:.6g}, rows: {}",
        files[s], t.x(), t.y(), t.z(), r.x(), r.y(), r.z(), f.stddev[0], f.stddev[1], f.stddev[2], f.stddev[3], f.stddev[4],
        f.stddev[5], f.rms_after, f.rows);
    if (registered) {
      const Eigen::Isometry3d& g = c.registration_frames[s];
      const Eigen::Vector3d u = g.translation(), v = rpy_of(g.linear());
      text += fmt::format(",\n     registration: {{xyz: [{:.17g}, {:.17g}, {:.17g}], rpy: [{:.17g}, {:.17g}, {:.17g}]}}", u.x(),
                          u.y(), u.z(), v.x(), v.y(), v.z());
    }
    text += "}\n";
  }
  return text;
}

void write_sensor_frames(const std::string& path, const ChainModel& model, const std::vector<std::string>& series,
                         const SeriesCalibration& c) {
  write_file_atomically(path, sensor_frames_text(model, series, c));
}

namespace {

// Every frame of the file, or (`registration`) every frame's registration baseline (none when one lacks it).
std::vector<Eigen::Isometry3d> frames_in(const std::string& path, bool registration) {
  const YamlReader<MeasurementFileError> r(path);
  const YAML::Node root = r.load(read_input_file<MeasurementFileError>(path, 1u << 20, "sensor-frames file"));
  r.expect_map(root, "", {"units", "frames"});
  const YAML::Node frames = r.required(root, "", "frames");
  if (!frames.IsSequence()) r.fail(frames, "frames", "expected a list of frames");
  auto pose = [&](const YAML::Node& node, const std::string& key) {
    return xyz_rpy(r.vector3(r.required(node, key, "xyz"), key + ".xyz"), r.vector3(r.required(node, key, "rpy"), key + ".rpy"));
  };
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string key = "frames[" + std::to_string(i) + "]";
    r.expect_map(frames[i], key, {"series", "xyz", "rpy", "stddev", "rms", "rows", "registration"});
    const YAML::Node g = frames[i]["registration"];
    if (g) r.expect_map(g, key + ".registration", {"xyz", "rpy"});
    if (!registration) out.push_back(pose(frames[i], key));
    else if (g) out.push_back(pose(g, key + ".registration"));
    else return {};
  }
  return out;
}

}  // namespace

std::vector<Eigen::Isometry3d> read_sensor_frames(const std::string& path) { return frames_in(path, false); }

std::vector<Eigen::Isometry3d> read_registration_frames(const std::string& path) { return frames_in(path, true); }

Measurements in_world_frame(const Robot& robot, const Measurements& series, const Eigen::Isometry3d* world_from_sensor) {
  if (world_from_sensor) return to_world(series, *world_from_sensor);
  return to_world(series, register_series(robot, Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof())), series));
}

}  // namespace kinegen
