// The structure analytic IK rests on for 6-joint arms whose last three axes
// meet in a point (Pieper's reduction), read from a chain model. The run-time
// solver (ik.cpp) and the generator's emitted ik() both start from it, so the
// generated code and the generic solver reduce the same way.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

// Everything constant in the reduction. Joint i's motion angle is
// theta_i = q_i + offset_i; joint 3's variable x is its angle or travel
// (offset included). Frames: "joint 1's frame" is base * before_1.
struct SphericalWrist {
  Eigen::Isometry3d base_inverse;  // (base * before_1)^-1
  Eigen::Isometry3d tool_inverse;  // tool^-1
  Eigen::Vector3d wrist_in_6;      // the wrist centre in frame 6 (after joint 6, before the tool)
  // Joint 1's after and joint 2's before, folded: frame 2 (before its motion) in frame 1 (after its motion).
  Eigen::Matrix3d R1;
  Eigen::Vector3d t1;
  // The two quantities invariant under joint 1, |p_w|^2 and p_w.z, are linear in
  // g = Rz(theta2) h(x) (x, y): rows of M are w = R1^T t1 (x, y) and R1's third row (x, y).
  Eigen::Vector3d w, r3;
  Eigen::Matrix2d M;
  bool full_rank = true;
  Eigen::Vector2d left_null = Eigen::Vector2d::Zero();  // when not full rank: left_null^T M = 0
  int line_row = 0;                                     // the row of M used as a line when not full rank
  // The wrist centre in frame 2 (before joint 2's motion) as a function of x:
  // h = P + cos(x) U + sin(x) V (revolute joint 3) or P + x U (prismatic).
  bool prismatic3 = false;
  double scale3 = 1;  // the travel scale of a prismatic joint 3 (the reach)
  Eigen::Vector3d P, U, V;
  Eigen::Matrix3d before3_to_motion;  // rotation of after_2 * before_3
  Eigen::Matrix3d after3;             // rotation of joint 3's after
  // Wrist rotation: B4 Rz(theta4) C45 Rz(theta5) C56 Rz(theta6) A6 = R_3^T R_target.
  Eigen::Matrix3d B4, C45, C56, A6;
  std::array<double, 6> offset{};
};

// The structure, or nothing with the reason in `why_not` when the robot is not a
// 6-joint arm with revolute joints 1, 2, 4, 5, 6, joint 3 revolute or
// prismatic, and joint axes 4, 5, 6 meeting in one point. Joint axes may point
// anywhere (URDF): each joint's frames are turned so that it moves about z.
std::optional<SphericalWrist> find_spherical_wrist(const ChainModel& model, std::string* why_not);

// Whether the wrist centre's component along joint 2's axis is a constant
// (joint 2's axis perpendicular to joint 1's, joint 3 moving in the plane normal
// to joint 2's axis, and moving the wrist centre): the generator's decoupled
// method (docs/ik.md) applies, else Pieper's general reduction.
bool decoupled_shoulder(const SphericalWrist& w, double reach);

}  // namespace kinegen
