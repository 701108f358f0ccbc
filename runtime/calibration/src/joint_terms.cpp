// Non-geometric joint terms identified with the geometric errors (solver.hpp,
// JointTermSet), and with the sensor frames when there are any: a further
// parameter block of the one arm problem (arm_problem.hpp), the joint values
// replaced by q + B(q) c; term columns that the measurements cannot tell from
// the geometric parameters or the frames are dropped; Auto chooses the terms
// by k-fold cross-validation on the fit rows (with three sensor series or
// more: each series held out in turn).
#include "term_selection.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "residuals.hpp"

namespace kinegen {

namespace calibration_detail {

std::string term_column_name(int column, int dof) {
  return column < 3 * dof ? joint_term_coefficient_name(column, dof) : "offset_" + std::to_string(column - 3 * dof + 1);
}

namespace {

// The set's columns, and the stacked matrix [geometric | frames | terms] of `problem`'s poses.
Eigen::MatrixXd term_matrix(const Robot& robot, const ArmProblem& problem, const std::vector<int>& columns,
                            std::vector<bool>& no_effect) {
  const int n = robot.model().dof();
  const std::vector<int> rigid = {0, 1, 2, 3, 4, 5};  // E_0: a rigid motion in front of the arm
  const int fs = problem.frame_size(), frames = fs > 0 ? static_cast<int>(problem.series.size()) : 0;
  const int g = static_cast<int>(problem.kept.size()) + fs * frames, t = static_cast<int>(columns.size());
  std::size_t rows = 0;
  for (const Measurements& m : problem.series) rows += m.size();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * rows, g + t);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(n));
  // A torque shape that is zero up to rounding (a vertical first axis, a roll
  // axis through the tool point) deflects nothing: not a term. Nor is a
  // deflection that moves the tool by rounding only (a roll axis through the
  // measured point: its harmonics), however it is scaled.
  no_effect.assign(columns.size(), true);
  Eigen::VectorXd basis_norm2 = Eigen::VectorXd::Zero(t);
  std::size_t row = 0;
  for (std::size_t s = 0; s < problem.series.size(); ++s) {
    for (const Eigen::VectorXd& q : problem.series[s].q) {
      const Eigen::MatrixXd B = selected_basis(robot.model(), q, columns);
      A.block(3 * row, 0, 3, problem.kept.size()) = residual_jacobian(robot, Measurement::Position, q, zero, problem.kept);
      if (fs == 6)
        A.block(3 * row, problem.kept.size() + 6 * s, 3, 6) = residual_jacobian(robot, Measurement::Position, q, zero, rigid);
      if (fs == 3) A.block(3 * row, problem.kept.size() + 3 * s, 3, 3) = -Eigen::Matrix3d::Identity();  // the fixed point
      A.block(3 * row, g, 3, t) = robot.jacobian(q).topRows(3) * B;
      for (int c = 0; c < t; ++c) {
        const double scale = columns[c] < n ? 1e-9 * std::max(1.0, robot.model().reach()) : 1e-9;
        if (B.col(c).cwiseAbs().maxCoeff() > scale) no_effect[c] = false;
        basis_norm2[c] += B.col(c).squaredNorm();
      }
      ++row;
    }
  }
  for (int c = 0; c < t; ++c) {
    if (A.col(g + c).norm() <= 1e-9 * robot.model().reach() * std::sqrt(basis_norm2[c])) no_effect[c] = true;
  }
  for (int c = 0; c < A.cols(); ++c) A.col(c) /= std::max(A.col(c).norm(), 1e-300);
  return A;
}

}  // namespace

// The scaled identification matrix on these poses with the term columns
// appended (unit joint deflections), each column of unit length; the term
// columns' parts outside the range of the others (which are always
// identified) must be independent, by rank-revealing QR.
TermColumns usable_term_columns(const Robot& robot, const ArmProblem& problem, const std::vector<int>& columns) {
  const int n = robot.model().dof();
  std::vector<bool> no_effect;
  const Eigen::MatrixXd A = term_matrix(robot, problem, columns, no_effect);
  const int t = static_cast<int>(columns.size()), g = static_cast<int>(A.cols()) - t;
  // The terms' parts that no combination of the other unknowns makes.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> others(A.leftCols(g));
  others.setThreshold(1e-9);
  Eigen::MatrixXd T = A.rightCols(t);
  if (g > 0) T -= A.leftCols(g) * others.solve(T);  // the least-squares residual of each term column
  TermColumns out;
  std::vector<int> candidates;
  auto eliminate = [&](int c, const char* rule, const char* why) {
    out.eliminated.push_back({term_column_name(columns[c], n), rule, why});
  };
  for (int c = 0; c < t; ++c) {
    if (no_effect[c]) {
      eliminate(c, "no-effect",
                "on these poses it does not move the measured point (no load about its axis, or an axis through the point)");
    } else if (T.col(c).norm() < 1e-7) {
      eliminate(c, "geometric-dependency",
                "on these poses its effect is one the geometric parameters (and any sensor frames or "
                "fixed points) have, e.g. a constant load: an offset");
    } else {
      T.col(c) /= T.col(c).norm();
      candidates.push_back(c);
    }
  }
  if (candidates.empty()) return out;
  Eigen::MatrixXd C(T.rows(), candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) C.col(i) = T.col(candidates[i]);
  const linalg::PivotedQr qr(C, 1e-7);
  const std::vector<int> order = qr.column_order();
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    if (i < qr.rank()) {
      out.usable.push_back(columns[candidates[order[i]]]);
    } else {
      eliminate(candidates[order[i]], "term-dependency", "on these poses its effect is a combination of the other terms'");
    }
  }
  std::sort(out.usable.begin(), out.usable.end());
  return out;
}

namespace {

TermColumns usable_columns(const Robot& robot, const ArmProblem& problem, JointTermSet set) {
  const int n = robot.model().dof();
  std::vector<int> columns;
  for (int c = 0; c < 3 * n; ++c) {
    const bool compliance = c < n, prismatic = robot.model().joints[c % n].type == JointType::Prismatic;
    if (!compliance && prismatic) continue;  // harmonics are for revolute joints
    if (set == JointTermSet::All || (set == JointTermSet::Compliance) == compliance) columns.push_back(c);
  }
  return usable_term_columns(robot, problem, columns);
}

Measurements rows_of(const Measurements& m, int folds, int fold, bool held) {
  Measurements out;
  out.kind = m.kind;
  out.sigma_reference = m.sigma_reference;
  for (std::size_t k = 0; k < m.size(); ++k) {
    if ((static_cast<int>(k % folds) == fold) != held) continue;
    out.q.push_back(m.q[k]);
    out.position.push_back(m.position[k]);
    if (m.kind == Measurement::Pose) out.rotation.push_back(m.rotation[k]);
    if (!m.position_sigma.empty()) out.position_sigma.push_back(m.position_sigma[k]);
    if (!m.rotation_sigma.empty()) out.rotation_sigma.push_back(m.rotation_sigma[k]);
  }
  return out;
}

// The joint terms of a solution's term values.
JointTerms terms_of(const ArmProblem& problem, const Eigen::VectorXd& values, int dof) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(3 * dof);
  for (std::size_t i = 0; i < problem.columns.size(); ++i) {
    if (problem.columns[i] < 3 * dof) c[problem.columns[i]] = values[i];  // not the offsets (3n + i)
  }
  return joint_terms_of(c, dof);
}

// Leave-one-series-out with the term columns (three series or more in sensor
// frames: sessions, each its own set-up): each series held out, the others
// fitted with their frames, the held-out one seen through a frame registered
// in closed form on its rows (validate --frame sensor); the mean of the series' RMS.
double session_cross_validated_rms(const Robot& robot, const ArmProblem& problem, const ArmSolution& start,
                                   const CalibrationOptions& options) {
  const int n = robot.model().dof();
  double sum = 0;
  for (std::size_t s = 0; s < problem.series.size(); ++s) {
    std::vector<Measurements> train;
    ArmSolution from = start;
    from.terms.resize(0);
    from.frames.clear();
    for (std::size_t t = 0; t < problem.series.size(); ++t) {
      if (t != s) train.push_back(problem.series[t]), from.frames.push_back(start.frames[t]);
    }
    const ArmProblem fold{train, problem.kept, problem.columns, problem.free_frames, problem.fixed_points, problem.distances};
    const ArmSolution x = solve_arm(robot, fold, from, options.max_iterations, false);
    const Eigen::VectorXd eps = expand_kept(x.geometric.data(), problem.kept, n);
    const JointTerms terms = terms_of(problem, x.terms, n);
    const Measurements& held = problem.series[s];
    sum += position_errors(robot, eps, to_world(held, register_series(robot, eps, held, terms)), terms).rms;
  }
  return sum / problem.series.size();
}

// Held-out position RMS of k-fold cross-validation with the term columns
// (every series split alike; the frames re-identified in every fold), or of
// the sessions held out in turn (session_cross_validated_rms).
double cross_validated_rms(const Robot& robot, const ArmProblem& problem, const ArmSolution& start,
                           const CalibrationOptions& options) {
  if (problem.frame_size() == 6 && problem.chains.empty() && problem.series.size() >= 3) {
    return session_cross_validated_rms(robot, problem, start, options);
  }
  double sum = 0;
  std::size_t count = 0;
  const int n = robot.model().dof();
  for (int fold = 0; fold < options.folds; ++fold) {
    std::vector<Measurements> train, test;
    for (const Measurements& m : problem.series) {
      train.push_back(rows_of(m, options.folds, fold, false));
      test.push_back(rows_of(m, options.folds, fold, true));
    }
    const ArmProblem fold_problem{
        train, problem.kept, problem.columns, problem.free_frames, problem.fixed_points, problem.distances};
    ArmSolution from = start;
    from.terms.resize(0);
    const ArmSolution x = solve_arm(robot, fold_problem, from, options.max_iterations, false);
    const Eigen::VectorXd eps = expand_kept(x.geometric.data(), problem.kept, n);
    for (std::size_t s = 0; s < test.size(); ++s) {
      const Measurements world = problem.frame_size() > 0 ? to_world(test[s], frame_isometry(x.frames[s])) : test[s];
      const ErrorStatistics e = position_errors(robot, eps, world, terms_of(problem, x.terms, n));
      sum += e.rms * e.rms * world.size();
      count += world.size();
    }
  }
  return std::sqrt(sum / std::max<std::size_t>(count, 1));
}

}  // namespace

std::vector<int> choose_term_columns(const Robot& robot, const ArmProblem& problem, const ArmSolution& start,
                                     const CalibrationOptions& options, CalibrationResult& result) {
  JointTermSet chosen = options.terms;
  if (options.terms == JointTermSet::Auto) {
    chosen = JointTermSet::None;
    // In order of size, a set replaces the one chosen so far only if it beats it by minimum_gain.
    double best = 0;
    for (JointTermSet set : {JointTermSet::None, JointTermSet::Compliance, JointTermSet::Harmonics, JointTermSet::All}) {
      ArmProblem candidate{problem.series, problem.kept, {}, problem.free_frames, problem.fixed_points, problem.distances};
      if (set != JointTermSet::None) candidate.columns = usable_columns(robot, problem, set).usable;
      if (set != JointTermSet::None && candidate.columns.empty()) continue;
      const double rms = cross_validated_rms(robot, candidate, start, options);
      result.term_selection.push_back({to_string(set), rms, false});
      if (set == JointTermSet::None) {
        best = rms;
      } else if (rms < best * (1 - options.minimum_gain)) {
        best = rms, chosen = set;
      }
    }
    for (auto& c : result.term_selection) c.chosen = c.name == to_string(chosen);
  }
  if (chosen == JointTermSet::None) return {};
  TermColumns columns = usable_columns(robot, problem, chosen);
  result.terms_eliminated.insert(result.terms_eliminated.end(), columns.eliminated.begin(), columns.eliminated.end());
  if (columns.usable.empty()) {
    result.warnings.push_back(std::string("joint terms '") + to_string(chosen) + "': none is identifiable from these poses");
  }
  return columns.usable;
}

void drop_term_column(ArmProblem& problem, ArmSolution& x, std::size_t i) {
  if (!problem.prior.empty()) problem.prior.erase(problem.prior.begin() + static_cast<long>(problem.kept.size() + i));
  if (problem.prior_groups.size() > problem.kept.size() + i) {
    problem.prior_groups.erase(problem.prior_groups.begin() + static_cast<long>(problem.kept.size() + i));
  }
  problem.columns.erase(problem.columns.begin() + static_cast<long>(i));
  Eigen::VectorXd terms(x.terms.size() - 1);
  terms << x.terms.head(i), x.terms.tail(x.terms.size() - 1 - i);
  x.terms = terms;
}

void eliminate_undetermined_terms(const Robot& robot, ArmProblem& problem, ArmSolution& x, int max_iterations,
                                  CalibrationResult& result) {
  const int n = robot.model().dof();
  while (!problem.columns.empty()) {
    const int at = static_cast<int>(problem.kept.size()) + problem.frame_size() * static_cast<int>(x.frames.size());
    std::size_t worst = 0;
    double lowest = INFINITY;
    for (std::size_t i = 0; i < problem.columns.size(); ++i) {
      if (problem.columns[i] >= 3 * n) continue;  // a level's offset stays whatever its size
      const double sd = std::sqrt(x.covariance(at + i, at + i));
      const double t = std::isfinite(sd) && sd > 0 ? std::abs(x.terms[i]) / sd : std::isfinite(sd) ? INFINITY : 0;
      if (t < lowest) lowest = t, worst = i;
    }
    if (lowest >= kTermSignificance) return;
    char why[120];
    std::snprintf(why, sizeof why, "fewer than %.0f standard deviations from 0: the data do not determine it", kTermSignificance);
    result.terms_eliminated.push_back({term_column_name(problem.columns[worst], n), "undetermined", why, x.terms[worst],
                                       std::sqrt(x.covariance(at + worst, at + worst))});
    drop_term_column(problem, x, worst);
    x = solve_arm(robot, problem, x, max_iterations, true);
  }
}

ArmSolution solve_with_terms(const Robot& robot, ArmProblem& problem, const ArmSolution& start, const CalibrationOptions& options,
                             CalibrationResult& result, bool test_terms) {
  // The level's offset columns (3n + i, already in the problem) stay, after the terms chosen, at their start values.
  ArmSolution from = start;
  std::vector<int> columns = choose_term_columns(robot, problem, start, options, result);
  const int n = robot.model().dof(), terms = static_cast<int>(columns.size());
  std::vector<double> values(terms, 0.0);
  for (std::size_t i = 0; i < problem.columns.size(); ++i) {
    if (problem.columns[i] < 3 * n) continue;
    columns.push_back(problem.columns[i]);
    values.push_back(i < static_cast<std::size_t>(start.terms.size()) ? start.terms[i] : 0.0);
  }
  problem.columns = columns;
  from.terms.resize(0);
  if (columns.size() > static_cast<std::size_t>(terms))
    from.terms = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  ArmSolution x = solve_arm(robot, problem, from, options.max_iterations, true);
  if (test_terms) eliminate_undetermined_terms(robot, problem, x, options.max_iterations, result);
  return x;
}

std::vector<double> store_solution(const Robot& robot, const ArmProblem& problem, const ArmSolution& x, CalibrationResult& result) {
  const int n = robot.model().dof(), p = static_cast<int>(problem.kept.size());
  const int terms_at = p + problem.frame_size() * static_cast<int>(x.frames.size());
  note_termination(x.termination, x.message, result);
  result.iterations += x.iterations;
  result.errors = expand_kept(x.geometric.data(), problem.kept, n);
  result.covariance = x.covariance.topLeftCorner(p, p);
  result.stddev = Eigen::VectorXd::Zero(result.errors.size());
  for (int i = 0; i < p; ++i) result.stddev[problem.kept[i]] = std::sqrt(result.covariance(i, i));
  result.sigma = x.sigma;
  result.fit_dof = x.fit_dof;
  Eigen::VectorXd sd(problem.columns.size());
  for (std::size_t i = 0; i < problem.columns.size(); ++i) sd[i] = std::sqrt(x.covariance(terms_at + i, terms_at + i));
  result.joint_terms = terms_of(problem, x.terms, n);
  result.joint_terms_stddev = terms_of(problem, sd, n);
  std::vector<double> series_rms;
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t s = 0; s < problem.series.size(); ++s) {
    const Measurements& m = problem.series[s];
    const Measurements world = problem.frame_size() > 0 ? to_world(m, frame_isometry(x.frames[s])) : m;
    series_rms.push_back(position_errors(robot, result.errors, world, result.joint_terms).rms);
    sum += series_rms.back() * series_rms.back() * m.size();
    count += m.size();
  }
  result.rms_after = std::sqrt(sum / std::max<std::size_t>(count, 1));
  return series_rms;
}

}  // namespace calibration_detail

void calibration_detail::add_joint_terms(const Robot& robot, const Measurements& m, const CalibrationOptions& options,
                                         CalibrationResult& result) {
  const std::vector<Measurements> series = {m};
  ArmProblem problem{series, result.identifiability.kept, {}, false, false, {}};
  ArmSolution start;
  start.geometric.resize(problem.kept.size());
  for (std::size_t i = 0; i < problem.kept.size(); ++i) start.geometric[i] = result.errors[problem.kept[i]];
  const ArmSolution x = solve_with_terms(robot, problem, start, options, result, true);
  if (problem.columns.empty()) return;  // the geometric solution stands
  store_solution(robot, problem, x, result);
}

}  // namespace kinegen
