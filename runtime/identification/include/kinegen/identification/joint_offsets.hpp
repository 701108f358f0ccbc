// A calibration's joint zero offsets where a controller takes them: the
// `joint_offsets` list that ends kinegen export's YAML formats.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

// The calibration of `nominal` (errors `errors`; when they are all zero, those
// between `nominal` and `calibrated`, as for a calibrated URDF, which holds its
// geometry and not its errors) as a commented YAML `joint_offsets: [...]` line:
// each joint's offset is its one error parameter (joint_offset_parameters;
// rad, or deg when `degrees`, the length unit for prismatic joints). Empty,
// with a warning in `warnings`, when a joint's offset is no single parameter;
// a warning too when the calibration changes other parameters than the offsets
// and the registration's.
std::string joint_offsets_yaml(const ChainModel& nominal, const ChainModel& calibrated, Eigen::VectorXd errors, bool degrees,
                               std::vector<std::string>* warnings);

}  // namespace kinegen
