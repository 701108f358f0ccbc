// Several points per pose from Python: calibrate_tool_points over the
// read_measurements dicts of a format with `positions` (one per file).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/calibration_runs.hpp"

namespace kinegen::python {

bool is_point_series(const py::handle& item) {
  return py::isinstance<py::dict>(item) && py::reinterpret_borrow<py::dict>(item).contains("points");
}

PointSeries point_series(const PyRobot& r, const py::list& series, std::vector<std::array<std::string, 3>>& columns) {
  if (series.empty()) throw std::invalid_argument("series: expected a list of read_measurements dicts with 'points'");
  PointSeries rows;
  for (const py::handle& item : series) {
    if (!is_point_series(item)) {
      throw std::invalid_argument("series: each item must be a read_measurements dict of several points per pose ('points')");
    }
    rows.emplace_back();
    for (const py::handle& point : py::reinterpret_borrow<py::dict>(item)["points"]) {
      rows.back().push_back(series_measurements(r, point));
      if (rows.size() > 1) continue;
      const std::string p = std::to_string(columns.size() + 1);
      std::array<std::string, 3> named = {"x" + p, "y" + p, "z" + p};
      if (py::isinstance<py::dict>(point) && py::reinterpret_borrow<py::dict>(point).contains("columns")) {
        const auto given = py::reinterpret_borrow<py::dict>(point)["columns"].cast<std::vector<std::string>>();
        if (given.size() == 3) named = {given[0], given[1], given[2]};
      }
      columns.push_back(named);
    }
  }
  return rows;
}

namespace {

// series: a list of read_measurements dicts with 'points' ({'Q', 'P'} each), one per file or frame.
py::dict calibrate_tool_points(const PyRobot& r, const py::list& series, const std::string& frame, const std::string& pose_weights,
                               const py::object& parameters_object, const std::vector<std::string>& fix) {
  if (frame != "world" && frame != "sensor")
    throw std::invalid_argument("frame: expected 'world' or 'sensor', got '" + frame + "'");
  std::vector<std::array<std::string, 3>> columns;  // the first series' (read_measurements: 'columns'), else x1,y1,z1, ...
  const PointSeries rows = point_series(r, series, columns);
  std::vector<std::string> names;
  for (std::size_t s = 0; s < rows.size(); ++s) names.push_back("series[" + std::to_string(s) + "]");
  CalibrationOptions options;
  options.pose_weights = pose_weights_named(pose_weights);
  choose_parameters(options, parameters_object, fix);
  report::check_parameters(r.model(), frame == "sensor" ? CalibrationKind::SensorFrames : CalibrationKind::Instrument,
                           Measurement::Pose, options);
  ToolPointsCalibration c;
  nlohmann::ordered_json summary;  // what `kinegen calibrate --json` prints for several points per pose
  {
    py::gil_scoped_release release;
    c = kinegen::calibrate_tool_points(*r.robot, rows, frame == "sensor", options);
    summary = report::calibration_json(report::tool_points_summary(r.model(), columns, names, c));
  }
  py::dict parameters, stddev;
  for (int k : c.arm.identifiability.kept) {
    parameters[py::str(error_parameter_name(k))] = c.arm.errors[k];
    stddev[py::str(error_parameter_name(k))] = c.arm.stddev[k];
  }
  py::list points, frames;
  for (const ToolPoint& t : c.points) {
    py::dict p;
    p["xyz"] = Eigen::Vector3d(t.offset);
    p["stddev"] = Eigen::Vector3d(t.stddev);
    p["rows"] = t.rows;
    p["rms_before"] = t.rms_before;
    p["rms_after"] = t.rms_after;
    p["estimated_sigma"] = t.estimated_sigma;
    points.append(p);
  }
  for (const SensorFrame& f : c.frames) frames.append(Eigen::Matrix4d(f.world_from_sensor.matrix()));
  ChainModel calibrated = r.model();
  apply_errors(calibrated, c.arm.errors);
  auto robot = std::make_shared<PyRobot>();
  robot->robot = numeric_robot(std::move(calibrated));
  py::dict d;
  d["parameters"] = parameters;
  d["stddev"] = stddev;
  d["points"] = points;
  d["frames"] = frames;
  d["rms_before"] = c.arm.rms_before;
  d["rms_after"] = c.arm.rms_after;
  d["sigma"] = c.arm.sigma;
  d["unit"] = std::string(to_string(r.model().length_unit));
  d["calibrated"] = robot;
  d["json"] = python_json(summary);
  return d;
}

}  // namespace

void bind_tool_points(py::module_& m) {
  m.def("calibrate_tool_points", &calibrate_tool_points, py::arg("robot"), py::arg("series"), py::arg("frame") = "world",
        py::arg("pose_weights") = "reach", py::arg("parameters") = "geometric", py::arg("fix") = std::vector<std::string>{},
        "Several points per pose (parameters, fix: as in calibrate): identify the arm's errors and each point on the last link "
        "from read_measurements "
        "dicts of a format with positions (one per file; frame 'sensor': one sensor frame each); points[p]['xyz'] in "
        "the last link's frame, the calibrated arm in 'calibrated' (its tool point unchanged); pose_weights 'estimated' "
        "weights each point by its own residual level; 'json': the result as `kinegen calibrate --json` prints it "
        "(docs/calibration-json.md)");
}

}  // namespace kinegen::python
