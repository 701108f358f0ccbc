// A loop A:B of a tree seen in pixels (docs/trees.md, "Pixels"): a camera
// whose optical frame is link A's sees a board whose frame (its first inner
// corner) is link B's. That is the arm-cameras problem (camera_arm.hpp) on the
// loop B:A: its base at the board's link, its tool at the camera's link, its
// world_from_target the board's mount on B and its tool_from_camera the
// camera's mount on A. This turns that calibration back into the loop A:B's
// errors, the mounts folded in, which the calibrated URDF takes
// (io/calibrated_file.hpp: calibrated_loop_urdf_text).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/core/tree_model.hpp"

namespace kinegen {

struct LoopCameraCalibration {
  CameraArmCalibration cameras;  // on the loop B:A: its chain's errors, the mount, the board, the reprojection
  Eigen::VectorXd errors;        // the loop A:B's errors (E_0 the camera's mount, E_n the board's)
  Eigen::VectorXd registration;  // the same from the nominal loop's best mount and board alone
  int carrier = -1;              // the link that carries the camera (end_a_carrier)
  Eigen::Isometry3d camera_on_carrier = Eigen::Isometry3d::Identity();  // the calibrated camera in that link's frame
};

// The loop B:A of `ab` (the same joints, the way reversed).
TreeChain reversed_loop(const TreeModel& tree, const TreeChain& ab);
// Joint values of `from`'s order in `to`'s (two loops through the same joints).
Eigen::VectorXd joints_in(const TreeChain& from, const TreeChain& to, const Eigen::VectorXd& q);

// `cameras`: calibrate_with_cameras on the chain of `ba` (reversed_loop(ab)).
LoopCameraCalibration loop_from_cameras(const TreeModel& tree, const TreeChain& ab, const TreeChain& ba,
                                        const CameraArmCalibration& cameras);

}  // namespace kinegen
