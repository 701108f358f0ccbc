// The standard DH table of a general chain (as read from a URDF): frames
// placed on the joint axes by the common-normal construction, the rest in the
// base and tool transforms. The table is checked by forward kinematics before
// it is returned.
#pragma once

#include <optional>
#include <string>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

// A YAML robot file (docs/robot-format.md; lengths in the model's unit,
// angles in degrees) with the same forward kinematics as `model`, or nullopt
// with the reason in `why_not` (the check failed); a standard or a modified
// (Craig) DH table.
std::optional<std::string> dh_robot_text(const ChainModel& model, std::string* why_not,
                                         DhConvention convention = DhConvention::Standard);

}  // namespace kinegen
