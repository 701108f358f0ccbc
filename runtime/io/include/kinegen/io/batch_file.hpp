// The batch files of fk, jacobian and ik (docs/cli.md): one CSV row out per
// row in, so that a script pays the start-up once for many configurations.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

// Configurations (read_configurations) with the tool pose of each: header
// q1..qn,x,y,z,r11..r33; by the robot's batch kernels (Robot::fk_many).
std::string fk_batch_text(const Robot& robot, const std::vector<Eigen::VectorXd>& rows);
// With the geometric Jacobian of each, row-major: header q1..qn,j1_1..j6_n (Robot::jacobian_many).
std::string jacobian_batch_text(const Robot& robot, const std::vector<Eigen::VectorXd>& rows);
// "" or one warning for the rows outside the joint limits: how many, and the
// first (its line in `file`, the joint, its value and limits).
std::string outside_limits_warning(const ChainModel& model, const std::vector<Eigen::VectorXd>& rows, const std::string& file);

// IK targets: header x,y,z,roll,pitch,yaw (URDF rpy in rad), one row per target (read_rows).
std::vector<Eigen::VectorXd> read_ik_targets(const std::string& path);
// One IK batch row out: the target's six values, whether it is reachable, the
// solution count, and the chosen solution with its residuals (`chosen` null:
// empty cells).
struct IkBatchRow {
  Eigen::VectorXd target;
  int solutions = 0;
  const Eigen::VectorXd* chosen = nullptr;
  double position_residual = 0, rotation_residual = 0;
};
// Header x,y,z,roll,pitch,yaw,reachable,solutions,q1..qn,position_residual,rotation_residual.
std::string ik_batch_header(const ChainModel& model);
void append_ik_batch_row(std::string& text, const ChainModel& model, const IkBatchRow& row);

}  // namespace kinegen
