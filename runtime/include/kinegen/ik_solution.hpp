// One inverse-kinematics solution, as the run-time algorithms report it.
#pragma once

#include <Eigen/Core>

namespace kinegen {

struct IkSolution {
  Eigen::VectorXd q;
  double position_residual = 0;  // |p(q) - p_target| (length unit)
  double rotation_residual = 0;  // angle of R(q) R_target^T (rad); 0 for position-only targets
  bool within_limits = false;
  bool wrist_singular = false;     // joint 5 near 0: joints 4 and 6 aligned (joint 4 kept, joint 6 solves)
  bool shoulder_singular = false;  // wrist centre on joint 1's axis (joint 1 kept)
};

}  // namespace kinegen
