// calibrate and validate with several points per pose (tool_point_commands.cpp):
// a tracker format with `positions` (markers or reflectors on the tool link),
// in the world frame or one sensor frame per file.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "cli.hpp"
#include "kinegen/calibration/calibrate.hpp"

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

// simulate --marker X,Y,Z...: the CSV of several points per pose on the arm
// with errors `truth` (q1..qn, then x1,y1,z1, x2,y2,z2, ...; a hidden point's
// cells empty, with probability `hidden`, at least one seen per row), for a
// format `positions: [[x1, y1, z1], ...]`. The markers (`--marker` texts)
// are in the last link's frame, length unit (UsageError otherwise).
std::string simulated_markers_csv(const Robot& robot, const Eigen::VectorXd& truth, const std::vector<Eigen::VectorXd>& qs,
                                  const std::vector<std::string>& markers, double noise, double hidden, std::mt19937_64& rng);

}  // namespace kinegen::cli
