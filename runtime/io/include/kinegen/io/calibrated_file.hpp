// Calibrated robot files: the nominal robot file with the identified error
// parameters in an `errors` section (file units), which every command reads
// back as the calibrated arm (docs/calibration.md).
#pragma once

#include <Eigen/Core>
#include <string>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

// Text of a calibrated robot file: the nominal file with an `errors` section
// (file units), replacing one written before.
std::string calibrated_robot_text(const ChainModel& model, const Eigen::VectorXd& errors, const std::string& comment);

}  // namespace kinegen
