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
  // Several points per pose (`positions`: markers or reflectors on the tool
  // link, all measured in the same pose): the columns of each; empty for one
  // point (`position`).
  std::vector<std::array<std::string, 3>> positions;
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

// The format file: delimiter, decimal, joints, joint_unit (rad | deg), position
// or positions (a list of points, each 3 column names; positions only: no
// orientation or sigma), position_unit (mm | m), orientation {type, columns,
// sequence, unit (deg | rad)}, sigma {position, orientation}. Throws
// MeasurementFileError.
TrackerFormat read_tracker_format(const std::string& path, const ChainModel& model);

// Throws MeasurementFileError "FILE:LINE:COLUMN: column: reason" for a missing
// column, a cell that is not a number, or no rows. `notes` gets the ignored
// columns. A format with `positions` is refused (read_tracker_points).
Measurements read_tracker_measurements(const std::string& path, const ChainModel& model, const TrackerFormat& format,
                                       std::vector<std::string>* notes);

// Several points per pose (a format with `positions`): for each point, the
// rows that see it. A point is hidden in a row when its three cells are empty
// (a marker the cameras lost); rows that see no point are skipped (a note).
// Throws MeasurementFileError as read_tracker_measurements does, and for a
// point with one or two of its cells empty (naming the cell) or empty on
// every row (naming its header cell).
std::vector<Measurements> read_tracker_points(const std::string& path, const ChainModel& model, const TrackerFormat& format,
                                              std::vector<std::string>* notes);

}  // namespace kinegen
