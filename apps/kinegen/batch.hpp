// Batch files for fk, jacobian and ik (docs/cli.md): one CSV row in, one row
// out, so that a script pays the start-up once for many configurations.
#pragma once

#include <optional>
#include <string>

#include "kinegen/ik/ik.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen::cli {

// --configurations FILE (header q1..qn) -> OUT (standard output when empty).
int run_fk_batch(const Robot& robot, const std::string& configurations, const std::string& out);
int run_jacobian_batch(const Robot& robot, const std::string& configurations, const std::string& out);
// --poses FILE (header x,y,z,roll,pitch,yaw; URDF rpy in rad) -> OUT: the
// chosen solution per row, empty cells for an unreachable target.
int run_ik_batch(const Robot& robot, const std::string& poses, const IkOptions& options,
                 const std::optional<Eigen::VectorXd>& calibration_errors, const std::string& out);

}  // namespace kinegen::cli
