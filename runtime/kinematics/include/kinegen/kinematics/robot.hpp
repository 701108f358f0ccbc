// Robot: one robot evaluable at run time, by its generated code
// (GeneratedRobot<G>, generated_robot.hpp) or by the numeric reference
// (numeric_robot). Calibration, IK, vision pipelines and the CLI take any robot
// through it; kinegen/registry/ chooses one by name or file.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/codegen/ik_solution.hpp"
#include "kinegen/codegen/isa.hpp"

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
  // Many configurations at once (the batch path of the Python module and of
  // batch tools): q holds `count` rows of dof() values; fk_many writes `count`
  // homogeneous 4 x 4 matrices, jacobian_many `count` 6 x dof() matrices, all
  // row-major and contiguous; error_jacobian_many `count` 6 x 6(n+1) error
  // Jacobians (error_jacobian). Generated robots evaluate them SIMD lanes at a
  // time (Batch<W>, batch_kernels.hpp); the default loops over one at a time.
  virtual void fk_many(const double* q, std::size_t count, double* out) const;
  virtual void jacobian_many(const double* q, std::size_t count, double* out) const;
  virtual void error_jacobian_many(const double* q, std::size_t count, double* out) const;
  // The instruction level of the batch path (Baseline for the numeric backend).
  virtual IsaLevel batch_level() const { return IsaLevel::Baseline; }
  // Every solution of fk(q) = target from the robot's generated analytic IK
  // (`current` keeps joints 1 and 4 at singular branches; `tolerance` relative
  // to the reach and in rad), or nothing when it has none: the numeric backend,
  // or an arm without a closed form (kinegen::numeric_ik then). `note`, when
  // given, says why a calibrated arm's ik() solved the target by its exact
  // method (codegen/calibrated_ik.hpp), else it is left empty.
  virtual std::optional<std::vector<IkSolution>> analytic_ik(const Eigen::Isometry3d& /*target*/,
                                                             const Eigen::VectorXd& /*current*/, double /*tolerance*/,
                                                             std::string* /*note*/ = nullptr) const {
    return std::nullopt;
  }
  // The closed form analytic_ik uses ("spherical wrist", "three parallel axes", "general 6R"), or "".
  virtual std::string_view analytic_ik_method() const { return {}; }
  // The non-geometric joint terms this robot applies to every evaluation
  // (model().joint_terms: a robot with_joint_terms, generated code with
  // terms), or nullptr when it applies none (the numeric reference evaluates
  // its model's geometry alone).
  virtual const JointTerms* applied_terms() const { return nullptr; }
};

// The numeric reference for a model.
std::unique_ptr<Robot> numeric_robot(ChainModel model);

}  // namespace kinegen
