// What calibrate_arm_from_cameras and calibrate_arm_from_features check
// (internal to pipelines): inputs that contradict each other before any
// solve, and the likely cause of a fit far outside its noise model
// (calibration/camera_arm.hpp's check_camera_fit), each hypothesis confirmed
// by a fit that is within the noise model once the input is corrected.
#pragma once

#include <string>
#include <vector>

#include "kinegen/pipelines/arm_cameras.hpp"

namespace kinegen::pipelines::detail {

// A camera file whose baseline is longer than the arm's reach (a pair that
// rides on the tool is smaller than the arm): std::invalid_argument, saying
// when its lengths look 1000 times too large for its unit.
void check_rig_scale(const ChainModel& model, const vision::StereoRig& rig);

// Right images that show what the left ones show: at more than half of the
// poses with both, the board's corners agree within the detector's noise,
// where the rig's baseline would shift them (std::invalid_argument).
void check_distinct_stereo_corners(const vision::StereoRig& rig, const vision::Board& board,
                                   const std::vector<ArmCameraPose>& poses, double pixel_sigma);

// The same for natural features: a right image equal to its left one
// (mean absolute difference under half a grey level, less than any sensor noise).
void check_distinct_stereo_images(const std::vector<ArmImages>& poses);

// The likely cause of a board fit far outside its noise model: the camera
// file's lengths in another unit, the left and right images swapped, touches
// that name other corners than the tool was at (two labels swapped, the
// corners of the transposed board, counted from the other end); each tried by
// a fit with the input corrected. A sentence, or a list of what to check.
std::string likely_cause(const Robot& robot, const vision::StereoRig& rig, const vision::Board& board,
                         const std::vector<ArmCameraPose>& poses, const CameraViews& views, const CalibrationOptions& options);

}  // namespace kinegen::pipelines::detail
