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

// How messages name a held joint and say how to hold one: the CLI's
// "--joint NAME" and "--joint NAME=VALUE", Python's "joints['NAME']" and
// "joints={'NAME': VALUE}" ({} is the joint's name).
struct HeldJointWords {
  std::string label = "--joint {}";
  std::string hint = "--joint {}=VALUE";
};

// Rows as pose measurements of the loop's chain (its joints' values in its
// order; position in metres, rotation as a rotation vector in A's frame).
// `held`: values for moving joints of the way that the file has no column for
// (--joint NAME=VALUE); every other joint of the way needs its column. Throws
// MeasurementFileError for a header name that is not a joint of the tree, a
// repeated column, a missing joint of the way, a pose column missing or out of
// order, a cell that is not a finite number, a quaternion whose norm is not 1
// (within 1e-3), a position out of scale with the loop, and a held joint that
// is not on the way or has a column too.
Measurements read_target_poses(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                               const std::map<std::string, double>& held = {}, const HeldJointWords& words = {});

// Postures of the loop without poses (the --poses file of calibrate --loop
// --images): a header of URDF joint names, the same rules as
// read_target_poses's joint columns, one row of values per posture; each
// row's values in the loop chain's order.
std::vector<Eigen::VectorXd> read_loop_postures(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                                                const std::map<std::string, double>& held = {}, const HeldJointWords& words = {});

// Target poses given in memory (the Python module): `joints` names the joint
// of each of q's values as the file's header does, the positions are in
// metres and the quaternions (qx, qy, qz, qw), one row each.
struct TargetPoseArrays {
  std::vector<std::string> joints;
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> position;
  std::vector<Eigen::Vector4d> quaternion;
};
// The names of the arrays in messages ("q: row 3: ...").
struct TargetPoseArrayNames {
  std::string joints = "joint_names", q = "q", position = "positions", quaternion = "quaternions";
};
// read_target_poses's rules on arrays, by the same checks: throws
// std::invalid_argument naming the array, its row (0-based) and the joint.
Measurements target_poses_of(const TargetPoseArrays& rows, const TreeModel& tree, const TreeChain& loop,
                             const std::map<std::string, double>& held = {}, const HeldJointWords& words = {},
                             const TargetPoseArrayNames& names = {});
// The same format (the loop chain's joints, then the pose).
void write_target_poses(const std::string& path, const ChainModel& loop, const Measurements& m);

// Postures of a tree for a loop (plan-poses --loop writes them, simulate
// --loop --configurations reads them; docs/trees.md): a CSV whose header
// names moving joints of the tree, one row of their values per posture
// (radians; metres for a prismatic joint). Written with the loop chain's
// joints first, in its order (the target-pose file's), then every other
// moving joint of the tree, in the tree's order, at the value the posture
// gives it. `postures` hold one value per tree joint.
void write_tree_postures(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                         const std::vector<Eigen::VectorXd>& postures);
// Each row as the tree's values: the file's columns, `rest` (one value per
// tree joint) for the joints it has no column for. Throws
// MeasurementFileError (file, line, column) for a name that is not a moving
// joint of the tree, a column given twice, a joint of the loop's way
// without a column, a cell that is not a finite number, no rows.
std::vector<Eigen::VectorXd> read_tree_postures(const std::string& path, const TreeModel& tree, const TreeChain& loop,
                                                const Eigen::VectorXd& rest);
// The loop chain's joint values (its order) in a posture of the tree.
Eigen::VectorXd loop_values(const TreeChain& loop, const Eigen::VectorXd& posture);

// "NAME=VALUE" (--joint): throws std::invalid_argument naming what is wrong.
std::pair<std::string, double> parse_joint_value(const std::string& text);

}  // namespace kinegen
