// A rigid transform as generated code returns it: rotation and translation,
// fixed-size, templated on the scalar (double, ceres::Jet, kinegen::Batch).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kinegen {

template <class Scalar>
struct Pose {
  Eigen::Matrix<Scalar, 3, 3> rotation;
  Eigen::Matrix<Scalar, 3, 1> translation;

  // Homogeneous 4x4 form (for printing and comparison).
  Eigen::Matrix<Scalar, 4, 4> matrix() const {
    Eigen::Matrix<Scalar, 4, 4> m = Eigen::Matrix<Scalar, 4, 4>::Identity();
    m.template topLeftCorner<3, 3>() = rotation;
    m.template topRightCorner<3, 1>() = translation;
    return m;
  }
};

// a * b
template <class Scalar>
Pose<Scalar> compose(const Pose<Scalar>& a, const Pose<Scalar>& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

// The same transform as an Eigen isometry, and back (run-time code works in
// Isometry3d; generated code in Pose).
inline Eigen::Isometry3d to_isometry(const Pose<double>& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = pose.rotation;
  t.translation() = pose.translation;
  return t;
}
inline Pose<double> to_pose(const Eigen::Isometry3d& t) { return {t.linear(), t.translation()}; }

}  // namespace kinegen
