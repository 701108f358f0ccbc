// The Python module's shared pieces (python/src): the Python-side robot and
// numpy shape checks. module.cpp binds robots and kinematics, calibration.cpp
// the calibration functions.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <string>

#include "kinegen/identification/identifiability.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A robot as Python sees it: the Robot and, per measurement, its identifiability
// analysis (computed once, on first use).
struct PyRobot {
  std::shared_ptr<const Robot> robot;
  mutable std::map<Measurement, IdentifiabilityReport> reports;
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
// The i-th row of a (N, width) array (or the vector itself) as an Eigen vector.
Eigen::VectorXd row(const Array& a, std::size_t i, int width);

void bind_calibration(py::module_& m);

}  // namespace kinegen::python
