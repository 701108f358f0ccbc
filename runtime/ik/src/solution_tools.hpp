// What every run-time IK solver does with a candidate: Newton steps on the
// robot's Jacobian, the residuals and limit flags of a solution, whole turns
// into the limits, and the one rule for distinct solutions.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "kinegen/codegen/analytic_ik.hpp"
#include "kinegen/codegen/general_6r_ik.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/ik/ik.hpp"

namespace kinegen::ik_tools {

// Puts revolute joint values inside their limits by whole turns where possible.
bool fit_limits(const ChainModel& model, Eigen::VectorXd& q);

IkSolution make_solution(const Robot& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& target, bool position_only,
                         const Eigen::Isometry3d& reached);

void add_distinct(const ChainModel& model, std::vector<IkSolution>& list, const IkSolution& s);

// A run-time closed form's candidates, as generated ik() collects them
// (codegen/analytic_ik.hpp): checked and polished together by the polish kernel.
using Candidates = IkCandidates<6, closed_form::kGeneral6RMaxCandidates>;

// A candidate given by its joint values q (any turn): each joint's motion
// q + offset as a sine-cosine pair (a prismatic joint's travel).
void add_joint_values(const ChainModel& model, const Eigen::VectorXd& q, bool wrist_singular, bool shoulder_singular,
                      Candidates& c);

// The candidates polished on `chain` (the arm's, polish_chain(model)) and kept
// by generated ik()'s rules (keep_polished: within 1e-9, or within 1e-12 when
// `tolerance` asks for less than 1e-11), appended to result.solutions.
void finish_candidates(const ChainModel& model, const polish::Chain& chain, Candidates& c, const Eigen::Isometry3d& target,
                       double tolerance, int max_steps, IkResult& result);

// The polished candidates that converged within 1e-12, added to result.solutions
// where they are not among them yet (codegen/analytic_ik.hpp's merge_converged).
void merge_candidates(const ChainModel& model, const Candidates& c, IkResult& result);

// A closed-form candidate q (any turn): Newton steps when the algebra left more
// than the tolerance, whole turns into the limits, kept in `result` when it
// reaches the target within 1e-9 of the reach and 1e-9 rad and is distinct.
void accept_candidate(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options, Eigen::VectorXd q,
                      bool wrist_singular, bool shoulder_singular, IkResult& result, int newton_steps = 4);

// Newton steps on the pose (or position) error with the robot's Jacobian,
// using `pose_of` for the forward model (nominal fk or fk with errors).
template <class PoseOf, class JacobianOf>
bool newton(const Robot& robot, const Eigen::Isometry3d& target, bool position_only, double tolerance, PoseOf pose_of,
            JacobianOf jacobian_of, Eigen::VectorXd& q, int iterations = 20, double rotation_tolerance = -1) {
  if (rotation_tolerance < 0) rotation_tolerance = tolerance;
  const double reach = robot.model().reach();
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Matrix<double, 6, 1> e = pose_error(pose_of(q), target);
    const bool done = e.head<3>().norm() <= tolerance * reach && (position_only || e.tail<3>().norm() <= rotation_tolerance);
    if (done) return true;
    const Eigen::MatrixXd J = jacobian_of(q);
    const Eigen::MatrixXd A = position_only ? Eigen::MatrixXd(J.topRows(3)) : J;
    const Eigen::VectorXd b = position_only ? Eigen::VectorXd(e.head<3>()) : Eigen::VectorXd(e);
    Eigen::VectorXd step = linalg::min_norm_solve(A, b);
    // Backtrack when a full step makes things worse (far from the solution or near a singularity).
    auto size = [&](const Eigen::Matrix<double, 6, 1>& err) {
      return err.head<3>().norm() / reach + (position_only ? 0.0 : err.tail<3>().norm());
    };
    const double before = size(e);
    for (int halving = 0; halving < 8 && size(pose_error(pose_of(q + step), target)) > before; ++halving) step /= 2;
    q += step;
  }
  const Eigen::Matrix<double, 6, 1> e = pose_error(pose_of(q), target);
  return e.head<3>().norm() <= tolerance * reach && (position_only || e.tail<3>().norm() <= rotation_tolerance);
}

}  // namespace kinegen::ik_tools
