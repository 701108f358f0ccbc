// The Python module's shared pieces (python/src): the Python-side robot and
// numpy shape checks. module.cpp binds robots and kinematics, calibration.cpp
// the calibration functions, measurements.cpp the measurements and their files,
// loop.cpp the loops through a URDF tree.
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "kinegen/calibration/calibrate.hpp"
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

void bind_calibration(py::module_& m);
void bind_measurements(py::module_& m);
void bind_loop(py::module_& m);         // loop.cpp: calibrate_loop, validate_loop
void bind_tool_points(py::module_& m);  // tool_points.cpp: calibrate_tool_points
void bind_tree(py::module_& m);         // tree.cpp: calibrate_tree, validate_tree

}  // namespace kinegen::python
