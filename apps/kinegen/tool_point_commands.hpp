// calibrate and validate with several points per pose (tool_point_commands.cpp):
// a tracker format with `positions` (markers or reflectors on the tool link),
// in the world frame or one sensor frame per file.
#pragma once

#include <string>
#include <vector>

#include "cli.hpp"
#include "kinegen/calibration/solver.hpp"

namespace kinegen::cli {

// Whether the --format file gives several points per pose (read once more by the command that takes it).
bool gives_tool_points(const std::string& format, const ChainModel& model);

struct ToolPointInputs {
  std::vector<std::string> files;  // one series per file
  std::string format, out, frames_out, points_out;
  bool sensor = false;
  PoseWeights pose_weights = PoseWeights::Reach;
};
// Prints (text or JSON) and writes the calibration: the calibrated robot file
// (E_n 0: the points replace the tool point) to `out`, each point on the last
// link to `points_out`, the sensor frames to `frames_out`.
int calibrate_with_tool_points(const Robot& robot, const ToolPointInputs& in, bool as_json);

struct ToolPointValidation {
  std::string measurements, format, points, frames;
  int series = 0;
  bool sensor = false;
};
// Scores each point and all of them: the calibrated arm with the points of
// `points` (calibrate --tool-points-out), the nominal arm with offsets (and, in
// a sensor frame, the frame) fitted on these rows.
int validate_with_tool_points(const Robot& nominal, const Robot& calibrated, const ToolPointValidation& v, bool as_json);

}  // namespace kinegen::cli
