// Loops through a URDF tree (loop_commands.cpp; docs/trees.md): calibrate and
// validate ROBOT.urdf --loop A:B --target-poses FILE [--joint NAME=VALUE]...
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cli.hpp"
#include "parameter_options.hpp"
#include "kinegen/calibration/calibrate.hpp"

namespace kinegen::cli {

struct LoopInputs {
  std::string target_poses;         // the target-pose file
  std::vector<std::string> joints;  // --joint NAME=VALUE: joints the file has no column for
  Prior prior = Prior::Relevance;
  PoseWeights pose_weights = PoseWeights::Estimated;
  ParameterOptions parameters;
  JointTermSet terms = JointTermSet::None;  // --terms: harmonics only on a loop
};

// Identifies the loop's errors; writes the calibrated URDF of the whole tree
// to `out` and the report to `report` (nothing is written when anything is refused).
int calibrate_through_loop(const RobotArgument& robot, const LoopInputs& in, const std::string& out, const std::string& report,
                           bool as_json);

// The target-pose errors of the nominal loop, of the nominal loop with the
// calibration's registration (its mounts alone fitted on its own rows, stored
// in the calibrated file) and of the calibrated loop, on the rows of `in`.
int validate_through_loop(const RobotArgument& robot, const std::string& calibration, const LoopInputs& in, bool as_json);

}  // namespace kinegen::cli
