// Target poses on disk: what a camera on link A of a tree reports of a target
// on link B (a board's pose from PnP, a fiducial marker's), at joint values,
// for calibrating the loop A -> B (docs/trees.md). CSV: a header of URDF joint
// names, one column each for every moving joint on the loop's way (others may
// be there too: their values do not move the loop), then x,y,z,qx,qy,qz,qw:
// the target's pose in the camera's frame, in metres, the rotation as a unit
// quaternion. Errors name the file, line, column and column name (MeasurementFileError).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/measurement_file.hpp"

namespace kinegen {

// The pose columns after the joints, in order.
inline constexpr const char* kTargetPoseColumns[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};

// Rows as pose measurements of the loop's chain (its joints' values in its
// order; position in metres, rotation as a rotation vector in A's frame).
// `held`: values for moving joints of the way that the file has no column for
// (--joint NAME=VALUE); every other joint of the way needs its column. Throws
// MeasurementFileError for a header name that is not a joint of the tree, a
// repeated column, a missing joint of the way, a pose column missing or out of
// order, a cell that is not a finite number, a quaternion whose norm is not 1
// (within 1e-3), and a held joint that is not on the way or has a column too.
Measurements read_target_poses(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                               const std::map<std::string, double>& held = {});
// The same format (the loop chain's joints, then the pose).
void write_target_poses(const std::string& path, const ChainModel& loop, const Measurements& m);

// "NAME=VALUE" (--joint): throws std::invalid_argument naming what is wrong.
std::pair<std::string, double> parse_joint_value(const std::string& text);

}  // namespace kinegen
