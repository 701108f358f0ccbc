// kinegen fk and jacobian's answer for one configuration, as JSON or as text
// (the batch CSV of many configurations is io/batch_file.hpp).
#pragma once

#include <Eigen/Core>
#include <string>

#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

// The tool pose at `q`: JSON (robot, backend, units, q, rotation rows, translation) ending in a newline,
// or text (a title line and the 3 x 4 [R | p]).
std::string fk_json(const Robot& robot, const Eigen::VectorXd& q);
std::string fk_text(const Robot& robot, const Eigen::VectorXd& q);
// The geometric Jacobian in the world frame at `q` (rows: linear then angular velocity), as JSON or text.
std::string jacobian_json(const Robot& robot, const Eigen::VectorXd& q);
std::string jacobian_text(const Robot& robot, const Eigen::VectorXd& q);
// A matrix as text, one row a line after `indent`, each entry " %14.8f" (rounding noise below 5e-9 printed as 0).
std::string matrix_text(const Eigen::MatrixXd& m, const std::string& indent = "  ");

}  // namespace kinegen
