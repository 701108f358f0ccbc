// Robot: one robot evaluable at run time, by its generated code when it is
// compiled in, otherwise by the numeric reference. The CLI and the runtime
// algorithms that work on a robot chosen at run time go through it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinegen/chain_model.hpp"
#include "kinegen/ik_solution.hpp"

namespace kinegen {

class Robot {
 public:
  virtual ~Robot() = default;
  virtual const ChainModel& model() const = 0;
  // "generated" (compiled-in code) or "numeric" (numeric reference).
  virtual const char* backend() const = 0;
  virtual Eigen::Isometry3d fk(const Eigen::VectorXd& q) const = 0;
  virtual Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const = 0;
  virtual std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const = 0;
  // Error model (error_model.hpp): tool pose for error parameters eps, and its
  // derivative at eps = 0 (6 x 6(n+1), position rows then rotation rows).
  virtual Eigen::Isometry3d fk_errors(const Eigen::VectorXd& q, const Eigen::VectorXd& eps) const = 0;
  virtual Eigen::MatrixXd error_jacobian(const Eigen::VectorXd& q) const = 0;
  // Local link transforms A_1(q_1) ... A_n(q_n) (frame i = frame i-1 * A_i).
  virtual std::vector<Eigen::Isometry3d> link_transforms(const Eigen::VectorXd& q) const = 0;
  // Every solution of fk(q) = target from the robot's generated analytic IK
  // (`current` keeps joints 1 and 4 at singular branches; `tolerance` relative
  // to the reach and in rad), or nothing when it has none: the numeric backend,
  // or an arm without a closed form (kinegen::numeric_ik then).
  virtual std::optional<std::vector<IkSolution>> analytic_ik(const Eigen::Isometry3d& /*target*/,
                                                             const Eigen::VectorXd& /*current*/,
                                                             double /*tolerance*/) const {
    return std::nullopt;
  }
};

// Raised for a robot name that is neither compiled in nor an existing file.
class UnknownRobot : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Names of the robots compiled into this build.
std::vector<std::string> compiled_robot_names();

// A compiled-in name, or a robot file. A file is evaluated by generated code
// only when it is byte-for-byte the source of a compiled-in robot (same content
// hash); any other file by the numeric reference. Throws UnknownRobot or
// RobotFileError.
std::unique_ptr<Robot> load_robot(const std::string& name_or_file);

// The numeric reference for a model.
std::unique_ptr<Robot> numeric_robot(ChainModel model);

}  // namespace kinegen
