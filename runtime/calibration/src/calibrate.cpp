#include "kinegen/calibration/calibrate.hpp"

#include "arm_problem.hpp"
#include "residuals.hpp"
#include "pose_weights.hpp"
#include "term_selection.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

// Tool position (and rotation) residual of one measurement, weighted so that
// orientation (rad) counts at the arm's scale: orientation residual * reach.
Eigen::VectorXd calibration_detail::residual(const Eigen::Isometry3d& T, const Measurements& m, std::size_t k, double reach,
                                             const Eigen::Isometry3d& world_from_sensor) {
  const int rows = m.kind == Measurement::Position ? 3 : 6;
  Eigen::VectorXd r(rows);
  r.head<3>() = T.translation() - world_from_sensor * m.position[k];
  if (rows == 6) {
    r.tail<3>() = so3::log(T.linear() * (world_from_sensor.linear() * so3::exp(m.rotation[k])).transpose()) * reach;
  }
  return r;
}

Eigen::VectorXd calibration_detail::residual(const Robot& robot, const Measurements& m, std::size_t k, const Eigen::VectorXd& eps) {
  return residual(robot.fk_errors(m.q[k], eps), m, k, robot.model().reach(), Eigen::Isometry3d::Identity());
}

// d residual / d (kept parameters), additive in eps: the right-perturbation
// Jacobian times the inverse of the parameterization's plus-Jacobian.
Eigen::MatrixXd calibration_detail::residual_jacobian(const Robot& robot, Measurement kind, const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& eps, const std::vector<int>& kept) {
  const int rows = kind == Measurement::Position ? 3 : 6;
  Eigen::MatrixXd Jt = error_jacobian_at(robot, q, eps).topRows(rows);
  if (rows == 6) Jt.bottomRows(3) *= robot.model().reach();
  Eigen::MatrixXd J(rows, kept.size());
  for (int k = 0; k <= robot.model().dof(); ++k) {
    const double* e = eps.data() + kErrorsPerFrame * k;
    const Eigen::Vector3d w(e[kErrP], e[kErrS], e[kErrR]);
    const Eigen::Matrix3d R = error_isometry(e).linear();
    // d log(exp(w) exp(d)) / d d = Jr(w)^-1, so d/dw = d/dd * Jr(w).
    const Eigen::Matrix3d Jr = so3::right_jacobian(w);
    const int c = kErrorsPerFrame * k;
    const Eigen::MatrixXd translation = Jt.middleCols(c, 3) * R.transpose();
    Eigen::MatrixXd rotation(rows, 3);  // columns about x, y, z
    rotation << Jt.col(c + kErrP), Jt.col(c + kErrS), Jt.col(c + kErrR);
    rotation = rotation * Jr;
    Jt.middleCols(c, 3) = translation;
    Jt.col(c + kErrP) = rotation.col(0);
    Jt.col(c + kErrS) = rotation.col(1);
    Jt.col(c + kErrR) = rotation.col(2);
  }
  for (std::size_t i = 0; i < kept.size(); ++i)
    J.col(i) = kept[i] >= 0 ? Eigen::VectorXd(Jt.col(kept[i])) : Eigen::VectorXd::Zero(rows);
  return J;
}

Eigen::VectorXd calibration_detail::row_weights(const Measurements& m, std::size_t k, double reach) {
  const int rows = m.kind == Measurement::Position ? 3 : 6;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(rows);
  if (m.position_sigma.empty()) return w;
  const double reference = m.sigma_reference > 0 ? m.sigma_reference : 1.0;
  w.head<3>() = m.position_sigma[k].cwiseInverse() * reference;
  if (rows == 6 && !m.rotation_sigma.empty()) w.tail<3>() = m.rotation_sigma[k].cwiseInverse() * (reference / reach);
  return w;
}

namespace {

using calibration_detail::residual;
using calibration_detail::residual_jacobian;

}  // namespace

namespace {

// The frames after each error transform: W_0 = base E_0, W_k = W_{k-1} A_k E_k.
std::vector<Eigen::Isometry3d> error_frames(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps) {
  const ChainModel& model = robot.model();
  const std::vector<Eigen::Isometry3d> links = robot.link_transforms(q);
  std::vector<Eigen::Isometry3d> W;
  W.reserve(model.dof() + 1);
  W.push_back(model.base * error_isometry(eps.data()));
  for (int k = 1; k <= model.dof(); ++k) {
    W.push_back(W.back() * links[k - 1] * error_isometry(eps.data() + kErrorsPerFrame * k));
  }
  return W;
}

}  // namespace

Eigen::MatrixXd error_jacobian_at(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps) {
  return numeric::error_jacobian_from_frames(error_frames(robot, q, eps), robot.model().tool);
}

// W_i precedes joint i as frames(q)[i] does in the nominal chain.
Eigen::MatrixXd jacobian_at(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps) {
  return numeric::jacobian_from_frames(robot.model(), error_frames(robot, q, eps));
}

namespace {

int rows_of(Measurement kind) { return kind == Measurement::Position ? 3 : 6; }

// Weighted residuals of every measurement (row_weights).
Eigen::VectorXd stacked_residual(const Robot& robot, const Measurements& m, const Eigen::VectorXd& eps) {
  const int rows = rows_of(m.kind);
  Eigen::VectorXd r(rows * m.size());
  for (std::size_t k = 0; k < m.size(); ++k) {
    r.segment(rows * k, rows) =
        residual(robot, m, k, eps).cwiseProduct(calibration_detail::row_weights(m, k, robot.model().reach()));
  }
  return r;
}

// Unweighted position error RMS (what is reported).
double position_rms(const Robot& robot, const Measurements& m, const Eigen::VectorXd& eps) {
  double sum = 0;
  for (std::size_t k = 0; k < m.size(); ++k) sum += residual(robot, m, k, eps).head<3>().squaredNorm();
  return std::sqrt(sum / m.size());
}

// The seed's method: the identification matrix at the nominal model,
// residuals from the nonlinear model, iterated until the step vanishes.
void solve_linear(const Robot& robot, const Measurements& m, const CalibrationOptions& options, Eigen::VectorXd& eps,
                  CalibrationResult& result) {
  const std::vector<int>& kept = result.identifiability.kept;
  const int p = static_cast<int>(kept.size()), rows = rows_of(m.kind);
  Eigen::MatrixXd G(rows * m.size(), p);
  for (std::size_t k = 0; k < m.size(); ++k) {
    const Eigen::MatrixXd J = robot.error_jacobian(m.q[k]);
    for (int c = 0; c < p; ++c) {
      G.block(rows * k, c, 3, 1) = J.block(0, kept[c], 3, 1);
      if (rows == 6) G.block(rows * k + 3, c, 3, 1) = J.block(3, kept[c], 3, 1) * robot.model().reach();
    }
    G.middleRows(rows * k, rows) =
        calibration_detail::row_weights(m, k, robot.model().reach()).asDiagonal() * G.middleRows(rows * k, rows);
  }
  const linalg::PivotedQr qr(G);
  const double start = stacked_residual(robot, m, eps).squaredNorm();
  bool converged = false;
  for (result.iterations = 0; result.iterations < options.max_iterations && !converged && eps.allFinite();) {
    ++result.iterations;
    const Eigen::VectorXd step = qr.solve(-stacked_residual(robot, m, eps));
    for (int c = 0; c < p; ++c) eps[kept[c]] += step[c];
    converged = step.norm() <= 1e-13 * (1 + eps.norm());
  }
  // Its matrix is the nominal arm's: far from the arm it can step away from the fit, never to be written.
  const double end = stacked_residual(robot, m, eps).squaredNorm();
  if (!std::isfinite(end) || end > start) {
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, "%.4g to %.4g %s in %d iterations",
                  position_rms(robot, m, Eigen::VectorXd::Zero(eps.size())), position_rms(robot, m, eps),
                  to_string(robot.model().length_unit), result.iterations);
    throw CalibrationFailure(std::string("the linear iteration (method linear) diverged: the position residual RMS went from ") +
                             numbers +
                             " (its identification matrix is the nominal arm's, too far from this one): no "
                             "calibration; method lm (Levenberg-Marquardt) solves it");
  }
  if (!converged) {
    calibration_detail::note_termination(Termination::IterationLimit,
                                         "no convergence in " + std::to_string(options.max_iterations) + " iterations", result,
                                         "the linear iteration (method linear)");
  }
}

// Levenberg-Marquardt on the one arm problem (arm_problem.hpp), the kept
// parameters only; with a robust loss, iteratively reweighted (solve_robustly).
calibration_detail::ArmSolution solve_lm(const Robot& robot, calibration_detail::ArmProblem& problem,
                                         const CalibrationOptions& options, CalibrationResult& result) {
  using namespace calibration_detail;
  return solve_robustly(robot, problem, {}, [&](const ArmSolution& start) {
    // a solve that stopped short is reported, never silently returned
    ArmSolution x = solve_arm(robot, problem, start, options.max_iterations, false);
    result.iterations += x.iterations;
    note_termination(x.termination, x.message, result);
    return x;
  });
}

}  // namespace

void calibration_detail::warn_poorly_observable(const ArmSolution& x, const std::vector<int>& kept, CalibrationResult& result) {
  const Eigen::MatrixXd inverse = x.information.inverse();
  for (std::size_t c = 0; c < kept.size(); ++c) {
    const double inflation = x.information(c, c) * inverse(c, c);
    if (inflation > 100) result.poorly_observable.push_back({error_parameter_name(kept[c]), std::round(inflation)});
  }
  std::vector<PoorlyObservable>& p = result.poorly_observable;
  if (p.empty()) return;
  std::stable_sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.variance_inflation > b.variance_inflation; });
  std::string worst;
  for (std::size_t k = 0; k < std::min<std::size_t>(3, p.size()); ++k) worst += (k ? ", " : "") + p[k].name;
  if (p.size() > 3) worst += " and " + std::to_string(p.size() - 3) + " more";
  result.warnings.push_back(std::to_string(p.size()) + " of " + std::to_string(kept.size()) +
                            " parameters are poorly observable from these poses (variance inflated by correlation up to " +
                            number_text(p.front().variance_inflation) + "x: " + worst + "); plan poses (kinegen plan-poses)");
}

CalibrationResult calibrate(const Robot& robot, const Measurements& m, const CalibrationOptions& options) {
  using namespace calibration_detail;
  if (std::string why; !options.validate(&why)) throw std::invalid_argument("calibration options: " + why);
  if (estimates_pose_weights(options, {m})) {
    return with_estimated_weights<CalibrationResult>(
        robot, {m}, options,
        [&](const std::vector<Measurements>& s, const CalibrationOptions& o) { return calibrate(robot, s[0], o); });
  }
  CalibrationResult result;
  result.identifiability = chosen_analysis(
      robot.model(), m.kind, options,
      [&](const ParameterChoice& choice) {
        IdentifiabilityReport report = analyze_identifiability(robot.model(), m.kind);
        apply_choice(robot.model(), report, choice);
        return report;
      },
      result);
  calibration_detail::check_excitation(robot.model(), m, result.identifiability);
  const std::vector<Measurements> series = {m};
  ArmProblem problem{series, result.identifiability.kept, {}, false, false, {}};
  problem.loss = options.loss;
  ArmSolution x;
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof()));
  result.rms_before = position_rms(robot, m, eps);
  if (options.method == CalibrationMethod::Linear) {
    solve_linear(robot, m, options, eps, result);
    x.geometric = Eigen::VectorXd(problem.kept.size());
    for (std::size_t c = 0; c < problem.kept.size(); ++c) x.geometric[c] = eps[problem.kept[c]];
  } else {
    x = solve_lm(robot, problem, options, result);
    eps = expand_kept(x.geometric.data(), problem.kept, robot.model().dof());
  }
  arm_statistics(robot, problem, x);
  result.errors = eps;
  result.rms_after = position_rms(robot, m, eps);
  if (!std::isfinite(result.rms_after)) {
    throw CalibrationFailure(std::string("the ") +
                             (options.method == CalibrationMethod::Linear ? "linear iteration" : "Levenberg-Marquardt solve") +
                             " ended with a residual that is not finite: no calibration");
  }
  result.sigma = x.sigma;
  result.covariance = x.covariance;
  result.fit_dof = x.fit_dof;
  result.stddev = Eigen::VectorXd::Zero(result.errors.size());
  for (std::size_t c = 0; c < problem.kept.size(); ++c) result.stddev[problem.kept[c]] = std::sqrt(result.covariance(c, c));
  calibration_detail::warn_poorly_observable(x, problem.kept, result);
  if (options.terms != JointTermSet::None) add_joint_terms(robot, m, options, result);
  if (options.registration_baseline) {
    result.registration =
        is_registration_level(options) ? result.errors : calibrate(robot, m, registration_options(options)).errors;
  }
  return result;
}

std::vector<double> calibration_detail::position_distances(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& m,
                                                           const JointTerms& terms) {
  std::vector<double> d;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const Eigen::VectorXd q = joints_with_terms(robot, terms, m.q[k]);
    d.push_back((robot.fk_errors(q, eps).translation() - m.position[k]).norm());
  }
  return d;
}

ErrorStatistics position_errors(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& m, const JointTerms& terms) {
  std::vector<double> d = calibration_detail::position_distances(robot, eps, m, terms);
  ErrorStatistics s;
  if (d.empty()) return s;
  double sum = 0, squares = 0;
  for (double v : d) sum += v, squares += v * v;
  s.mean = sum / d.size();
  s.rms = std::sqrt(squares / d.size());
  s.max = *std::max_element(d.begin(), d.end());
  std::sort(d.begin(), d.end());
  s.p95 = d[std::min(d.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * d.size())) - 1)];
  return s;
}

}  // namespace kinegen
