// Calibration from the arm's own cameras with natural features (internal to
// the calibration component; camera_arm.cpp hands CameraViews::unknown_points
// here): the features' positions are unknowns next to the arm's errors, the
// joint terms and the mount.
#pragma once

#include <vector>

#include "kinegen/calibration/camera_arm.hpp"

namespace kinegen::calibration_detail {

// `kept`: the error parameters the views can identify (a board's analysis: the
// features absorb E_0 as a board's pose does); `columns`: the joint-term columns.
CameraArmCalibration calibrate_with_features(const Robot& robot, const CameraViews& views, const std::vector<int>& kept,
                                             std::vector<int> columns, int max_iterations);

}  // namespace kinegen::calibration_detail
