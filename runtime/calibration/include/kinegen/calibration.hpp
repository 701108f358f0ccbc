// kinegen's calibration in one header (as ceres/ceres.h): load a robot and
// its measurements, identify the error parameters, write the calibrated file.
//
//   auto arm = kinegen::load_robot("arm.yaml");
//   kinegen::Measurements m = kinegen::read_measurements("poses.csv", arm->model(), &warnings);
//   kinegen::CalibrationOptions options;                 // options.validate(&why) before any work
//   kinegen::CalibrationResult result = kinegen::calibrate(*arm, m, options);
//   // result.errors (6 per frame, docs/error-model.md), result.stddev, result.rms_before, result.rms_after
//   std::string text = kinegen::calibrated_robot_text(arm->model(), result.errors, "calibrated");
//
// Also: simulated campaigns (campaign.hpp), pose planning, sensor frames, fixed
// points, the arm's own cameras and loops of a tree. Link kinegen::calibration
// (find_package(kinegen COMPONENTS calibration)).
#pragma once

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/iso9283.hpp"
#include "kinegen/calibration/loop.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/tree.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics.hpp"
