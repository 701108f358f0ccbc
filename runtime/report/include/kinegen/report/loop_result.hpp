// What a loop calibration says (`kinegen calibrate ROBOT.urdf --loop A:B
// --target-poses FILE`), as JSON and as text: the loop's way, its parameters
// with what each is in the tree, the eliminated ones and why, the fits of
// the nominal, registered and calibrated loop, and how the solve ended. The
// CLI and Python print these; docs/trees.md describes the schema.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinegen/calibration/loop.hpp"
#include "kinegen/core/tree_model.hpp"

namespace kinegen::report {

struct LoopRun {
  const TreeModel& tree;
  const TreeChain& loop;
  const LoopCalibration& result;
  std::size_t poses = 0;
  std::string source;  // the target-pose file
  std::string out;     // the calibrated URDF written, or ""
  std::vector<std::string> warnings;
};

nlohmann::ordered_json loop_fit_json(const LoopFit& fit);
nlohmann::ordered_json loop_calibration_json(const LoopRun& run);
std::string loop_calibration_text(const LoopRun& run);

}  // namespace kinegen::report
