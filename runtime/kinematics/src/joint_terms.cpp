#include "kinegen/kinematics/joint_terms.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

// The fixed transforms of joint_term_geometry(model), read without copying the
// model: a calibrated file's errors taken out of the base and each `after`, a
// recorded lever (JointTerms::lever) in place of each `before` and the tool.
class Lever {
 public:
  explicit Lever(const ChainModel& m) : m_(m), errors_(m.errors.size() == error_parameter_count(m.dof())) {
    const std::size_t n = static_cast<std::size_t>(m.dof());
    if (!m.joint_terms.lever.empty() && m.joint_terms.lever.size() != n + 1) {
      throw std::invalid_argument("joint terms: a lever geometry of " + std::to_string(m.joint_terms.lever.size()) +
                                  " transforms for a " + std::to_string(n) + "-joint chain (expected " + std::to_string(n + 1) +
                                  ")");
    }
  }
  Eigen::Isometry3d base() const { return errors_ ? m_.base * error(0) : m_.base; }
  const Eigen::Isometry3d& before(int i) const { return recorded() ? m_.joint_terms.lever[i] : m_.joints[i].before; }
  Eigen::Isometry3d after(int i) const { return errors_ ? m_.joints[i].after * error(i + 1) : m_.joints[i].after; }
  const Eigen::Isometry3d& tool() const { return recorded() ? m_.joint_terms.lever.back() : m_.tool; }

 private:
  bool recorded() const { return !m_.joint_terms.lever.empty(); }
  Eigen::Isometry3d error(int k) const { return error_isometry(m_.errors.data() + kErrorsPerFrame * k).inverse(); }
  const ChainModel& m_;
  bool errors_;
};

}  // namespace

ChainModel joint_term_geometry(ChainModel m) {
  std::vector<Eigen::Isometry3d> fixed;  // base, before and after of each joint, tool
  const Lever lever(m);
  fixed.push_back(lever.base());
  for (int i = 0; i < m.dof(); ++i) fixed.push_back(lever.before(i)), fixed.push_back(lever.after(i));
  fixed.push_back(lever.tool());
  m.base = fixed.front();
  for (int i = 0; i < m.dof(); ++i) m.joints[i].before = fixed[1 + 2 * i], m.joints[i].after = fixed[2 + 2 * i];
  m.tool = fixed.back();
  m.errors.resize(0);
  m.joint_terms.lever.clear();
  return m;
}

Eigen::MatrixXd joint_term_basis(const ChainModel& model, const Eigen::VectorXd& q) {
  const int n = model.dof();
  if (q.size() != n)
    throw std::invalid_argument("joint terms: " + std::to_string(q.size()) + " joint values for a " + std::to_string(n) +
                                "-joint robot");
  const Lever lever(model);
  // Where each joint moves (`at`) and the lumped masses: every link frame's origin and the tool point.
  std::vector<Eigen::Isometry3d> at;
  std::vector<Eigen::Vector3d> masses;
  Eigen::Isometry3d frame = lever.base();
  for (int i = 0; i < n; ++i) {
    at.push_back(frame * lever.before(i));
    frame = at.back() * numeric::joint_motion(model.joints[i], q[i] + model.joints[i].offset) * lever.after(i);
    masses.push_back(frame.translation());
  }
  masses.push_back((frame * lever.tool()).translation());
  const Eigen::Vector3d gravity(0, 0, -1);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 3 * n);
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joints[i];
    const Eigen::Vector3d z = at[i].linear() * joint.axis, o = at[i].translation();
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
  if (index < 0 || index >= 3 * dof)
    throw std::out_of_range("joint term coefficient " + std::to_string(index) + " of " + std::to_string(3 * dof));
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
  JointTerms sum = joint_terms_of(joint_term_coefficients(a, dof) + joint_term_coefficients(b, dof), dof);
  sum.lever = a.lever.empty() ? b.lever : a.lever;
  return sum;
}

Eigen::VectorXd effective_joints(const ChainModel& model, const JointTerms& terms, const Eigen::VectorXd& q) {
  if (terms.empty()) return q;
  return q + joint_term_basis(model, q) * joint_term_coefficients(terms, model.dof());
}

}  // namespace kinegen
