#include "kinegen/kinematics/joint_terms.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

Eigen::MatrixXd joint_term_basis(const ChainModel& model, const Eigen::VectorXd& q) {
  const int n = model.dof();
  const std::vector<Eigen::Isometry3d> frames = numeric::frames(model, q);
  std::vector<Eigen::Vector3d> masses;
  for (int j = 1; j <= n; ++j) masses.push_back(frames[j].translation());
  masses.push_back((frames[n] * model.tool).translation());
  const Eigen::Vector3d gravity(0, 0, -1);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 3 * n);
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joints[i];
    const Eigen::Isometry3d at = frames[i] * joint.before;  // where joint i moves
    const Eigen::Vector3d z = at.linear() * joint.axis, o = at.translation();
    double tau = 0;
    for (std::size_t p = static_cast<std::size_t>(i); p < masses.size(); ++p) {
      tau += joint.type == JointType::Revolute ? z.cross(masses[p] - o).dot(gravity) : z.dot(gravity);
    }
    B(i, i) = tau;
    if (joint.type == JointType::Revolute) {
      B(i, n + i) = std::sin(q[i]);
      B(i, 2 * n + i) = std::cos(q[i]);
    }
  }
  return B;
}

Eigen::VectorXd joint_term_coefficients(const JointTerms& terms, int dof) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(3 * dof);
  if (terms.compliance.size() == dof) c.segment(0, dof) = terms.compliance;
  if (terms.sine.size() == dof) c.segment(dof, dof) = terms.sine;
  if (terms.cosine.size() == dof) c.segment(2 * dof, dof) = terms.cosine;
  return c;
}

std::string joint_term_coefficient_name(int index, int dof) {
  static const char* const kinds[] = {"compliance", "sine", "cosine"};
  if (index < 0 || index >= 3 * dof) throw std::out_of_range("joint term coefficient " + std::to_string(index) + " of " + std::to_string(3 * dof));
  return std::string(kinds[index / dof]) + "_" + std::to_string(index % dof + 1);
}

JointTerms joint_terms_of(const Eigen::VectorXd& c, int dof) {
  JointTerms t;
  if (c.segment(0, dof).any()) t.compliance = c.segment(0, dof);
  if (c.segment(dof, dof).any()) t.sine = c.segment(dof, dof);
  if (c.segment(2 * dof, dof).any()) t.cosine = c.segment(2 * dof, dof);
  return t;
}

JointTerms joint_terms_sum(const JointTerms& a, const JointTerms& b, int dof) {
  return joint_terms_of(joint_term_coefficients(a, dof) + joint_term_coefficients(b, dof), dof);
}

Eigen::VectorXd effective_joints(const ChainModel& model, const JointTerms& terms, const Eigen::VectorXd& q) {
  if (terms.empty()) return q;
  return q + joint_term_basis(model, q) * joint_term_coefficients(terms, model.dof());
}

}  // namespace kinegen
