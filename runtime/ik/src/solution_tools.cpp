#include "solution_tools.hpp"

#include "kinegen/codegen/analytic_ik.hpp"

#include <cmath>

namespace kinegen::ik_tools {

// Puts revolute joint values inside their limits by whole turns where possible.
bool fit_limits(const ChainModel& model, Eigen::VectorXd& q) {
  bool inside = true;
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    inside = ik_detail::fit_joint_limits(q[i], j.type, j.lower, j.upper) && inside;
  }
  return inside;
}

IkSolution make_solution(const Robot& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& target, bool position_only,
                         const Eigen::Isometry3d& reached) {
  IkSolution s;
  s.q = q;
  const Eigen::Matrix<double, 6, 1> e = pose_error(reached, target);
  s.position_residual = e.head<3>().norm();
  s.rotation_residual = position_only ? 0 : e.tail<3>().norm();
  s.within_limits = true;
  for (int i = 0; i < robot.model().dof(); ++i) {
    s.within_limits =
        s.within_limits && q[i] >= robot.model().joints[i].lower - 1e-12 && q[i] <= robot.model().joints[i].upper + 1e-12;
  }
  return s;
}

void add_distinct(const ChainModel& model, std::vector<IkSolution>& list, const IkSolution& s) {
  if (ik_detail::distinct_from(list, s.q, model.dof(), [&](int i) { return model.joints[i].type; })) list.push_back(s);
}

void add_joint_values(const ChainModel& model, const Eigen::VectorXd& q, bool wrist_singular, bool shoulder_singular,
                      Candidates& c) {
  double y[6], x[6];
  for (int j = 0; j < 6; ++j) {
    const double motion = q[j] + model.joints[j].offset;
    if (model.joints[j].type == JointType::Revolute) {
      y[j] = std::sin(motion), x[j] = std::cos(motion);
    } else {
      y[j] = motion, x[j] = 0;
    }
  }
  c.add(y, x, wrist_singular, shoulder_singular);
}

namespace {

// A model's joints as the solution rules take them.
struct Bounds {
  JointType types[6];
  double lower[6], upper[6];
  ik_detail::JointBounds view;
  explicit Bounds(const ChainModel& model) : view{types, lower, upper, model.reach()} {
    for (int j = 0; j < 6; ++j)
      types[j] = model.joints[j].type, lower[j] = model.joints[j].lower, upper[j] = model.joints[j].upper;
  }
};

}  // namespace

void finish_candidates(const ChainModel& model, const polish::Chain& chain, Candidates& c, const Eigen::Isometry3d& target,
                       double tolerance, int max_steps, IkResult& result) {
  ik_detail::polish_candidates(chain, c, to_pose(target), tolerance, max_steps);
  const Bounds bounds(model);
  AnalyticIkSolutions<6, closed_form::kGeneral6RMaxCandidates> kept;
  ik_detail::keep_polished(c, bounds.view, kept, tolerance < 1e-11 ? 1e-12 : 1e-9);
  for (const IkSolutionOf<6>& s : kept) result.solutions.push_back(s);
}

void merge_candidates(const ChainModel& model, const Candidates& c, IkResult& result) {
  const Bounds bounds(model);
  AnalyticIkSolutions<6, 2 * closed_form::kGeneral6RMaxCandidates> all;
  for (const IkSolution& s : result.solutions) {
    if (all.count < static_cast<int>(all.solution.size())) all.solution[all.count++] = s;
  }
  ik_detail::merge_converged(c, bounds.view, all, 1e-12);
  for (int k = static_cast<int>(result.solutions.size()); k < all.count; ++k) result.solutions.push_back(all.solution[k]);
}

void accept_candidate(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options, Eigen::VectorXd q,
                      bool wrist_singular, bool shoulder_singular, IkResult& result, int newton_steps) {
  const ChainModel& model = robot.model();
  const double reach = model.reach();
  for (int i = 0; i < model.dof(); ++i) {
    if (model.joints[i].type == JointType::Revolute) q[i] = ik_detail::wrap(q[i]);
  }
  Eigen::Isometry3d reached = robot.fk(q);
  const Eigen::Matrix<double, 6, 1> e = pose_error(reached, target);
  if (e.head<3>().norm() > options.tolerance * reach || e.tail<3>().norm() > options.tolerance) {
    newton(
        robot, target, false, options.tolerance, [&](const Eigen::VectorXd& qq) { return robot.fk(qq); },
        [&](const Eigen::VectorXd& qq) { return robot.jacobian(qq); }, q, newton_steps);
    for (int i = 0; i < model.dof(); ++i) {
      if (model.joints[i].type == JointType::Revolute) q[i] = ik_detail::wrap(q[i]);
    }
    reached = robot.fk(q);
  }
  fit_limits(model, q);  // whole turns: the pose is unchanged
  IkSolution s = make_solution(robot, q, target, false, reached);
  s.shoulder_singular = shoulder_singular;
  s.wrist_singular = wrist_singular;
  if (s.position_residual <= 1e-9 * reach && s.rotation_residual <= 1e-9) add_distinct(model, result.solutions, s);
}

}  // namespace kinegen::ik_tools
