// The tool-points file (calibration/tool_point_file.hpp).
#include "kinegen/calibration/tool_point_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/internal/input_file.hpp"
#include "kinegen/core/internal/yaml_reader.hpp"

namespace kinegen {

std::string tool_points_text(const ChainModel& model, const std::vector<std::array<std::string, 3>>& columns,
                             const ToolPointsCalibration& c) {
  if (columns.size() != c.points.size()) {
    throw std::invalid_argument(fmt::format("tool points: {} points, {} column triples", c.points.size(), columns.size()));
  }
  std::string text = fmt::format(
      "# kinegen tool points: each measured point on the tool link, in the last link's frame (frame n, where the robot\n"
      "# file's tool xyz is given), identified with the arm's errors (calibrate --tool-points-out; validate --tool-points);\n"
      "# registration: the point as the registration baseline fitted it (validate's registration row), when fitted.\n"
      "units: {{length: {}}}\npoints:\n",
      to_string(model.length_unit));
  for (std::size_t p = 0; p < c.points.size(); ++p) {
    const ToolPoint& t = c.points[p];
    text += fmt::format(
        "  - {{columns: [\"{}\", \"{}\", \"{}\"], xyz: [{:.17g}, {:.17g}, {:.17g}], stddev: [{:.6g}, {:.6g}, {:.6g}], "
        "rms: {:.6g}, rows: {}",
        columns[p][0], columns[p][1], columns[p][2], t.offset.x(), t.offset.y(), t.offset.z(), t.stddev.x(), t.stddev.y(),
        t.stddev.z(), t.rms_after, t.rows);
    if (c.registration_points.size() == c.points.size()) {
      const Eigen::Vector3d& g = c.registration_points[p];
      text += fmt::format(",\n     registration: [{:.17g}, {:.17g}, {:.17g}]", g.x(), g.y(), g.z());
    }
    text += "}\n";
  }
  return text;
}

void write_tool_points(const std::string& path, const ChainModel& model, const std::vector<std::array<std::string, 3>>& columns,
                       const ToolPointsCalibration& c) {
  write_file_atomically(path, tool_points_text(model, columns, c));
}

namespace {

// Every point's xyz, or (`registration`) every point's registration baseline (none when one lacks it).
std::vector<Eigen::Vector3d> points_in(const std::string& path, const ChainModel& model, bool registration) {
  const YamlReader<MeasurementFileError> r(path);
  const YAML::Node root = r.load(read_input_file<MeasurementFileError>(path, 1u << 20, "tool-points file"));
  r.expect_map(root, "", {"units", "points"});
  const YAML::Node units = r.required(root, "", "units");
  r.expect_map(units, "units", {"length"});
  const std::string unit = r.text(r.required(units, "units", "length"), "units.length");
  if (unit != to_string(model.length_unit)) {
    r.fail(units["length"], "units.length", "expected " + std::string(to_string(model.length_unit)) + ", the robot's unit");
  }
  const YAML::Node points = r.required(root, "", "points");
  if (!points.IsSequence() || points.size() == 0) r.fail(points, "points", "expected a list of points");
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string key = "points[" + std::to_string(i) + "]";
    r.expect_map(points[i], key, {"columns", "xyz", "stddev", "rms", "rows", "registration"});
    const YAML::Node g = points[i]["registration"];
    const Eigen::Vector3d xyz = r.vector3(r.required(points[i], key, "xyz"), key + ".xyz");
    if (!registration) out.push_back(xyz);
    else if (g) out.push_back(r.vector3(g, key + ".registration"));
    else return {};
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> read_tool_points(const std::string& path, const ChainModel& model) {
  return points_in(path, model, false);
}

std::vector<Eigen::Vector3d> read_registration_tool_points(const std::string& path, const ChainModel& model) {
  return points_in(path, model, true);
}

}  // namespace kinegen
