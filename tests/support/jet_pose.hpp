// Derivatives carried by a Pose<ceres::Jet>: for derivative index i, the linear
// velocity of the origin and the angular velocity w from dR/dx R^T = [w]x.
#pragma once

#include <Eigen/Core>

#include "kinegen/codegen/pose.hpp"

namespace kinegen::testing {

template <class Jet>
void jet_twist(const Pose<Jet>& pose, int i, Eigen::Vector3d& linear, Eigen::Vector3d& angular, Eigen::Matrix3d* skew = nullptr) {
  Eigen::Matrix3d R, dR;
  for (int r = 0; r < 3; ++r) {
    linear[r] = pose.translation[r].v[i];
    for (int c = 0; c < 3; ++c) {
      R(r, c) = pose.rotation(r, c).a;
      dR(r, c) = pose.rotation(r, c).v[i];
    }
  }
  const Eigen::Matrix3d W = dR * R.transpose();
  angular = Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
  if (skew) *skew = W;
}

}  // namespace kinegen::testing
