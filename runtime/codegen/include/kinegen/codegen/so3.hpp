// SO(3) algebra on rotation vectors, once for the whole code base: hat, exp,
// log and the right Jacobian, and the pose error (position difference and
// rotation vector) that IK, calibration and the generated ik() all use.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "kinegen/codegen/pose.hpp"

namespace kinegen::so3 {

// [w]x: hat(w) v = w x v.
inline Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return W;
}

// The rotation of rotation vector w (angle |w| about w / |w|).
inline Eigen::Matrix3d exp(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

// The rotation vector of R (angle in [0, pi]).
inline Eigen::Vector3d log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd a(R);
  return a.angle() * a.axis();
}

// Right Jacobian Jr(w): exp(w + d) = exp(w) exp(Jr(w) d) to first order, so a
// right perturbation d of exp(w) is a change Jr(w)^-1 d of w.
inline Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& w) {
  const double t = w.norm();
  const Eigen::Matrix3d W = hat(w);
  if (t < 1e-8) return Eigen::Matrix3d::Identity() - 0.5 * W;
  return Eigen::Matrix3d::Identity() - (1 - std::cos(t)) / (t * t) * W + (t - std::sin(t)) / (t * t * t) * W * W;
}

}  // namespace kinegen::so3

namespace kinegen {

// Position difference and rotation vector taking `reached` to `target` (world
// frame): (p_target - p_reached, log(R_target R_reached^T)).
inline Eigen::Matrix<double, 6, 1> pose_error(const Pose<double>& reached, const Pose<double>& target) {
  Eigen::Matrix<double, 6, 1> e;
  e << target.translation - reached.translation, so3::log(target.rotation * reached.rotation.transpose());
  return e;
}
inline Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& reached, const Eigen::Isometry3d& target) {
  return pose_error(to_pose(reached), to_pose(target));
}

}  // namespace kinegen
