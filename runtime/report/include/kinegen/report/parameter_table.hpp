// The identified parameters and why the others are not, as every calibration
// report's HTML shows them (calibrate --report, calibrate --images --report, the demo).
#pragma once

#include <Eigen/Core>
#include <string>

#include "kinegen/calibration/calibrate.hpp"

namespace kinegen::report {

// The table of `result`'s identified parameters (estimate, std. dev., unit: rad or the robot's length unit),
// with `truth` beside each estimate when given (a simulation's hidden errors, in the same units: the demo),
// then the eliminated ones with their rule, explanation and what absorbs them.
std::string parameter_tables_html(const Robot& robot, const CalibrationResult& result, const Eigen::VectorXd* truth = nullptr);

}  // namespace kinegen::report
