// ISO 9283 position characteristics of a campaign where poses repeat: the same
// joint configuration measured several times (section 7.2.1 accuracy AP and
// 7.2.2 repeatability RP, positions only).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

struct RepeatedPose {
  Eigen::VectorXd q;              // the commanded configuration
  std::vector<std::size_t> rows;  // the measurements of it
  // AP_p = |barycentre of the attained positions - commanded position|, with
  // the commanded position from the model (nominal, then with the errors).
  double accuracy_nominal = 0, accuracy_calibrated = 0;
  // RP_l = mean(l) + 3 S_l, l the distances of the attained positions from their barycentre.
  double repeatability = 0;
};

// The configurations measured at least twice (joint values within
// `tolerance`), in order of first appearance.
std::vector<RepeatedPose> iso9283_repeated_poses(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& m,
                                                 double tolerance = 1e-9, const JointTerms& terms = {});

}  // namespace kinegen
