// The summaries (calibration_result.hpp) of the arm's calibrate modes, for the
// CLI and Python: an instrument in the world frame, sensor frames, several
// points per pose, fixed points, the arm's cameras (a board or natural features). A tree's loops: loop_result.hpp.
// The caller sets the outputs it wrote (set_output) and adds its notes and warnings.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/report/calibration_result.hpp"

namespace kinegen::report {

// Measurements in the robot's world frame (`calibrate --measurements`).
CalibrationSummary instrument_summary(const ChainModel& model, const Measurements& m, const CalibrationResult& r,
                                      CalibrationMethod method, RobustLoss loss, const std::vector<std::string>& sources);

// Each series (named by `files`) in its sensor's frame, the frames identified with the arm (mounts "sensor-frame").
CalibrationSummary sensor_frames_summary(const ChainModel& model, const std::vector<Measurements>& series,
                                         const std::vector<std::string>& files, const SeriesCalibration& c);

// Several points per pose (a tracker format with `positions`; `columns[p]`
// names point p) in the world frame (mode "instrument") or, with c.frames, in
// one sensor frame per file (mode "sensor-frames", the frames as mounts
// "sensor-frame"): each point on the last link is a point with parent "last link".
CalibrationSummary tool_points_summary(const ChainModel& model, const std::vector<std::array<std::string, 3>>& columns,
                                       const std::vector<std::string>& files, const ToolPointsCalibration& c);

// Contacts at fixed points (`points`), the known distances checked after: section "fixed_points".
CalibrationSummary fixed_points_summary(const ChainModel& model, const PointContacts& contacts, std::size_t known_distances,
                                        const PointCalibration& c, const PointEvaluation& after);
// A PointEvaluation as JSON ({points: {name: {spread_rms, count}}, distances, spread_rms}; also validate --points).
nlohmann::ordered_json point_evaluation_json(const PointEvaluation& e);

// What a camera calibration saw: the section "cameras".
struct CameraViewsSeen {
  bool features = false;              // natural features instead of a board
  std::string images;                 // the --images pattern(s)
  std::string board;                  // a board: its corners and squares
  std::size_t views = 0;              // camera views used
  std::vector<std::string> left_out;  // a board: images with no board; features: images that matched too little
  std::size_t features_found = 0;     // features: how many were identified
  bool touches = false;               // a board: tool-point touches of its corners were fitted
};
// A camera calibration's measurement, sources, residuals (reprojection, px) and section "cameras".
void add_camera_views(CalibrationSummary& s, const CameraArmCalibration& c, const CameraViewsSeen& seen);

// The arm from its own cameras: the mounts "camera" (on the tool) and, with a board, "target" (in the world).
CalibrationSummary camera_summary(const ChainModel& model, const CameraArmCalibration& c, const CameraViewsSeen& seen);

}  // namespace kinegen::report
