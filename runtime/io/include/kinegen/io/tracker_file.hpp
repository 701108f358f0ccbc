// Measurement files as instruments export them (docs/calibration.md, "Tracker
// files"): columns chosen by header name, any delimiter, decimal comma or
// point, positions in any length unit, orientations as rotation vectors,
// unit quaternions or Euler angles in a stated sequence and unit, optional
// per-row standard deviations (weights for the calibration). Other columns
// are ignored (and named once in the notes). The format is a small YAML file.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "kinegen/io/measurement_file.hpp"

namespace kinegen {

struct TrackerFormat {
  char delimiter = ',';
  char decimal = '.';
  std::vector<std::string> joints;  // empty: q1..qn
  std::array<std::string, 3> position = {"x", "y", "z"};
  double position_scale = 1;        // the file's length unit in the robot's
  // Orientation: none, "rotation_vector", "quaternion" (columns w, x, y, z in
  // that order) or "euler" (sequence of axes: upper case intrinsic, lower case
  // extrinsic, as scipy's from_euler), angles in rad or deg.
  std::string orientation;
  std::vector<std::string> orientation_columns;
  std::string euler_sequence = "XYZ";
  double angle_scale = 1;           // to rad
  // Standard deviations per row: none, one column for the three coordinates,
  // or three; position in the position unit, orientation in the angle unit.
  std::vector<std::string> position_sigma, orientation_sigma;
  double joint_scale = 1;           // joint angles to rad (joint_unit: deg)
};

// The format file: delimiter, decimal, joints, joint_unit (rad | deg), position,
// position_unit (mm | m), orientation {type, columns, sequence, unit (deg | rad)},
// sigma {position, orientation}. Throws MeasurementFileError.
TrackerFormat read_tracker_format(const std::string& path, const ChainModel& model);

// Throws MeasurementFileError "FILE:LINE:COLUMN: column: reason" for a missing
// column, a cell that is not a number, or no rows. `notes` gets the ignored columns.
Measurements read_tracker_measurements(const std::string& path, const ChainModel& model, const TrackerFormat& format,
                                       std::vector<std::string>* notes);

}  // namespace kinegen
