// The read-back check of calibrated robot files (io internal; calibrated_file.cpp
// and calibrated_urdf.cpp share it).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kinegen/core/chain_model.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace kinegen::calibrated_detail {

// Whether `reread` (the written file, parsed) is the arm `total` (the robot
// with its identified errors and joint terms): the same joint-term
// coefficients, and the same tool pose of the full model (geometry and terms,
// each on its own joint_term_geometry) at the zero and limit configurations and
// 20 random ones, to 1e-9 of the reach.
bool same_calibrated_arm(const ChainModel& reread, const ChainModel& total);

// A registration baseline in a calibrated URDF (validate's registration row):
// E_0 and E_n, 6 error parameters each, as the attributes mount_a and mount_b
// (a loop's two mounts in <kinegen_loop>; a chain's base and tool in
// <kinegen_registration>). Nothing for an empty `registration`.
std::vector<std::pair<std::string, std::string>> mount_attributes(const Eigen::VectorXd& registration, int dof);
// The errors an element's mount_a and mount_b hold (E_0 and E_n set, the rest
// 0); RobotFileError "TAG.mount_a: expected 6 error parameters" otherwise.
Eigen::VectorXd mount_errors(const tinyxml2::XMLElement& e, int dof, const std::string& path, const std::string& tag);
// The registration a calibrated chain URDF stores (<kinegen_registration/>), or nothing.
std::optional<Eigen::VectorXd> chain_registration(const ChainModel& model);

}  // namespace kinegen::calibrated_detail
