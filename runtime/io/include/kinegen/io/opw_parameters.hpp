// OPW parameters (Brandstoetter, Angerer, Hofbaur 2014; opw_kinematics and
// MoveIt's OPW plugin) of an arm with an ortho-parallel base and a spherical
// wrist: joint 1 the base z axis, joints 2 and 3 parallel and perpendicular to
// it, joints 4, 5, 6 meeting in one point, the tool on joint 6's axis with its
// z along it. Derived from the chain's joint axes, then checked by forward
// kinematics against the chain before they are returned.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

struct OpwParameters {
  // Lengths in the model's unit.
  double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;
  std::array<double, 6> offsets{};  // rad; OPW's joint value is q_i * sign_i - offset_i
  std::array<int, 6> sign_corrections{1, 1, 1, 1, 1, 1};
};

// The parameters, or nullopt with the first condition that fails in `why_not`
// (or how far OPW's forward kinematics with them is from the chain's).
std::optional<OpwParameters> opw_parameters(const ChainModel& model, std::string* why_not);

// OPW's forward kinematics: base to tool, q in the chain's joint values.
Eigen::Isometry3d opw_forward(const OpwParameters& p, const Eigen::Matrix<double, 6, 1>& q);

// The parameters as MoveIt's OPW plugin reads them (kinematics.yaml keys),
// lengths in metres as ROS has them, with a header saying where they came from.
std::string opw_yaml(const OpwParameters& p, const ChainModel& model);

}  // namespace kinegen
