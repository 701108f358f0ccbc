// Inverse kinematics for any robot through the Robot interface: an analytic
// solver for 6-joint arms whose last three revolute axes meet in a point
// (derived from the chain model, not transcribed from the seed), damped least
// squares for every robot, a solution chooser, and refinement on a calibrated arm.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/codegen/analytic_ik.hpp"
#include "kinegen/codegen/general_6r_ik.hpp"
#include "kinegen/kinematics/robot.hpp"
#include "kinegen/kinematics/spherical_wrist.hpp"

namespace kinegen {

// How a result was found: a closed form (every solution) or the numeric search (the ones its starts reach).
enum class IkSolveMethod { Analytic, Numeric };
// Which code ran a closed form: the robot's generated ik() or the run-time solver (SphericalWristIk, ClosedFormIk).
enum class IkCode { None, Generated, Runtime };
// "analytic", "numeric"; "", "generated", "runtime" (the CLI's and the JSON's words); from_string: nothing for another.
const char* to_string(IkSolveMethod method);
std::optional<IkSolveMethod> ik_solve_method_from_string(const std::string& word);
const char* to_string(IkCode code);
std::optional<IkCode> ik_code_from_string(const std::string& word);

struct IkResult {
  IkSolveMethod method = IkSolveMethod::Numeric;
  IkCode code = IkCode::None;  // with IkSolveMethod::Analytic
  std::string structure;       // analytic: the closed form's IkMethod::name ("spherical wrist", ...)
  std::string note;            // why a closed form fell back to the numeric search, when it did
  bool reachable = false;
  double distance_outside = 0;  // how far the target position lies outside the reachable workspace
                                // (0 when unreachable: the position is in reach, its orientation is not)
  // > 0 for a degenerate arm (IkSolver::family_dimension): every reachable
  // target has a family of solutions of this many dimensions, and `solutions`
  // are samples of it within the limits (the numeric search's), not all of them.
  int family_dimension = 0;
  std::vector<IkSolution> solutions;
};

struct IkOptions {
  bool position_only = false;              // orientation free
  std::optional<Eigen::VectorXd> current;  // current configuration: seeds, singular branches, chooser
  int seeds = 24;                          // numeric IK restarts
  std::uint64_t seed = 1;
  double tolerance = 1e-10;  // relative to the reach (position) / rad (rotation)
  // 7-joint arms: hold the free joint (FreeJointIk; free_joint 0-based, -1 the
  // robot file's or the chosen one) at this value and solve the rest in closed form.
  std::optional<double> free_value;
  int free_joint = -1;
  Eigen::VectorXd weights;  // the chooser's per-joint weights of the distance to `current` (empty: all 1)

  // Whether the options can be used for `model` (checked before any work, as
  // CalibrationOptions::validate): current and weights have one value per
  // joint, finite, the weights 0 or more; free_value and free_joint only for a
  // 7-joint arm, free_joint -1 or a joint's index; seeds 1 or more; tolerance
  // above 0. Otherwise false, and `why` says which field, what was expected and
  // what was given ("weights: every weight must be 0 or more, got -1 for joint 6").
  bool validate(const ChainModel& model, std::string* why) const;
};

// The analytic solver of a robot, when its structure allows one.
class SphericalWristIk {
 public:
  // Empty, with the reason in `why_not`, when the robot is not a 6-joint arm
  // with revolute joints 1, 2, 4, 5, 6, joint 3 revolute or prismatic, and
  // joint axes 4, 5, 6 meeting in one point (find_spherical_wrist). Compiled-in
  // robots have their own generated solver (G::ik, Robot::analytic_ik).
  static std::optional<SphericalWristIk> derive(const ChainModel& model, std::string* why_not);
  // Every solution (up to 8), checked and polished on the model's chain by the
  // polish kernel (codegen/chain_polish.hpp) to the tolerance; `robot` is that
  // model's (its solutions' limits and flags come from the model).
  IkResult solve(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options) const;
  // The candidates alone (joint motions as sine-cosine pairs, unpolished), with
  // how near the decisions came to changing their number (candidates.margins).
  void candidates(const Eigen::Isometry3d& target, const IkOptions& options,
                  IkCandidates<6, closed_form::kGeneral6RMaxCandidates>& out) const;

 private:
  std::shared_ptr<const SphericalWrist> data_;
  std::shared_ptr<const ChainModel> model_;
  polish::Chain chain_;
};

// Damped least squares on the robot's Jacobian from several seeds, joint
// limits respected; returns the distinct solutions found.
IkResult numeric_ik(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options);

class ClosedFormIk;
class FreeJointIk;

// The inverse kinematics of one robot, built once (as KDL builds a solver per
// chain): it derives the closed form that the structure allows (the first time
// a target needs it), the 7-joint arm's free-joint solver, and the rank of
// the Jacobian at generic configurations, which tells a degenerate arm (one
// whose every target has a family of solutions: links of zero length, two
// coincident axes). Batch IK and pipelines solve many targets with one. The
// robot must outlive it.
class IkSolver {
 public:
  explicit IkSolver(const Robot& robot);
  // As solve_ik below.
  IkResult solve(const Eigen::Isometry3d& target, const IkOptions& options) const;
  const Robot& robot() const { return *robot_; }
  // The largest rank of the Jacobian (position rows scaled by the reach) at
  // generic configurations within the limits; of its position rows alone.
  int jacobian_rank() const { return rank_; }
  int position_rank() const { return position_rank_; }
  // dof - rank when the rank is below min(dof, 6) (min(dof, 3) for a position
  // target): the dimension of every reachable target's solution family; else 0.
  int family_dimension(bool position_only) const;

 private:
  IkResult solve_principal(const Eigen::Isometry3d& target, const IkOptions& options) const;
  IkResult solve_degenerate(const Eigen::Isometry3d& target, const IkOptions& options) const;
  IkResult solve_through_terms(const ClosedFormIk& closed, const Eigen::Isometry3d& target, const IkOptions& options) const;
  // Derived on first use (a compiled-in robot's generated ik() seldom needs
  // them), once, also when threads share the solver.
  const ClosedFormIk* closed_form() const;
  const FreeJointIk* free_joint() const;
  const Robot* robot_;
  mutable std::once_flag closed_form_once_, free_joint_once_, geometric_once_;
  // A robot with joint terms: its geometric arm (the closed form solves it) and the terms' lever geometry.
  mutable std::shared_ptr<const Robot> geometric_;
  mutable std::shared_ptr<const ChainModel> lever_;
  mutable std::shared_ptr<const ClosedFormIk> closed_form_;  // the run-time closed form (also where the generated one fails)
  mutable std::shared_ptr<const FreeJointIk> free_joint_;  // 7 joints: the free-joint solver of the robot file's (or chosen) joint
  int rank_ = 0, position_rank_ = 0;
};

// Analytic when the structure allows (and the target is a full pose): the
// robot's generated ik() when it is compiled in, ClosedFormIk (closed_form.hpp)
// otherwise, FreeJointIk for a 7-joint arm given options.free_value; numeric otherwise.
// With options.current, every revolute joint is at its 2 pi copy within the
// limits nearest the current value (turn_toward); else the copy fit_limits gives.
// A degenerate arm (IkSolver::family_dimension) is solved by the numeric
// search within the limits, with the family's dimension and a note.
// Builds an IkSolver for the one call: to solve many targets, keep one.
IkResult solve_ik(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options);

// Index of the preferred solution, or -1, lexicographically (no distance
// outweighs a rule): within limits first; then the robot file's IK preferences
// in order (ChainModel::ik_preferences, e.g. the TA-40's elbow up); then the
// smallest distance to `current` (or to the middle of the limits), weighted per
// joint by `weights` (empty: all 1; sqrt(sum w_i dq_i^2)). solve_ik with
// options.current already moved each solution to its turn nearest it (turns.hpp).
int choose_solution(const ChainModel& model, const IkResult& result, const std::optional<Eigen::VectorXd>& current,
                    const Eigen::VectorXd& weights = {});

// Every solution of the arm with errors eps (a calibrated arm): solve_ik on it,
// where its nominal structure's closed form is polished on the calibrated
// chain and the exact method takes the targets it cannot decide (ClosedFormIk);
// without a closed form (or with joint terms), Newton steps on fk_errors(q, eps)
// from each of the `nominal` solutions to 1e-13 of the reach.
IkResult refine_for_errors(const Robot& robot, const Eigen::VectorXd& eps, const Eigen::Isometry3d& target,
                           const IkResult& nominal, const IkOptions& options);

// A target pose from a point and an approach direction (the tool z axis),
// rotated by `roll` about it; x is chosen perpendicular to z deterministically.
Eigen::Isometry3d target_from_point(const Eigen::Vector3d& point, const Eigen::Vector3d& approach, double roll = 0);

}  // namespace kinegen
