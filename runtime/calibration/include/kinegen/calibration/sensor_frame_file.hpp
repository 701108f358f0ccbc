// The sensor-frames file (`calibrate --frame sensor --frames-out`, read by
// `validate --frames`): world_from_sensor of each measurement series, in YAML.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "kinegen/calibration/sensor_frames.hpp"

namespace kinegen {

// The file's text: units, then one frame per series (`series` names each, in
// order): xyz and rpy (as in URDF), their standard deviations, the residual RMS
// and the row count; and the registration baseline's frame (c.registration_frames).
std::string sensor_frames_text(const ChainModel& model, const std::vector<std::string>& series, const SeriesCalibration& c);
// Writes it atomically (core/atomic_file.hpp; OutputError).
void write_sensor_frames(const std::string& path, const ChainModel& model, const std::vector<std::string>& series,
                         const SeriesCalibration& c);

// world_from_sensor of each series of a sensor-frames file, read as every
// input file is (size, binary and UTF-8 checks; MeasurementFileError naming the
// file, line and key).
std::vector<Eigen::Isometry3d> read_sensor_frames(const std::string& path);
// The registration baseline's frame of each series (a frame's `registration:
// {xyz, rpy}`, written when the calibration fitted one), or none when a frame lacks it.
std::vector<Eigen::Isometry3d> read_registration_frames(const std::string& path);

// A series measured in a sensor's frame, in the world frame of `robot` (its
// identified errors applied by the robot itself): through the best rigid fit of
// the robot's positions (register_series), or through `world_from_sensor`
// (an identified frame, read_sensor_frames) when one is given.
Measurements in_world_frame(const Robot& robot, const Measurements& series, const Eigen::Isometry3d* world_from_sensor = nullptr);

}  // namespace kinegen
