// The Python module's shared pieces (python/src): the Python-side robot and
// numpy shape checks. module.cpp binds robots and kinematics, calibration.cpp
// the calibration functions, measurements.cpp the measurements and their files,
// loop.cpp the loops through a URDF tree.
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A robot as Python sees it: the Robot and, per measurement, its identifiability
// analysis (computed once, on first use).
struct PyRobot {
  std::shared_ptr<const Robot> robot;
  mutable std::map<Measurement, IdentifiabilityReport> reports;
  mutable std::shared_ptr<const IkSolver> ik_solver;  // built on the first ik call, kept for the next ones
  const ChainModel& model() const { return robot->model(); }
  const IdentifiabilityReport& report(Measurement m) const;
};

// What every calibrate function returns (kinegen.Calibration, calibration.cpp).
struct PyCalibration {
  CalibrationResult result;
  std::shared_ptr<PyRobot> calibrated;
  // The robot it was calibrated from, and the registration baseline's arm
  // (result.registration on it, no joint terms; none without one): validate's rows.
  std::shared_ptr<PyRobot> start;
  std::shared_ptr<const Robot> registered;
  py::dict parameters;  // name -> identified value (rad or length unit), the identifiable ones
  py::dict stddev;
  std::vector<SensorFrame> frames;         // calibrate_sensor_frames: one per series
  std::vector<FixedPointEstimate> points;  // calibrate_points: one per point
  nlohmann::ordered_json json;             // what kinegen calibrate --json prints (report/calibration_result.hpp)
};

Measurement measurement_of(const std::string& text);  // "position" or "pose", else ValueError
// The rows of a (dof,) or (N, dof) array: N (1 for a vector) and whether it was a vector.
struct Rows {
  std::size_t count;
  bool single;
};
Rows joint_rows(const Array& q, int dof, const char* what);
// `obj` as a float64 C-contiguous array (no copy when it is one). A ValueError
// for complex, boolean, string or object input, which numpy's cast would
// silently turn into numbers (the imaginary part dropped).
Array real_array(const py::handle& obj, const char* what);
// joint_rows, and every value within the ranges the CLI accepts
// (core/value_checks.hpp): a ValueError "WHAT: row K: joint I (NAME) must be finite, got nan".
Rows checked_joint_rows(const Array& q, const ChainModel& model, const char* what);
// nlohmann's JSON as Python objects (through Python's json module: one parse, no second schema).
py::object python_json(const nlohmann::ordered_json& j);
// A path given as str or os.PathLike (pathlib.Path).
std::string path_text(const py::handle& obj);
// The i-th row of a (N, width) array (or the vector itself) as an Eigen vector.
Eigen::VectorXd row(const Array& a, std::size_t i, int width);

// Measurements from Q (N, dof), P (N, 3) positions or (N, 6) positions and
// rotation vectors, and optional (N, 3) per-row sigmas (measurements.cpp).
// Checked as the file readers check (measurements_problem): ValueError with their reason.
Measurements measurements(const PyRobot& r, const py::handle& Q, const py::handle& P, const py::handle& position_sigma,
                          const py::handle& rotation_sigma);
// One series of calibrate_sensor_frames: a (Q, P) pair or a read_measurements dict.
Measurements series_measurements(const PyRobot& r, const py::handle& item);
// The options' words (calibration.cpp): ValueError "prior: expected ..., got ..." otherwise.
Prior prior_named(const std::string& name);
PoseWeights pose_weights_named(const std::string& name);
JointTermSet term_set_named(const std::string& name);
void choose_method(CalibrationOptions& options, const std::string& method, const std::string& loss);
// parameters=: a level ("registration", "joint-offsets", "geometric") or a list
// of names as `kinegen model` prints them; fix=: names held at their start values.
void choose_parameters(CalibrationOptions& options, const py::object& parameters, const std::vector<std::string>& fix);
// Contacts at fixed points from Q (N, dof) and N point names, and known distances (A, B, length).
PointContacts contacts_of(const PyRobot& r, const py::object& Q, const std::vector<std::string>& names);
std::vector<KnownDistance> distances_of(const std::vector<std::tuple<std::string, std::string, double>>& d);
// calibrate_points' arguments as the library takes them (ValueError naming the argument).
struct PointWords {
  std::string terms, prior;
  py::object parameters;
  std::vector<std::string> fix;
};
struct PointInputs {
  CalibrationOptions options;
  PointContacts contacts;
  std::vector<KnownDistance> distances;
};
PointInputs point_inputs(const PyRobot& r, const py::object& Q, const std::vector<std::string>& points,
                         const std::vector<std::tuple<std::string, std::string, double>>& distances, const PointWords& words);

// Several points per pose (tool_points.cpp): whether a series is a read_measurements dict with 'points', and
// the rows of every such series (each point's; `columns` names the points, from the first series' dicts).
bool is_point_series(const py::handle& item);
std::vector<std::vector<Measurements>> point_series(const PyRobot& r, const py::list& series,
                                                    std::vector<std::array<std::string, 3>>& columns);

void bind_calibration(py::module_& m);
void bind_measurements(py::module_& m);
void bind_loop(py::module_& m);              // loop.cpp: calibrate_loop, validate_loop
void bind_tool_points(py::module_& m);       // tool_points.cpp: calibrate_tool_points
void bind_cross_validation(py::module_& m);  // cross_validation.cpp: cross_validate_sessions, cross_validate_placements
void bind_tree(py::module_& m);              // tree.cpp: calibrate_tree, validate_tree
void bind_validation(py::module_& m);        // validation.cpp: validate, validate_points

}  // namespace kinegen::python
