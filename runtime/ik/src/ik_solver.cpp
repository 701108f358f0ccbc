// IkSolver: which solver a target goes to (generated or run-time closed form,
// the free-joint solver, the numeric search), derived once per robot.
#include <Eigen/SVD>
#include <algorithm>
#include <random>
#include <stdexcept>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/ik/closed_form.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/ik/turns.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace kinegen {

namespace {

// The Jacobian's rank at configurations drawn within the limits (a fixed
// seed: the same answer every time), position rows in reaches: the largest
// over up to 8 of them, stopping at the first that has the full rank (the
// common case: one pivoted QR).
std::pair<int, int> generic_ranks(const Robot& robot) {
  const ChainModel& model = robot.model();
  const double reach = model.reach() > 0 ? model.reach() : 1.0;
  const int full_pose = std::min(model.dof(), 6), full_position = std::min(model.dof(), 3);
  std::mt19937_64 rng(20261222);
  int pose = 0, position = 0;
  for (int k = 0; k < 8 && (pose < full_pose || position < full_position); ++k) {
    Eigen::MatrixXd J = robot.jacobian(random_configuration(model, rng));
    J.topRows<3>() /= reach;
    pose = std::max(pose, linalg::numeric_rank(J, 1e-8));
    position = std::max(position, linalg::numeric_rank(J.topRows<3>(), 1e-8));
  }
  return {pose, position};
}

}  // namespace

IkSolver::IkSolver(const Robot& robot) : robot_(&robot) { std::tie(rank_, position_rank_) = generic_ranks(robot); }

// Also next to a generated ik(): a target where it fails (found.failure) comes here.
const ClosedFormIk* IkSolver::closed_form() const {
  std::call_once(closed_form_once_, [&] {
    if (auto c = ClosedFormIk::derive(robot_->model(), nullptr))
      closed_form_ = std::make_shared<const ClosedFormIk>(std::move(*c));
  });
  return closed_form_.get();
}

const FreeJointIk* IkSolver::free_joint() const {
  std::call_once(free_joint_once_, [&] {
    if (robot_->model().dof() != 7) return;
    if (auto f = FreeJointIk::derive(robot_->model(), -1, nullptr))
      free_joint_ = std::make_shared<const FreeJointIk>(std::move(*f));
  });
  return free_joint_.get();
}

int IkSolver::family_dimension(bool position_only) const {
  const int dof = robot_->model().dof();
  const int rank = position_only ? position_rank_ : rank_;
  return rank < std::min(dof, position_only ? 3 : 6) ? dof - rank : 0;
}

IkResult IkSolver::solve_degenerate(const Eigen::Isometry3d& target, const IkOptions& options) const {
  if (options.free_value) {
    throw std::invalid_argument("a free joint value was given, but the arm is degenerate: its Jacobian has rank " +
                                std::to_string(rank_) + " at every configuration, so holding one joint leaves a family");
  }
  const int dimension = family_dimension(options.position_only);
  // A family is found from anywhere on it, but the search within the limits
  // misses it from some starts: four times the usual starts.
  IkOptions search = options;
  search.seeds = std::max(options.seeds, 4 * IkOptions().seeds);
  IkResult result = numeric_ik(*robot_, target, search);
  result.family_dimension = dimension;
  result.note = "degenerate arm: its Jacobian has rank " + std::to_string(options.position_only ? position_rank_ : rank_) +
                " at every configuration (of " + std::to_string(robot_->model().dof()) + " joints), so every reachable " +
                "target has a " + std::to_string(dimension) + "-dimensional family of solutions; these are samples of " +
                "it within the limits, found by the numeric search";
  return result;
}

IkResult IkSolver::solve_principal(const Eigen::Isometry3d& target, const IkOptions& options) const {
  const Robot& robot = *robot_;
  if (family_dimension(options.position_only) > 0) return solve_degenerate(target, options);
  if (options.free_value) {
    std::string why;
    const FreeJointIk* free = free_joint();
    std::optional<FreeJointIk> other;  // another joint than the robot file's (or the chosen) one, for this call
    if (!free || (options.free_joint >= 0 && options.free_joint != free->free_joint())) {
      other = FreeJointIk::derive(robot.model(), options.free_joint, &why);
      if (!other) throw std::invalid_argument("a free joint value was given, but " + why);
      free = &*other;
    }
    if (options.position_only) throw std::invalid_argument("a free joint value needs a full pose, not a position only");
    return free->solve(robot, target, *options.free_value, options);
  }
  if (!options.position_only) {
    const Eigen::VectorXd current = options.current.value_or(Eigen::VectorXd::Zero(robot.model().dof()));
    std::optional<IkResult> analytic;
    std::string exact_reason;
    if (auto generated = robot.analytic_ik(target, current, options.tolerance, &exact_reason)) {
      analytic = IkResult{};
      analytic->method = IkSolveMethod::Analytic;
      analytic->code = IkCode::Generated;
      analytic->structure = std::string(robot.analytic_ik_method());
      if (!exact_reason.empty()) analytic->note = exact_reason + ": solved by the general 6R elimination on the calibrated chain";
      analytic->reachable = !generated->empty();
      analytic->solutions = std::move(*generated);
    } else if (const ClosedFormIk* closed = closed_form()) {
      analytic = robot.model().joint_terms.empty() ? closed->solve(robot, target, options)
                                                   : solve_through_terms(*closed, target, options);
      if (analytic->method != IkSolveMethod::Analytic) return *analytic;  // the numeric fallback, with its reason
    }
    if (analytic) {
      if (analytic->reachable) return *analytic;
      // Out of reach: measure by how much with the position-only numeric search.
      IkOptions position = options;
      position.position_only = true;
      const IkResult numeric = numeric_ik(robot, target, position);
      analytic->distance_outside = numeric.reachable ? 0 : numeric.distance_outside;
      return *analytic;
    }
  }
  IkResult numeric = numeric_ik(robot, target, options);
  if (!numeric.reachable && !options.position_only) {
    // The pose search's best miss is no distance to the workspace: measure the position alone.
    IkOptions position = options;
    position.position_only = true;
    const IkResult reach = numeric_ik(robot, target, position);
    numeric.distance_outside = reach.reachable ? 0 : reach.distance_outside;
  }
  return numeric;
}

// A robot with joint terms and no generated ik(): the closed form of its
// geometric arm at the effective joints, every solution mapped back to the
// commanded joints (commanded_solutions). Polishing the geometric candidates on
// the arm with its terms instead missed targets once the terms reach 0.01 rad.
IkResult IkSolver::solve_through_terms(const ClosedFormIk& closed, const Eigen::Isometry3d& target, const IkOptions& options) const {
  const ChainModel& model = robot_->model();
  std::call_once(geometric_once_, [&] {
    ChainModel geometric = model;
    geometric.joint_terms = JointTerms{};
    geometric_ = numeric_robot(std::move(geometric));
    lever_ = std::make_shared<const ChainModel>(joint_term_geometry(model));
  });
  IkOptions effective = options;
  if (options.current) effective.current = effective_joints(*lever_, model.joint_terms, *options.current);
  IkResult result = closed.solve(*geometric_, target, effective);
  if (result.method != IkSolveMethod::Analytic) {  // the closed form cannot decide: search the arm itself
    IkResult numeric = numeric_ik(*robot_, target, options);
    numeric.note = result.note;
    return numeric;
  }
  const bool found = !result.solutions.empty();
  result.solutions = commanded_solutions(*robot_, *lever_, model.joint_terms, result.solutions, target, 1e-9);
  result.reachable = !result.solutions.empty();
  if (found && !result.reachable) {  // terms too large for the mapping to converge: search the arm itself
    IkResult numeric = numeric_ik(*robot_, target, options);
    numeric.note = "the joint terms moved every closed-form solution out of reach of the mapping back: numeric search";
    return numeric;
  }
  return result;
}

IkResult IkSolver::solve(const Eigen::Isometry3d& target, const IkOptions& options) const {
  IkResult result = solve_principal(target, options);
  // A held free joint: FreeJointIk turned the other joints itself.
  if (options.current && !options.free_value) turn_toward(robot_->model(), result, *options.current);
  return result;
}

IkResult solve_ik(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options) {
  return IkSolver(robot).solve(target, options);
}

}  // namespace kinegen
