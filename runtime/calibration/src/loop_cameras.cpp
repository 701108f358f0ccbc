#include "kinegen/calibration/loop_cameras.hpp"

#include <algorithm>
#include <stdexcept>

#include "kinegen/core/error_model.hpp"

namespace kinegen {

namespace {

// B:A's errors with the board (world_from_target) and the camera (tool_from_camera) folded into E_0 and E_n:
// the chain fk' = W^-1 fk A_C sees the board at its link's frame from a camera at its link's frame.
Eigen::VectorXd with_mounts(const ChainModel& ba, Eigen::VectorXd eps, const Eigen::Isometry3d& world_from_target,
                            const Eigen::Isometry3d& tool_from_camera) {
  const int n = ba.dof();
  const Eigen::Isometry3d e0 = error_isometry(eps.data()), en = error_isometry(eps.data() + kErrorsPerFrame * n);
  eps.head<kErrorsPerFrame>() = error_parameters(ba.base.inverse() * world_from_target.inverse() * ba.base * e0);
  eps.segment<kErrorsPerFrame>(kErrorsPerFrame * n) = error_parameters(en * ba.tool * tool_from_camera * ba.tool.inverse());
  return eps;
}

}  // namespace

TreeChain reversed_loop(const TreeModel& tree, const TreeChain& ab) {
  return tree_chain(tree, tree.links[ab.b].name, tree.links[ab.a].name);
}

Eigen::VectorXd joints_in(const TreeChain& from, const TreeChain& to, const Eigen::VectorXd& q) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(to.joints.size()));
  for (std::size_t k = 0; k < to.joints.size(); ++k) {
    const auto it = std::find(from.joints.begin(), from.joints.end(), to.joints[k]);
    if (it == from.joints.end()) throw std::invalid_argument("joints_in: the two loops do not pass the same joints");
    out[static_cast<Eigen::Index>(k)] = q[it - from.joints.begin()];
  }
  return out;
}

LoopCameraCalibration loop_from_cameras(const TreeModel& tree, const TreeChain& ab, const TreeChain& ba,
                                        const CameraArmCalibration& cameras) {
  LoopCameraCalibration out;
  out.cameras = cameras;
  const Eigen::VectorXd eps = with_mounts(ba.chain, cameras.arm.errors, cameras.world_from_target, cameras.tool_from_camera);
  out.errors = loop_errors_through(tree, ba, eps, ab);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(eps.size());
  out.registration = loop_errors_through(
      tree, ba, with_mounts(ba.chain, zero, cameras.registered_world_from_target, cameras.registered_tool_from_camera), ab);
  out.carrier = end_a_carrier(tree, ab);
  const TreeModel calibrated = with_origins(tree, loop_origins(tree, ab, out.errors));
  const std::vector<Eigen::Isometry3d> poses =
      link_poses(calibrated, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(calibrated.joints.size())));
  out.camera_on_carrier = poses[static_cast<std::size_t>(out.carrier)].inverse() * poses[static_cast<std::size_t>(ab.a)];
  return out;
}

}  // namespace kinegen
