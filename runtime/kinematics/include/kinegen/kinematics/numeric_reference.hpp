// The numeric reference: kinematics evaluated at run time from a ChainModel by
// plain matrix products. It shares nothing with the generated code except the
// model, so agreement between the two checks the generator's derivation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "kinegen/core/chain_model.hpp"

namespace kinegen::numeric {

// Link frames T_0 (the base frame) ... T_n in the world frame.
std::vector<Eigen::Isometry3d> frames(const ChainModel& model, const Eigen::VectorXd& q);
// Tool pose in the world frame: base * A_1(q_1) ... A_n(q_n) * tool.
Eigen::Isometry3d fk(const ChainModel& model, const Eigen::VectorXd& q);
// Geometric Jacobian (6 x n) of the tool point in the world frame: rows 0-2 the
// linear velocity of the tool origin, rows 3-5 the angular velocity.
Eigen::MatrixXd jacobian(const ChainModel& model, const Eigen::VectorXd& q);
// The same from the frames before each joint (frames[i] precedes joint i, the
// last one is the flange), as `frames` gives them or with error transforms in.
Eigen::MatrixXd jacobian_from_frames(const ChainModel& model, const std::vector<Eigen::Isometry3d>& frames);

// Tool pose with the error model: base E_0 A_1 E_1 ... A_n E_n tool, with
// exact rigid error transforms (eps has 6(n+1) entries, see error_model.hpp).
Eigen::Isometry3d fk_errors(const ChainModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& eps);
// d(tool pose)/d eps at eps = 0 (6 x 6(n+1)): rows 0-2 the tool position, rows
// 3-5 the small rotation vector, both in the world frame.
Eigen::MatrixXd error_jacobian(const ChainModel& model, const Eigen::VectorXd& q);
// The same from the frames just after each error transform (world frame) and
// the tool transform: a twist of frame k moves the tool point by v + w x lever.
Eigen::MatrixXd error_jacobian_from_frames(const std::vector<Eigen::Isometry3d>& error_frames, const Eigen::Isometry3d& tool);

// Motion of one joint (rotation about / translation along its axis by value).
Eigen::Isometry3d joint_motion(const Joint& joint, double value);

}  // namespace kinegen::numeric
