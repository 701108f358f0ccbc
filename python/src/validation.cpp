// validate and validate_points from Python: a robot's errors on held-out
// rows, or a calibration's three rows (nominal, registration, calibrated) as
// `kinegen validate --json` prints them, by the library's own validation
// (report/validation.hpp).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <tuple>

#include "bindings.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/report/validation.hpp"

namespace kinegen::python {

namespace {

py::dict validate(const PyRobot& r, const py::object& Q, const py::object& P) {
  const Measurements m = measurements(r, Q, P, py::none(), py::none());
  const ErrorStatistics s = position_errors(*r.robot, Eigen::VectorXd::Zero(error_parameter_count(r.model().dof())), m);
  py::dict d;
  d["rms"] = s.rms;
  d["mean"] = s.mean;
  d["max"] = s.max;
  d["p95"] = s.p95;
  d["unit"] = std::string(to_string(r.model().length_unit));
  return d;
}

// validate --json of a calibration's three rows (nominal: the robot it was
// calibrated from; its registration; calibrated) on held-out rows, in the world
// frame or (frame "sensor", the default after calibrate_sensor_frames) a new
// sensor set-up, each arm's frame registered in closed form on the rows.
py::object validate_calibration(const PyCalibration& c, const py::object& Q, const py::object& P, const py::object& frame) {
  const std::string where = frame.is_none() ? (c.frames.empty() ? "world" : "sensor") : frame.cast<std::string>();
  if (where != "world" && where != "sensor")
    throw std::invalid_argument("frame: expected 'world' or 'sensor', got '" + where + "'");
  const Measurements m = measurements(*c.start, Q, P, py::none(), py::none());
  nlohmann::ordered_json j;
  {
    py::gil_scoped_release release;
    j = report::validation_json(
        report::validate_rows(*c.start->robot, *c.calibrated->robot, c.registered.get(), m, where == "sensor"));
  }
  return python_json(j);
}

py::dict validate_points(const PyRobot& r, const py::object& Q, const std::vector<std::string>& points,
                         const std::vector<std::tuple<std::string, std::string, double>>& distances) {
  const PointContacts c = contacts_of(r, Q, points);
  const PointEvaluation e =
      evaluate_points(*r.robot, Eigen::VectorXd::Zero(error_parameter_count(r.model().dof())), c, distances_of(distances));
  py::dict spreads, out;
  for (const PointSpread& s : e.points) {
    py::dict d;
    d["spread_rms"] = s.spread_rms;
    d["count"] = s.count;
    spreads[py::str(s.name)] = d;
  }
  py::list ds;
  for (const DistanceError& x : e.distances) {
    py::dict d;
    d["between"] = py::make_tuple(x.a, x.b);
    d["expected"] = x.expected;
    d["measured"] = x.measured;
    d["error"] = x.error;
    ds.append(d);
  }
  out["points"] = spreads;
  out["distances"] = ds;
  out["spread_rms"] = e.spread_rms;
  out["unit"] = std::string(to_string(r.model().length_unit));
  return out;
}

// validate --points --json of a calibration's three rows (as validate_calibration).
py::object validate_calibration_points(const PyCalibration& c, const py::object& Q, const std::vector<std::string>& points,
                                       const std::vector<std::tuple<std::string, std::string, double>>& distances) {
  const PointContacts contacts = contacts_of(*c.start, Q, points);
  return python_json(report::fixed_point_validation_json(
      report::validate_contacts(*c.start->robot, *c.calibrated->robot, c.registered.get(), contacts, distances_of(distances))));
}

}  // namespace

void bind_validation(py::module_& m) {
  m.def("validate", &validate, py::arg("robot"), py::arg("Q"), py::arg("P"),
        "Position errors of the robot on measurements: rms, mean, max, p95");
  m.def("validate", &validate_calibration, py::arg("calibration"), py::arg("Q"), py::arg("P"), py::arg("frame") = py::none(),
        "Of a calibration (what calibrate or calibrate_sensor_frames returns): what `kinegen validate --json` prints, "
        "{robot, units, poses, nominal, registration, calibrated, improvement_rms, improvement_rms_over_registration, notes}; "
        "frame: 'world' or 'sensor' (a new set-up; the default after calibrate_sensor_frames)");
  m.def("validate_points", &validate_points, py::arg("robot"), py::arg("Q"), py::arg("points"),
        py::arg("distances") = std::vector<std::tuple<std::string, std::string, double>>{},
        "How well the robot keeps each point fixed: points {name: {spread_rms, count}}, distances [{between, expected, "
        "measured, error}], spread_rms, unit");
  m.def("validate_points", &validate_calibration_points, py::arg("calibration"), py::arg("Q"), py::arg("points"),
        py::arg("distances") = std::vector<std::tuple<std::string, std::string, double>>{},
        "Of a calibration (what calibrate_points returns): what `kinegen validate --points --json` prints, "
        "{robot, units, contacts, nominal, registration, calibrated}, each {points, distances, spread_rms}; registration: "
        "the nominal arm with the tool point fitted alone on the calibration's own contacts");
}

}  // namespace kinegen::python
