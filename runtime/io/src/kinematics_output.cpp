#include "kinegen/io/kinematics_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace kinegen {

namespace {

using json = nlohmann::ordered_json;

json rows_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

// What both answers start with: the robot, its back end, the units and the joint values.
json header_json(const Robot& robot) {
  const ChainModel& model = robot.model();
  return {{"robot", model.name},
          {"backend", robot.backend()},
          {"units", {{"length", to_string(model.length_unit)}, {"angle", "rad"}}}};
}

}  // namespace

std::string matrix_text(const Eigen::MatrixXd& m, const std::string& indent) {
  std::string text;
  for (int r = 0; r < m.rows(); ++r) {
    text += indent;
    for (int c = 0; c < m.cols(); ++c) {
      const double v = std::abs(m(r, c)) < 5e-9 ? 0.0 : m(r, c);  // no "-0.00000000" for rounding noise
      text += fmt::format(" {:>14.8f}", v);                       // a separating space even for 1e6-mm coordinates
    }
    text += "\n";
  }
  return text;
}

std::string fk_json(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::Isometry3d pose = robot.fk(q);
  json out = header_json(robot);
  out["q"] = std::vector<double>(q.data(), q.data() + q.size());
  out["rotation"] = rows_json(pose.linear());
  out["translation"] = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
  return out.dump(2) + "\n";
}

std::string fk_text(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::Isometry3d pose = robot.fk(q);
  return fmt::format("{} tool pose ({} backend; lengths in {}):\n", robot.model().name, robot.backend(),
                     to_string(robot.model().length_unit)) +
         matrix_text(pose.matrix().topRows(3));
}

std::string jacobian_json(const Robot& robot, const Eigen::VectorXd& q) {
  json out = header_json(robot);
  out["rows"] = "linear velocity (length/rad or length/length) then angular velocity (rad/rad)";
  out["q"] = std::vector<double>(q.data(), q.data() + q.size());
  out["jacobian"] = rows_json(robot.jacobian(q));
  return out.dump(2) + "\n";
}

std::string jacobian_text(const Robot& robot, const Eigen::VectorXd& q) {
  return fmt::format(
             "{} geometric Jacobian in the world frame ({} backend); rows 1-3 linear [{} per joint unit], rows 4-6 "
             "angular:\n",
             robot.model().name, robot.backend(), to_string(robot.model().length_unit)) +
         matrix_text(robot.jacobian(q));
}

}  // namespace kinegen
