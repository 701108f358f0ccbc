// One inverse-kinematics solution. Generated ik() functions return the
// fixed-size form (IkSolutionOf<6>); the run-time algorithms the dynamic one
// (IkSolution); one converts to the other, field for field.
#pragma once

#include <Eigen/Core>

namespace kinegen {

template <int N>
struct IkSolutionOf {
  Eigen::Matrix<double, N, 1> q;
  double position_residual = 0;  // |p(q) - p_target| (length unit)
  double rotation_residual = 0;  // angle of R(q) R_target^T (rad); 0 for position-only targets
  bool within_limits = false;
  bool wrist_singular = false;     // joints 4 and 6 aligned: joint 4 kept, joint 6 solves the orientation
  bool shoulder_singular = false;  // wrist centre on joint 1's axis: joint 1 kept

  IkSolutionOf() = default;
  template <int M>
  IkSolutionOf(const IkSolutionOf<M>& other)  // NOLINT: implicit, a change of size only
      : q(other.q),
        position_residual(other.position_residual),
        rotation_residual(other.rotation_residual),
        within_limits(other.within_limits),
        wrist_singular(other.wrist_singular),
        shoulder_singular(other.shoulder_singular) {}
};

using IkSolution = IkSolutionOf<Eigen::Dynamic>;

}  // namespace kinegen
