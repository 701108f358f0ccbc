#include "kinegen/ik/ik.hpp"
#include "kinegen/ik/turns.hpp"

#include "kinegen/ik/closed_form.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "kinegen/codegen/analytic_ik.hpp"
#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/codegen/polynomial.hpp"
#include "kinegen/codegen/so3.hpp"
#include "solution_tools.hpp"

namespace kinegen {

using ik_detail::wrap;
using ik_tools::add_distinct;
using ik_tools::make_solution;
using ik_tools::newton;

namespace {

constexpr EnumWords<IkSolveMethod, 2> kSolveMethods = {
    {{IkSolveMethod::Analytic, "analytic"}, {IkSolveMethod::Numeric, "numeric"}}};
constexpr EnumWords<IkCode, 3> kCodes = {{{IkCode::None, ""}, {IkCode::Generated, "generated"}, {IkCode::Runtime, "runtime"}}};

}  // namespace

const char* to_string(IkSolveMethod method) { return word_of(kSolveMethods, method); }
std::optional<IkSolveMethod> ik_solve_method_from_string(const std::string& word) { return value_of(kSolveMethods, word); }
const char* to_string(IkCode code) { return word_of(kCodes, code); }
std::optional<IkCode> ik_code_from_string(const std::string& word) { return value_of(kCodes, word); }

std::optional<SphericalWristIk> SphericalWristIk::derive(const ChainModel& model, std::string* why_not) {
  std::optional<SphericalWrist> structure = find_spherical_wrist(model, why_not);
  if (!structure) return std::nullopt;
  SphericalWristIk ik;
  ik.data_ = std::make_shared<const SphericalWrist>(std::move(*structure));
  ik.model_ = std::make_shared<const ChainModel>(model);
  ik.chain_ = polish_chain(model);
  return ik;
}

namespace {

// Pieper's reduction for one target: joint 3's equation and the arm (joints 1
// to 3) that goes with each of its roots. Joint 3's variable x is the motion
// value (angle or travel, offset included).
struct Reduction {
  const SphericalWrist& d;
  Eigen::Vector3d pw;  // the wrist centre in joint 1's frame
  double reach;
  Eigen::Matrix2d M_inverse = d.full_rank ? Eigen::Matrix2d(d.M.inverse()) : Eigen::Matrix2d::Zero();

  struct Terms {
    Eigen::Vector3d h;
    double e1, e2, e3;
  };
  Terms terms(double x) const {
    Terms t;
    t.h = d.prismatic3 ? Eigen::Vector3d(d.P + x * d.U) : Eigen::Vector3d(d.P + std::cos(x) * d.U + std::sin(x) * d.V);
    t.e1 = 0.5 * (pw.squaredNorm() - d.t1.squaredNorm() - t.h.squaredNorm()) - d.w.z() * t.h.z();
    t.e2 = pw.z() - d.t1.z() - d.r3.z() * t.h.z();
    t.e3 = t.h.squaredNorm() - t.h.z() * t.h.z();
    return t;
  }
  // The equation in x alone whose roots give joint 3.
  double equation(double x) const {
    const Terms t = terms(x);
    if (d.full_rank) {
      const Eigen::Vector2d g = M_inverse * Eigen::Vector2d(t.e1, t.e2);
      return (g.squaredNorm() - t.e3) / (reach * reach);
    }
    return d.left_null.dot(Eigen::Vector2d(t.e1, t.e2)) / (reach * reach);
  }
  std::vector<double> joint3_roots(DecisionMargins& margins) const;
  // g = Rz(theta2) h(x) (x, y) for a root: one point, or where a line meets a circle.
  std::vector<Eigen::Vector2d> arm_solutions(const Terms& t, DecisionMargins& margins) const;
};

std::vector<double> Reduction::joint3_roots(DecisionMargins& margins) const {
  // x(u): t = tan(x/2) for a revolute joint 3, x = scale * u for a prismatic one.
  auto x_of = [&](double u) { return d.prismatic3 ? d.scale3 * u : 2 * std::atan(u); };
  auto weight = [&](double u) { return d.prismatic3 ? 1.0 : (1 + u * u) * (1 + u * u); };
  // The weighted equation is a polynomial of degree <= 4 in u: interpolate it at 5 points.
  static const Eigen::Matrix<double, 5, 5> kVandermondeInverse = [] {
    Eigen::Matrix<double, 5, 5> V;
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 5; ++c) V(r, c) = std::pow(r - 2.0, c);
    return Eigen::Matrix<double, 5, 5>(V.inverse());
  }();
  Eigen::Matrix<double, 5, 1> samples;
  for (int k = 0; k < 5; ++k) samples[k] = weight(k - 2.0) * equation(x_of(k - 2.0));
  std::vector<double> xs;
  const Eigen::Matrix<double, 5, 1> c = kVandermondeInverse * samples;
  std::array<double, 4> us;
  // The equation is (|g|^2 - e3) / reach^2: twice the units of the harmonic forms' margins
  // ((|h|^2 - |g|^2) / (2 reach^2), the generated decoupled method's), so its gap is halved.
  DecisionMargins own;
  const int root_count = real_roots({c[0], c[1], c[2], c[3], c[4]}, us, &own, !d.prismatic3);
  margins.note_gap(own.gap / 2);
  margins.note_radius(own.radius);
  for (int k = 0; k < root_count; ++k) xs.push_back(x_of(us[k]));
  if (!d.prismatic3 && std::abs(equation(M_PI)) < 1e-9) xs.push_back(M_PI);  // the root at u = infinity
  // Polish each root on the unweighted equation (secant steps).
  for (double& x : xs) {
    for (int it = 0; it < 2; ++it) {
      const double step = 1e-7 * (d.prismatic3 ? d.scale3 : 1.0);
      const double f = equation(x), df = (equation(x + step) - equation(x - step)) / (2 * step);
      if (df == 0) break;
      x -= f / df;
    }
  }
  return xs;
}

std::vector<Eigen::Vector2d> Reduction::arm_solutions(const Terms& t, DecisionMargins& margins) const {
  if (d.full_rank) return {M_inverse * Eigen::Vector2d(t.e1, t.e2)};
  // Line row . g = e_row meets the circle |g|^2 = e3.
  const Eigen::Vector2d row = d.M.row(d.line_row).transpose();
  const double e = d.line_row == 0 ? t.e1 : t.e2;
  const Eigen::Vector2d foot = row * (e / row.squaredNorm());
  const Eigen::Vector2d along(-row.y() / row.norm(), row.x() / row.norm());
  const double rest = t.e3 - foot.squaredNorm();
  if (rest < 0) margins.note_gap(-rest / (2 * reach * reach));
  if (rest < -1e-9 * reach * reach) return {};
  const double s = std::sqrt(std::max(0.0, rest));
  if (s > 0) return {foot + s * along, foot - s * along};
  return {foot};
}

// The wrist's solutions (joints 4 to 6) for one arm solution: B4 Rz(t4) C45
// Rz(t5) C56 Rz(t6) A6 = R36; each a candidate for the polish kernel.
struct WristStep {
  const ChainModel& model;
  const SphericalWrist& d;
  const Eigen::Isometry3d& T0;
  double current4;  // joint 4 at the wrist singularity

  void solve(const Eigen::VectorXd& q, const Eigen::Matrix3d& R03, bool shoulder_singular,
             IkCandidates<6, closed_form::kGeneral6RMaxCandidates>& out) const {
    const Eigen::Matrix3d N = d.B4.transpose() * R03.transpose() * T0.linear() * d.A6.transpose();
    const Eigen::Vector3d nz = N.col(2), m = d.C45.col(2), u = d.C56.col(2);
    const double a = m.x() * nz.x() + m.y() * nz.y(), b = m.x() * nz.y() - m.y() * nz.x();
    const double rhs = u.z() - m.z() * nz.z();
    std::vector<double> theta4s;
    const bool wrist_singular = std::hypot(a, b) < 1e-9;
    if (wrist_singular) {  // joints 4 and 6 aligned: keep joint 4, joint 6 takes the rest
      theta4s.push_back(current4 + d.offset[3]);
      out.margins.note_radius(0);
    } else {  // none: this arm branch cannot reach the orientation
      double c4[2], s4[2];
      const int n = ik_detail::harmonic_roots(a, b, -rhs, c4, s4, &out.margins, 1.0, 1.0);
      for (int k = 0; k < n; ++k) theta4s.push_back(std::atan2(s4[k], c4[k]));
    }
    for (double theta4 : theta4s) {
      const Eigen::Vector3d wv = d.C45.transpose() * rot_z(-theta4).linear() * nz;
      const double theta5 = std::atan2(wv.y(), wv.x()) - std::atan2(u.y(), u.x());
      const Eigen::Matrix3d K = (rot_z(theta4).linear() * d.C45 * rot_z(theta5).linear() * d.C56).transpose() * N;
      const double theta6 = std::atan2(K(1, 0), K(0, 0));
      Eigen::VectorXd full = q;
      full[3] = wrap(theta4 - d.offset[3]);
      full[4] = wrap(theta5 - d.offset[4]);
      full[5] = wrap(theta6 - d.offset[5]);
      ik_tools::add_joint_values(model, full, wrist_singular, shoulder_singular, out);
    }
  }
};

}  // namespace

void SphericalWristIk::candidates(const Eigen::Isometry3d& target, const IkOptions& options,
                                  IkCandidates<6, closed_form::kGeneral6RMaxCandidates>& out) const {
  const SphericalWrist& d = *data_;
  const double reach = model_->reach();
  const Eigen::Isometry3d T0 = d.base_inverse * target * d.tool_inverse;  // frame 6 in joint 1's frame
  const Reduction reduction{d, T0 * d.wrist_in_6, reach};
  const Eigen::Vector3d& pw = reduction.pw;
  const double current1 = options.current ? (*options.current)[0] : 0;
  const WristStep wrist{*model_, d, T0, options.current ? (*options.current)[3] : 0};
  for (double x : reduction.joint3_roots(out.margins)) {
    const Reduction::Terms t = reduction.terms(x);
    for (const Eigen::Vector2d& g : reduction.arm_solutions(t, out.margins)) {
      const double theta2 = std::atan2(g.y(), g.x()) - std::atan2(t.h.y(), t.h.x());
      const Eigen::Vector3d v = d.R1 * Eigen::Vector3d(g.x(), g.y(), t.h.z()) + d.t1;
      out.margins.note_radius(std::min(v.head<2>().norm(), pw.head<2>().norm()) / reach);
      const bool shoulder_singular = v.head<2>().norm() < 1e-9 * reach;
      const double theta1 = shoulder_singular ? current1 + d.offset[0] : std::atan2(pw.y(), pw.x()) - std::atan2(v.y(), v.x());
      Eigen::VectorXd q(6);
      q[0] = wrap(theta1 - d.offset[0]);
      q[1] = wrap(theta2 - d.offset[1]);
      q[2] = d.prismatic3 ? x - d.offset[2] : wrap(x - d.offset[2]);
      // Orientation of frame 3, then the wrist.
      const Eigen::Matrix3d R03 = rot_z(theta1).linear() * d.R1 * rot_z(theta2).linear() * d.before3_to_motion *
                                  (d.prismatic3 ? Eigen::Matrix3d::Identity() : Eigen::Matrix3d(rot_z(x).linear())) * d.after3;
      wrist.solve(q, R03, shoulder_singular, out);
    }
  }
}

IkResult SphericalWristIk::solve(const Robot& /*robot*/, const Eigen::Isometry3d& target, const IkOptions& options) const {
  IkResult result;
  result.method = IkSolveMethod::Analytic;
  result.code = IkCode::Runtime;
  ik_tools::Candidates c;
  candidates(target, options, c);
  ik_tools::finish_candidates(*model_, chain_, c, target, options.tolerance, 4, result);
  result.reachable = !result.solutions.empty();
  return result;
}

IkResult numeric_ik(const Robot& robot, const Eigen::Isometry3d& target, const IkOptions& options) {
  const ChainModel& model = robot.model();
  const double reach = model.reach();
  IkResult result;
  result.method = IkSolveMethod::Numeric;
  std::mt19937_64 rng(options.seed);
  double closest = INFINITY;
  for (int k = 0; k < options.seeds; ++k) {
    Eigen::VectorXd q = k == 0 && options.current ? *options.current : random_configuration(model, rng);
    double lambda = 1e-3;
    Eigen::Matrix<double, 6, 1> e = pose_error(robot.fk(q), target);
    auto cost = [&](const Eigen::Matrix<double, 6, 1>& err) {
      return options.position_only ? err.head<3>().squaredNorm() / (reach * reach)
                                   : err.head<3>().squaredNorm() / (reach * reach) + err.tail<3>().squaredNorm();
    };
    double previous = cost(e);
    int stalled = 0;
    for (int it = 0; it < 150; ++it) {
      if (e.head<3>().norm() <= options.tolerance * reach && (options.position_only || e.tail<3>().norm() <= options.tolerance)) {
        break;
      }
      Eigen::MatrixXd J = robot.jacobian(q);
      Eigen::VectorXd b = e;
      J.topRows(3) /= reach;
      b.head<3>() /= reach;
      if (options.position_only) {
        J = Eigen::MatrixXd(J.topRows(3));
        b = Eigen::VectorXd(b.head<3>());
      }
      // Levenberg-Marquardt (damped least squares) step, clamped to the limits.
      const Eigen::MatrixXd H = J.transpose() * J;
      const Eigen::VectorXd step =
          (H + lambda * Eigen::MatrixXd(H.diagonal().asDiagonal()) + 1e-12 * Eigen::MatrixXd::Identity(H.rows(), H.rows()))
              .ldlt()
              .solve(J.transpose() * b);
      Eigen::VectorXd trial = q + step;
      for (int i = 0; i < model.dof(); ++i) trial[i] = std::clamp(trial[i], model.joints[i].lower, model.joints[i].upper);
      const Eigen::Matrix<double, 6, 1> e_trial = pose_error(robot.fk(trial), target);
      if (cost(e_trial) < cost(e)) {
        q = trial;
        e = e_trial;
        lambda = std::max(lambda / 3, 1e-9);
        // A local minimum away from the target (typically against a limit): restart elsewhere.
        stalled = cost(e) > 0.999 * previous ? stalled + 1 : 0;
        previous = cost(e);
        if (stalled > 10 && cost(e) > 1e-6) break;
      } else {
        lambda *= 4;
        if (lambda > 1e8) break;
      }
    }
    closest = std::min(closest, e.head<3>().norm());
    IkSolution s = make_solution(robot, q, target, options.position_only, robot.fk(q));
    if (s.position_residual <= 1e-9 * reach && s.rotation_residual <= 1e-9) add_distinct(model, result.solutions, s);
  }
  result.reachable = !result.solutions.empty();
  if (!result.reachable) result.distance_outside = closest;
  return result;
}

namespace {

// The elbow (frame 2's origin) above the line from the shoulder (frame 1) to
// the wrist centre (frame 4), along world z: the seed's TA-40 rule (section 4.5).
bool elbow_up(const ChainModel& model, const Eigen::VectorXd& q) {
  const auto f = numeric::frames(model, q);
  const Eigen::Vector3d shoulder = f[1].translation(), elbow = f[2].translation(), wrist = f[4].translation();
  const Eigen::Vector3d line = wrist - shoulder;
  const Eigen::Vector3d foot = shoulder + line * ((elbow - shoulder).dot(line) / line.squaredNorm());
  return (elbow - foot).z() > 0;
}

bool satisfies(const ChainModel& model, IkPreference preference, const Eigen::VectorXd& q) {
  switch (preference) {
    case IkPreference::ElbowUp: return model.dof() >= 4 && elbow_up(model, q);
    case IkPreference::ElbowDown: return model.dof() >= 4 && !elbow_up(model, q);
    case IkPreference::WristNoFlip: return model.dof() >= 5 && q[4] >= 0;
    case IkPreference::WristFlip: return model.dof() >= 5 && q[4] < 0;
  }
  return true;
}

}  // namespace

int choose_solution(const ChainModel& model, const IkResult& result, const std::optional<Eigen::VectorXd>& current,
                    const Eigen::VectorXd& weights) {
  if (weights.size() != 0 && (weights.size() != model.dof() || (weights.array() < 0).any() || !weights.allFinite())) {
    throw std::invalid_argument("IK joint weights: expected " + std::to_string(model.dof()) + " finite values >= 0, given " +
                                std::to_string(weights.size()));
  }
  const Eigen::VectorXd reference = current ? *current : Eigen::VectorXd((model.lower_limits() + model.upper_limits()) / 2);
  // Weights relative to the largest, so that no product overflows (only their ratios choose).
  Eigen::VectorXd w = weights.size() ? weights : Eigen::VectorXd::Ones(model.dof());
  if (w.maxCoeff() > 0) w /= w.maxCoeff();
  // Lexicographic: limits, then each declared preference in order, then the
  // weighted distance; no distance can outweigh a rule.
  std::vector<bool> best_rules;
  double best_distance = INFINITY;
  int best = -1;
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    const IkSolution& s = result.solutions[k];
    std::vector<bool> broken = {!s.within_limits};
    for (IkPreference p : model.ik_preferences) broken.push_back(!satisfies(model, p, s.q));
    const double distance = std::sqrt((w.array() * (s.q - reference).array().square()).sum());
    if (best < 0 || broken < best_rules || (broken == best_rules && distance < best_distance)) {
      best = static_cast<int>(k), best_rules = broken, best_distance = distance;
    }
  }
  return best;
}

IkResult refine_for_errors(const Robot& robot, const Eigen::VectorXd& eps, const Eigen::Isometry3d& target,
                           const IkResult& nominal, const IkOptions& options) {
  ChainModel calibrated = robot.model();
  apply_errors(calibrated, eps);
  if (calibrated.joint_terms.empty()) {
    // The calibrated arm's own closed form (its nominal structure's, polished; ClosedFormIk).
    const auto arm = numeric_robot(calibrated);
    IkResult own = solve_ik(*arm, target, options);
    if (own.method == IkSolveMethod::Analytic) return own;
  }
  IkResult result = nominal;
  result.solutions.clear();
  auto pose_of = [&](const Eigen::VectorXd& q) { return robot.fk_errors(q, eps); };
  auto jacobian_of = [&](const Eigen::VectorXd& q) { return numeric::jacobian(calibrated, q); };
  for (IkSolution s : nominal.solutions) {
    Eigen::VectorXd q = s.q;
    // 1e-13 of the reach: below 1e-9 of the length unit for arms up to 10 000 units.
    if (!newton(robot, target, options.position_only, 1e-13, pose_of, jacobian_of, q, 30, 1e-11)) continue;
    IkSolution refined = make_solution(robot, q, target, options.position_only, robot.fk_errors(q, eps));
    refined.wrist_singular = s.wrist_singular;
    refined.shoulder_singular = s.shoulder_singular;
    result.solutions.push_back(refined);
  }
  result.reachable = !result.solutions.empty();
  return result;
}

Eigen::Isometry3d target_from_point(const Eigen::Vector3d& point, const Eigen::Vector3d& approach, double roll) {
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d helper = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x0 = helper.cross(z).normalized();
  const Eigen::Vector3d y0 = z.cross(x0);
  Eigen::Matrix3d R;
  R << x0, y0, z;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = point;
  return T;
}

}  // namespace kinegen
