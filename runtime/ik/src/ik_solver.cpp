// IkSolver: which solver a target goes to (generated or run-time closed form,
// the free-joint solver, the numeric search), derived once per robot.
#include <Eigen/SVD>
#include <algorithm>
#include <random>
#include <stdexcept>

#include "kinegen/ik/closed_form.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/ik/turns.hpp"

namespace kinegen {

namespace {

// The Jacobian's rank at 8 configurations drawn within the limits (a fixed
// seed: the same answer every time), position rows in reaches; its largest.
std::pair<int, int> generic_ranks(const Robot& robot) {
  const ChainModel& model = robot.model();
  const double reach = model.reach() > 0 ? model.reach() : 1.0;
  std::mt19937_64 rng(20261222);
  int pose = 0, position = 0;
  auto rank = [](const Eigen::MatrixXd& J) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    const Eigen::VectorXd& s = svd.singularValues();
    int r = 0;
    for (Eigen::Index i = 0; i < s.size(); ++i) r += s[i] > 1e-8 * std::max(1.0, s[0]);
    return r;
  };
  for (int k = 0; k < 8; ++k) {
    Eigen::MatrixXd J = robot.jacobian(random_configuration(model, rng));
    J.topRows<3>() /= reach;
    pose = std::max(pose, rank(J));
    position = std::max(position, rank(J.topRows<3>()));
  }
  return {pose, position};
}

}  // namespace

IkSolver::IkSolver(const Robot& robot) : robot_(&robot) {
  const ChainModel& model = robot.model();
  // Also next to a generated ik(): the target where it fails (found.failure) comes here.
  if (auto c = ClosedFormIk::derive(model, nullptr)) closed_form_ = std::make_shared<const ClosedFormIk>(std::move(*c));
  if (model.dof() == 7) {
    if (auto f = FreeJointIk::derive(model, -1, nullptr)) free_joint_ = std::make_shared<const FreeJointIk>(std::move(*f));
  }
  std::tie(rank_, position_rank_) = generic_ranks(robot);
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
    std::shared_ptr<const FreeJointIk> free = free_joint_;
    if (!free || (options.free_joint >= 0 && options.free_joint != free->free_joint())) {
      auto derived = FreeJointIk::derive(robot.model(), options.free_joint, &why);
      if (!derived) throw std::invalid_argument("a free joint value was given, but " + why);
      free = std::make_shared<const FreeJointIk>(std::move(*derived));
    }
    if (options.position_only) throw std::invalid_argument("a free joint value needs a full pose, not a position only");
    return free->solve(robot, target, *options.free_value, options);
  }
  if (!options.position_only) {
    const Eigen::VectorXd current = options.current.value_or(Eigen::VectorXd::Zero(robot.model().dof()));
    std::optional<IkResult> analytic;
    if (auto generated = robot.analytic_ik(target, current, options.tolerance)) {
      analytic = IkResult{};
      analytic->method = IkSolveMethod::Analytic;
      analytic->code = IkCode::Generated;
      analytic->structure = std::string(robot.analytic_ik_method());
      analytic->reachable = !generated->empty();
      analytic->solutions = std::move(*generated);
    } else if (closed_form_) {
      analytic = closed_form_->solve(robot, target, options);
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
