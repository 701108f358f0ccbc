// Measurement files as instruments export them (docs/calibration.md, "Tracker
// files"): columns chosen by header name, any delimiter, decimal comma or
// point, positions in any length unit, orientations as rotation vectors,
// unit quaternions or Euler angles in a stated sequence and unit, optional
// per-row standard deviations (weights for the calibration). Other columns
// are ignored (and named once in the notes). The format is a small YAML file.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "kinegen/core/tree_model.hpp"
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
  double position_scale = 1;  // the file's length unit in the robot's
  // Orientation: none, "rotation_vector", "quaternion" (columns w, x, y, z in
  // that order) or "euler" (sequence of axes: upper case intrinsic, lower case
  // extrinsic, as scipy's from_euler), angles in rad or deg.
  std::string orientation;
  std::vector<std::string> orientation_columns;
  std::string euler_sequence = "XYZ";
  double angle_scale = 1;  // to rad
  // Standard deviations per row: none, one column for the three coordinates,
  // or three; position in the position unit, orientation in the angle unit.
  std::vector<std::string> position_sigma, orientation_sigma;
  double joint_scale = 1;  // joint angles to rad (joint_unit: deg)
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

// Points on several links of a tree, seen by one instrument in one frame
// (motion capture, a tracker with several reflectors: docs/trees.md). The
// format file is the tracker format's, with `points` instead of `positions`:
// each point names its link and its three columns,
//   points: [{link: left_board, columns: [lx, ly, lz]}, {link: head_link, columns: [hx, hy, hz], name: head}]
// and the measurement file's header names URDF joints (every moving joint of
// a point's way from the base link needs a column or a held value). Each
// point's chain runs from `base` to its link (tree_chain).
struct TreePointColumns {
  std::string name;  // `name`, or the columns "lx,ly,lz"
  std::string link;
  std::array<std::string, 3> columns;
  TreeChain chain;  // base -> link
};
struct TreePointsFormat {
  char delimiter = ',';
  char decimal = '.';
  std::string base;  // the chains' first link
  std::vector<TreePointColumns> points;
  double position_scale = 1;  // the file's length unit in metres (a tree is in metres)
  double joint_scale = 1;     // joint angles to rad (joint_unit: deg)
};
// Reads the format file: delimiter, decimal, joint_unit, position_unit and
// points (each {link, columns[, name]}). Throws MeasurementFileError (the
// format file's line and key) for a link that is not in the tree, a point's
// way from `base` that has no moving joint or passes a joint no chain may pass,
// two points of one name, and the tracker format's own rules.
TreePointsFormat read_tree_points_format(const std::string& path, const TreeModel& tree, const std::string& base);
// Each point's rows (its chain's joint values, its position in metres), hidden
// points (three empty cells) as read_tracker_points skips them. `held`: joints
// the file has no column for. Throws MeasurementFileError (file, line, column)
// for a point column or joint column missing, a joint with a column and a
// held value, a cell that is not a finite number, a point empty on every row.
std::vector<Measurements> read_tree_points(const std::string& path, const TreeModel& tree, const TreePointsFormat& format,
                                           const std::map<std::string, double>& held, std::vector<std::string>* notes);

}  // namespace kinegen
