// The read-back check of calibrated robot files (io internal; calibrated_file.cpp
// and calibrated_urdf.cpp share it).
#pragma once

#include "kinegen/core/chain_model.hpp"

namespace kinegen::calibrated_detail {

// Whether `reread` (the written file, parsed) is the arm `total` (the robot
// with its identified errors and joint terms): the same joint-term
// coefficients, and the same tool pose of the full model (geometry and terms,
// each on its own joint_term_geometry) at the zero and limit configurations and
// 20 random ones, to 1e-9 of the reach.
bool same_calibrated_arm(const ChainModel& reread, const ChainModel& total);

}  // namespace kinegen::calibrated_detail
