// with_joint_terms (joint_terms.hpp): a Robot evaluated at the effective
// joints q + delta(q) of its model's non-geometric terms.
#include <cmath>
#include <stdexcept>
#include <string>

#include "kinegen/codegen/analytic_ik.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace kinegen {

std::optional<Eigen::VectorXd> commanded_joints(const ChainModel& model, const JointTerms& terms, const Eigen::VectorXd& q_eff) {
  Eigen::VectorXd q = q_eff;
  for (int step = 0; step < 50; ++step) {
    const Eigen::VectorXd next = q_eff - (effective_joints(model, terms, q) - q);
    const double change = (next - q).cwiseAbs().maxCoeff();
    q = next;
    if (!(change > 1e-14)) return change == change ? std::optional<Eigen::VectorXd>(q) : std::nullopt;
  }
  return std::nullopt;
}

std::vector<IkSolution> commanded_solutions(const Robot& robot, const ChainModel& lever, const JointTerms& terms,
                                            const std::vector<IkSolution>& effective, const Eigen::Isometry3d& target,
                                            double tolerance) {
  const ChainModel& m = robot.model();
  std::vector<IkSolution> out;
  for (IkSolution s : effective) {
    const auto q = commanded_joints(lever, terms, s.q);
    if (!q) continue;
    s.q = *q;
    bool inside = true;
    for (int i = 0; i < m.dof(); ++i) {
      inside = ik_detail::fit_joint_limits(s.q[i], m.joints[i].type, m.joints[i].lower, m.joints[i].upper) && inside;
    }
    const Eigen::Matrix<double, 6, 1> e = pose_error(robot.fk(s.q), target);
    s.position_residual = e.head<3>().norm();
    s.rotation_residual = e.tail<3>().norm();
    s.within_limits = inside;
    if (s.position_residual <= tolerance * m.reach() && s.rotation_residual <= tolerance) out.push_back(s);
  }
  return out;
}

namespace {

class JointTermsRobot final : public Robot {
 public:
  JointTermsRobot(std::unique_ptr<Robot> inner, const JointTerms& terms)
      : inner_(std::move(inner)), model_(inner_->model()), lever_(joint_term_geometry(model_)) {
    model_.joint_terms = terms;
    if (terms.lever.empty()) model_.joint_terms.lever = inner_->model().joint_terms.lever;  // the lever_ it applies
  }
  const ChainModel& model() const override { return model_; }
  const char* backend() const override { return inner_->backend(); }
  const JointTerms* applied_terms() const override { return &model_.joint_terms; }
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const override { return inner_->fk(effective(q)); }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const override { return inner_->jacobian(effective(q)) * chain_rule(q); }
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const override { return inner_->frames(effective(q)); }
  Eigen::Isometry3d fk_errors(const Eigen::VectorXd& q, const Eigen::VectorXd& eps) const override {
    return inner_->fk_errors(effective(q), eps);
  }
  Eigen::MatrixXd error_jacobian(const Eigen::VectorXd& q) const override { return inner_->error_jacobian(effective(q)); }
  std::vector<Eigen::Isometry3d> link_transforms(const Eigen::VectorXd& q) const override {
    return inner_->link_transforms(effective(q));
  }
  std::optional<std::vector<IkSolution>> analytic_ik(const Eigen::Isometry3d& target, const Eigen::VectorXd& current,
                                                     double tolerance, std::string* note = nullptr) const override;
  std::string_view analytic_ik_method() const override { return inner_->analytic_ik_method(); }

 private:
  Eigen::VectorXd effective(const Eigen::VectorXd& q) const {
    if (q.size() != model().dof()) return q;  // the inner robot reports the size error
    return effective_joints(lever_, model_.joint_terms, q);
  }
  // d(q + delta(q)) / dq: I plus the five-point central difference of delta
  // alone (smooth and small: with h = 1e-3 truncation and rounding both stay
  // below 1e-15 of delta's scale, so the chain rule is exact to double precision).
  Eigen::MatrixXd chain_rule(const Eigen::VectorXd& q) const {
    const int n = model().dof();
    Eigen::MatrixXd D = Eigen::MatrixXd::Identity(n, n);
    if (q.size() != n) return D;
    const Eigen::VectorXd c = joint_term_coefficients(model_.joint_terms, n);
    const double h = 1e-3;
    auto delta_at = [&](int j, double step) {
      Eigen::VectorXd at = q;
      at[j] += step;
      return Eigen::VectorXd(joint_term_basis(lever_, at) * c);
    };
    for (int j = 0; j < n; ++j) {
      D.col(j) += (delta_at(j, -2 * h) - 8 * delta_at(j, -h) + 8 * delta_at(j, h) - delta_at(j, 2 * h)) / (12 * h);
    }
    return D;
  }
  std::unique_ptr<Robot> inner_;
  ChainModel model_;  // the inner robot's, with the terms
  ChainModel lever_;  // its nominal geometry, for the terms' basis
};

// The inner robot's solutions reach the target at q_eff; commanded_solutions maps them.
std::optional<std::vector<IkSolution>> JointTermsRobot::analytic_ik(const Eigen::Isometry3d& target, const Eigen::VectorXd& current,
                                                                    double tolerance, std::string* note) const {
  const auto effective_solutions = inner_->analytic_ik(target, effective(current), tolerance, note);
  if (!effective_solutions) return std::nullopt;
  return commanded_solutions(*this, lever_, model_.joint_terms, *effective_solutions, target, tolerance);
}

}  // namespace

Eigen::VectorXd joints_with_terms(const Robot& robot, const JointTerms& extra, const Eigen::VectorXd& q) {
  const JointTerms* own = robot.applied_terms();
  const ChainModel& m = robot.model();
  if (extra.empty() || q.size() != m.dof()) return q;
  if (!own || own->empty()) return effective_joints(m, extra, q);
  const Eigen::VectorXd moved = effective_joints(m, joint_terms_sum(*own, extra, m.dof()), q);
  return commanded_joints(m, *own, moved).value_or(effective_joints(m, extra, q));
}

std::unique_ptr<Robot> with_joint_terms(std::unique_ptr<Robot> robot, const JointTerms& terms) {
  if (!robot || terms.empty()) return robot;
  const int n = robot->model().dof();
  for (const Eigen::VectorXd* v : {&terms.compliance, &terms.sine, &terms.cosine}) {
    if (v->size() != 0 && v->size() != n) {
      throw std::invalid_argument("joint terms: " + std::to_string(v->size()) + " values for a " + std::to_string(n) +
                                  "-joint robot");
    }
  }
  return std::make_unique<JointTermsRobot>(std::move(robot), terms);
}

}  // namespace kinegen
