#include "arm_problem.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "residuals.hpp"

namespace kinegen::calibration_detail {

namespace {
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}  // namespace

FrameParameters frame_parameters(const Eigen::Isometry3d& S) {
  FrameParameters s;
  s << so3::log(S.linear()), S.translation();
  return s;
}

Eigen::Isometry3d frame_isometry(const FrameParameters& s) {
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  S.linear() = so3::exp(s.head<3>());
  S.translation() = s.tail<3>();
  return S;
}

Eigen::MatrixXd selected_basis(const ChainModel& model, const Eigen::VectorXd& q, const std::vector<int>& columns) {
  const Eigen::MatrixXd B = joint_term_basis(model, q);
  Eigen::MatrixXd S(B.rows(), columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] < B.cols()) {
      S.col(c) = B.col(columns[c]);
    } else {
      S.col(c) = Eigen::VectorXd::Unit(B.rows(), columns[c] - B.cols());
    }
  }
  return S;
}

ArmCost::ArmCost(const Robot& robot, const Measurements& m, std::size_t k, const std::vector<int>& kept, int frame_size,
                 Eigen::MatrixXd basis)
    : robot_(robot), m_(m), k_(k), kept_(kept), frame_size_(frame_size), basis_(std::move(basis)) {
  set_num_residuals(m.kind == Measurement::Position ? 3 : 6);
  mutable_parameter_block_sizes()->push_back(static_cast<int>(kept.size()));
  if (frame_size_ > 0) mutable_parameter_block_sizes()->push_back(frame_size_);
  if (basis_.cols() > 0) mutable_parameter_block_sizes()->push_back(static_cast<int>(basis_.cols()));
  const JointTerms* own = robot.applied_terms();
  if (basis_.cols() > 0 && own && !own->empty()) own_ = effective_joints(robot.model(), *own, m.q[k]) - m.q[k];
}

// q + basis c, the robot's own terms' deflection at q added: the joints at
// which the robot, applying its own terms, moves so (joints_with_terms).
Eigen::VectorXd ArmCost::joints(const double* terms) const {
  Eigen::VectorXd q = m_.q[k_];
  if (basis_.cols() == 0) return q;
  q += basis_ * Eigen::Map<const Eigen::VectorXd>(terms, basis_.cols());
  if (own_.size() == 0) return q;
  return commanded_joints(robot_.model(), *robot_.applied_terms(), q + own_).value_or(q);
}

Eigen::Isometry3d ArmCost::frame(const FrameParameters& s) const {
  if (frame_size_ == 6) return frame_isometry(s);
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  if (frame_size_ == 3) S.translation() = s.tail<3>();
  return S;
}

bool ArmCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::VectorXd eps = expand_kept(parameters[0], kept_, robot_.model().dof());
  FrameParameters s = FrameParameters::Zero();
  const int unused = 6 - frame_size_;  // a fixed point is the frame's translation: its last three parameters
  if (frame_size_ > 0) s.tail(frame_size_) = Eigen::Map<const Eigen::VectorXd>(parameters[1], frame_size_);
  const int terms_block = frame_size_ > 0 ? 2 : 1;
  const Eigen::VectorXd q = joints(basis_.cols() > 0 ? parameters[terms_block] : nullptr);
  const double reach = robot_.model().reach();
  const Eigen::Isometry3d T = robot_.fk_errors(q, eps);
  const Eigen::VectorXd w = row_weights(m_, k_, reach);
  const Eigen::VectorXd r = residual(T, m_, k_, reach, frame(s)).cwiseProduct(w);
  if (!r.allFinite()) return false;  // Ceres shrinks the step instead of accepting garbage
  Eigen::Map<Eigen::VectorXd>(residuals, r.size()) = r;
  if (!jacobians) return true;
  if (jacobians[0]) {
    const Eigen::MatrixXd J = w.asDiagonal() * residual_jacobian(robot_, m_.kind, q, eps, kept_);
    if (!J.allFinite()) return false;
    Eigen::Map<RowMajor>(jacobians[0], r.size(), kept_.size()) = J;
  }
  if (frame_size_ > 0 && jacobians[1]) {
    RowMajor J(r.size(), frame_size_);
    for (int i = unused; i < 6; ++i) {
      const double h = i < 3 ? 1e-6 : 1e-6 * robot_.model().reach();
      FrameParameters plus = s, minus = s;
      plus[i] += h;
      minus[i] -= h;
      J.col(i - unused) =
          (residual(T, m_, k_, reach, frame(plus)) - residual(T, m_, k_, reach, frame(minus))).cwiseProduct(w) / (2 * h);
    }
    Eigen::Map<RowMajor>(jacobians[1], r.size(), frame_size_) = J;
  }
  if (basis_.cols() > 0 && jacobians[terms_block]) {
    // The arm's Jacobian with its errors, rotation rows at the arm's scale as in residual_jacobian.
    Eigen::MatrixXd dq = jacobian_at(robot_, q, eps).topRows(r.size());
    if (r.size() == 6) dq.bottomRows(3) *= reach;
    Eigen::Map<RowMajor>(jacobians[terms_block], r.size(), basis_.cols()) = w.asDiagonal() * dq * basis_;
  }
  return true;
}

namespace {

// weight (|a - b| - value) for two fixed points (the translations of their frames).
struct DistanceResidual {
  double value, weight;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    r[0] = T(weight) * (ceres::sqrt(dx * dx + dy * dy + dz * dz) - T(value));
    return true;
  }
};

// A known distance is a precise (machined) constraint: it weighs as much as
// every contact at its two points together (sqrt of their row count), so it
// holds to about the contacts' play over the square root of their number.
ceres::CostFunction* distance_cost(const ArmProblem& problem, const PointDistance& d) {
  double rows = 0;
  for (std::size_t s = 0; s < problem.series.size(); ++s) {
    if (problem.frame_of(s) == d.a || problem.frame_of(s) == d.b) rows += static_cast<double>(problem.series[s].size());
  }
  return new ceres::AutoDiffCostFunction<DistanceResidual, 1, 3, 3>(new DistanceResidual{d.value, std::sqrt(rows)});
}

// The block of frame f (its translation for a fixed point).
double* frame_block(const ArmProblem& problem, ArmSolution& x, std::size_t f) {
  return x.frames[f].data() + (6 - problem.frame_size());
}

// w (.) x for one parameter block: a zero-mean Gaussian prior with precisions w^2.
class PriorCost final : public ceres::CostFunction {
 public:
  explicit PriorCost(Eigen::VectorXd w) : w_(std::move(w)) {
    set_num_residuals(static_cast<int>(w_.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(w_.size()));
  }
  bool Evaluate(double const* const* x, double* r, double** jacobians) const override {
    Eigen::Map<Eigen::VectorXd>(r, w_.size()) = w_.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x[0], w_.size()));
    if (jacobians && jacobians[0]) Eigen::Map<RowMajor>(jacobians[0], w_.size(), w_.size()) = w_.asDiagonal();
    return true;
  }

 private:
  Eigen::VectorXd w_;
};

// The prior's weights on the kept parameters (block 0) or the columns' coefficients (block 1).
Eigen::VectorXd prior_weights(const ArmProblem& problem, int block) {
  const int g = static_cast<int>(problem.kept.size()), t = static_cast<int>(problem.columns.size());
  if (problem.prior.empty()) return {};
  const Eigen::Map<const Eigen::VectorXd> w(problem.prior.data(), g + t);
  return block == 0 ? Eigen::VectorXd(w.head(g)) : Eigen::VectorXd(w.tail(t));
}

ceres::LossFunction* loss_function(const ArmProblem& problem) {
  switch (problem.loss) {
    case RobustLoss::None: return nullptr;
    case RobustLoss::Huber: return new ceres::HuberLoss(problem.loss_scale);
    case RobustLoss::Cauchy: return new ceres::CauchyLoss(problem.loss_scale);
  }
  return nullptr;
}

// One cost per measurement row, and the series of each.
std::vector<std::unique_ptr<ArmCost>> arm_costs(const Robot& robot, const ArmProblem& problem, std::vector<std::size_t>& series_of) {
  std::vector<std::unique_ptr<ArmCost>> costs;
  for (std::size_t s = 0; s < problem.series.size(); ++s) {
    const Measurements& m = problem.series[s];
    const Robot& chain = problem.chains.empty() ? robot : *problem.chains[s].robot;
    const std::vector<int>& kept = problem.chains.empty() ? problem.kept : problem.chains[s].kept;
    for (std::size_t k = 0; k < m.size(); ++k) {
      Eigen::MatrixXd basis =
          problem.columns.empty() ? Eigen::MatrixXd(m.q[k].size(), 0) : selected_basis(chain.model(), m.q[k], problem.columns);
      costs.push_back(std::make_unique<ArmCost>(chain, m, k, kept, problem.frame_size(), std::move(basis)));
      series_of.push_back(s);
    }
  }
  return costs;
}

}  // namespace

double robust_sigma(const Eigen::VectorXd& r) {
  std::vector<double> magnitudes(r.data(), r.data() + r.size());
  for (double& v : magnitudes) v = std::abs(v);
  if (magnitudes.empty()) return 0;
  std::nth_element(magnitudes.begin(), magnitudes.begin() + magnitudes.size() / 2, magnitudes.end());
  return 1.4826 * magnitudes[magnitudes.size() / 2];
}

void note_termination(Termination termination, const std::string& message, CalibrationResult& result, const std::string& solve) {
  if (termination == Termination::Converged) return;
  if (termination == Termination::Failure) throw CalibrationFailure(solve + " failed (" + message + "): no calibration");
  result.termination = termination;
  result.termination_message = message;
  result.warnings.push_back(solve + " did not converge (" + message + "); the result may not be the least-squares optimum");
}

namespace {

// ArmSolution::fit_dof of the pose rows' weighted Jacobian J (6 rows each:
// position, rotation), with `inverse` the inverse of the information (the
// prior's rows in it) and the held columns out of the fit.
Eigen::Vector2d pose_fit_dof(Eigen::MatrixXd J, const Eigen::MatrixXd& inverse, const std::vector<int>& held) {
  for (int h : held) J.col(h).setZero();
  const Eigen::VectorXd leverage = (J * inverse).cwiseProduct(J).rowwise().sum();
  Eigen::Vector2d dof = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < leverage.size(); ++i) dof[i % 6 < 3 ? 0 : 1] += leverage[i];
  return dof;
}

}  // namespace

// The stacked weighted residuals and Jacobian (columns [geometric; frames; terms]) at the solution.
void arm_statistics(const Robot& robot, const ArmProblem& problem, ArmSolution& x) {
  if (x.terms.size() == 0) x.terms = Eigen::VectorXd::Zero(problem.columns.size());
  std::vector<std::size_t> series_of;
  const std::vector<std::unique_ptr<ArmCost>> costs = arm_costs(robot, problem, series_of);
  const int per = problem.series.empty() || problem.series[0].kind == Measurement::Position ? 3 : 6;
  const int fs = problem.frame_size(), g = static_cast<int>(x.geometric.size());
  const int f = fs * static_cast<int>(x.frames.size()), t = static_cast<int>(x.terms.size()), p = g + f + t;
  const int rows = per * static_cast<int>(costs.size()), d = static_cast<int>(problem.distances.size());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows + d, p);
  Eigen::VectorXd r(rows + d);
  for (std::size_t k = 0; k < costs.size(); ++k) {
    RowMajor Jg(per, g), Jf(per, fs), Jt(per, t);
    std::vector<const double*> parameters = {x.geometric.data()};
    std::vector<double*> jac = {Jg.data()};
    if (f > 0) parameters.push_back(frame_block(problem, x, problem.frame_of(series_of[k]))), jac.push_back(Jf.data());
    if (t > 0) parameters.push_back(x.terms.data()), jac.push_back(Jt.data());
    Eigen::VectorXd rk(per);
    costs[k]->Evaluate(parameters.data(), rk.data(), jac.data());
    r.segment(per * k, per) = rk;
    J.block(per * k, 0, per, g) = Jg;
    if (f > 0) J.block(per * k, g + fs * problem.frame_of(series_of[k]), per, fs) = Jf;
    if (t > 0) J.block(per * k, g + f, per, t) = Jt;
  }
  for (int i = 0; i < d; ++i) {
    const PointDistance& pd = problem.distances[i];
    std::unique_ptr<ceres::CostFunction> cost(distance_cost(problem, pd));
    double ja[3], jb[3];
    const double* parameters[] = {frame_block(problem, x, pd.a), frame_block(problem, x, pd.b)};
    double* jac[] = {ja, jb};
    cost->Evaluate(parameters, &r[rows + i], jac);
    for (int c = 0; c < 3; ++c) J(rows + i, g + fs * pd.a + c) += ja[c], J(rows + i, g + fs * pd.b + c) += jb[c];
  }
  const int free = p - static_cast<int>(problem.held.size());
  x.sigma = problem.loss == RobustLoss::None ? std::sqrt(r.squaredNorm() / std::max(1, static_cast<int>(r.size()) - free))
                                             : robust_sigma(r);
  x.information = J.transpose() * J;
  if (!problem.prior.empty()) {  // the prior's rows: w^2 on the diagonal
    const std::vector<int> at = prior_positions(problem, x);
    for (std::size_t i = 0; i < at.size(); ++i) x.information(at[i], at[i]) += problem.prior[i] * problem.prior[i];
  }
  for (int h : problem.held) x.information.row(h).setZero(), x.information.col(h).setZero(), x.information(h, h) = 1;
  const Eigen::MatrixXd inverse = x.information.inverse();
  x.covariance = x.sigma * x.sigma * inverse;
  for (int h : problem.held) x.covariance.row(h).setZero(), x.covariance.col(h).setZero(), x.information(h, h) = 0;
  x.fit_dof = per == 6 ? pose_fit_dof(J.topRows(rows), inverse, problem.held) : Eigen::Vector2d::Zero();
}

std::vector<int> prior_positions(const ArmProblem& problem, const ArmSolution& x) {
  const int g = static_cast<int>(problem.kept.size()), t = static_cast<int>(problem.columns.size());
  const int after_frames = g + problem.frame_size() * static_cast<int>(x.frames.size());
  std::vector<int> at;
  for (int i = 0; i < g; ++i) at.push_back(i);
  for (int i = 0; i < t; ++i) at.push_back(after_frames + i);
  return at;
}

namespace {

Termination termination_of(ceres::TerminationType t) {
  switch (t) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS: return Termination::Converged;
    case ceres::NO_CONVERGENCE: return Termination::IterationLimit;
    default: return Termination::Failure;
  }
}

}  // namespace

SolveOutcome run_levenberg_marquardt(ceres::Problem& problem, int max_iterations, const std::vector<double*>& eliminate) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  if (!eliminate.empty()) {
    so.linear_solver_type = ceres::DENSE_SCHUR;
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    std::vector<double*> blocks;
    problem.GetParameterBlocks(&blocks);
    for (double* b : blocks) ordering->AddElementToGroup(b, 1);
    for (double* b : eliminate) ordering->AddElementToGroup(b, 0);
    so.linear_solver_ordering = ordering;
  }
  so.max_num_iterations = max_iterations;
  so.function_tolerance = so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-15;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  SolveOutcome out;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.termination = termination_of(summary.termination_type);
  if (out.termination != Termination::Converged)
    out.message = std::string(ceres::TerminationTypeToString(summary.termination_type)) + ": " + summary.message;
  // A solve that ends worse than it started, or not finite, is a failure whatever Ceres says.
  if (!std::isfinite(summary.final_cost) || summary.final_cost > summary.initial_cost) {
    out.termination = Termination::Failure;
    out.message = "its cost went from " + number_text(summary.initial_cost) + " to " + number_text(summary.final_cost);
  }
  return out;
}

void CentralDifferenceCost::declare(int residuals, const std::vector<int>& sizes) {
  set_num_residuals(residuals);
  blocks_ = sizes.size();
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    if (sizes[b] > 0) present_.push_back(b), mutable_parameter_block_sizes()->push_back(sizes[b]);
  }
}

bool CentralDifferenceCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  std::vector<Eigen::VectorXd> x(blocks_);
  for (std::size_t i = 0; i < present_.size(); ++i) {
    x[present_[i]] = Eigen::Map<const Eigen::VectorXd>(parameters[i], parameter_block_sizes()[i]);
  }
  const Eigen::VectorXd r = at(x);
  if (!r.allFinite()) return false;  // Ceres shrinks the step instead of accepting garbage
  Eigen::Map<Eigen::VectorXd>(residuals, r.size()) = r;
  if (!jacobians) return true;
  for (std::size_t slot = 0; slot < present_.size(); ++slot) {
    const std::size_t b = present_[slot];
    if (!jacobians[slot]) continue;
    RowMajor J(r.size(), x[b].size());
    for (int i = 0; i < x[b].size(); ++i) {
      const double h = step(b, i);
      std::vector<Eigen::VectorXd> plus = x, minus = x;
      plus[b][i] += h;
      minus[b][i] -= h;
      J.col(i) = (at(plus) - at(minus)) / (2 * h);
    }
    if (!J.allFinite()) return false;
    Eigen::Map<RowMajor>(jacobians[slot], r.size(), x[b].size()) = J;
  }
  return true;
}

ArmSolution solve_arm(const Robot& robot, const ArmProblem& problem, ArmSolution x, int max_iterations, bool statistics) {
  if (x.geometric.size() == 0) x.geometric = Eigen::VectorXd::Zero(problem.kept.size());
  if (x.terms.size() == 0) x.terms = Eigen::VectorXd::Zero(problem.columns.size());
  if (problem.frame_size() == 0) x.frames.clear();
  ceres::Problem p;
  std::vector<std::size_t> series_of;
  std::vector<std::unique_ptr<ArmCost>> costs = arm_costs(robot, problem, series_of);
  for (std::size_t k = 0; k < costs.size(); ++k) {
    std::vector<double*> blocks = {x.geometric.data()};
    if (problem.frame_size() > 0) blocks.push_back(frame_block(problem, x, problem.frame_of(series_of[k])));
    if (!problem.columns.empty()) blocks.push_back(x.terms.data());
    p.AddResidualBlock(costs[k].release(), loss_function(problem), blocks);  // the problem owns both
  }
  for (const PointDistance& d : problem.distances) {
    p.AddResidualBlock(distance_cost(problem, d), nullptr, frame_block(problem, x, d.a), frame_block(problem, x, d.b));
  }
  if (!problem.prior.empty()) {
    if (x.geometric.size() > 0) p.AddResidualBlock(new PriorCost(prior_weights(problem, 0)), nullptr, x.geometric.data());
    if (x.terms.size() > 0) p.AddResidualBlock(new PriorCost(prior_weights(problem, 1)), nullptr, x.terms.data());
  }
  if (!problem.held.empty()) {
    for (int h : problem.held) x.geometric[h] = 0;
    if (problem.held.size() == problem.kept.size()) {
      p.SetParameterBlockConstant(x.geometric.data());
    } else {
      p.SetManifold(x.geometric.data(), new ceres::SubsetManifold(static_cast<int>(problem.kept.size()), problem.held));
    }
  }
  const SolveOutcome outcome = run_levenberg_marquardt(p, max_iterations);
  x.iterations = outcome.iterations;
  x.termination = outcome.termination;
  x.message = outcome.message;
  if (statistics) arm_statistics(robot, problem, x);
  return x;
}

Eigen::VectorXd arm_residuals(const Robot& robot, const ArmProblem& problem, ArmSolution x) {
  if (x.terms.size() == 0) x.terms = Eigen::VectorXd::Zero(problem.columns.size());
  std::vector<std::size_t> series_of;
  const std::vector<std::unique_ptr<ArmCost>> costs = arm_costs(robot, problem, series_of);
  const int per = problem.series.empty() || problem.series[0].kind == Measurement::Position ? 3 : 6;
  Eigen::VectorXd r(per * costs.size());
  for (std::size_t k = 0; k < costs.size(); ++k) {
    std::vector<const double*> parameters = {x.geometric.data()};
    if (problem.frame_size() > 0) parameters.push_back(frame_block(problem, x, problem.frame_of(series_of[k])));
    if (!problem.columns.empty()) parameters.push_back(x.terms.data());
    costs[k]->Evaluate(parameters.data(), r.data() + per * k, nullptr);
  }
  return r;
}

ArmSolution solve_robustly(const Robot& robot, ArmProblem& problem, const ArmSolution& start,
                           const std::function<ArmSolution(const ArmSolution&)>& solve) {
  const RobustLoss loss = problem.loss;
  problem.loss = RobustLoss::None;
  ArmSolution x = solve(start);
  for (int round = 0; loss != RobustLoss::None && round < 3; ++round) {
    problem.loss = loss;
    problem.loss_scale = 2.0 * robust_sigma(arm_residuals(robot, problem, x));
    x = solve(x);
  }
  problem.loss = loss;
  return x;
}

// The poses must give enough equations and excite every identifiable parameter.
void check_excitation(const ChainModel& model, const Measurements& m, const IdentifiabilityReport& report) {
  const std::vector<int>& kept = report.kept;
  const int p = static_cast<int>(kept.size());
  const int rows = m.kind == Measurement::Position ? 3 : 6;
  if (static_cast<int>(m.size()) * rows < p) {
    throw std::invalid_argument(std::to_string(m.size()) + " " + to_string(m.kind) + " measurements give " +
                                std::to_string(m.size() * rows) + " equations, fewer than the " + std::to_string(p) +
                                " identifiable parameters");
  }
  const Eigen::MatrixXd A = scaled_identification_matrix(model, report, m.q);
  const linalg::PivotedQr qr(A, 1e-9);
  if (qr.rank() < p) {
    std::string names;
    const std::vector<int> order = qr.column_order();
    for (int i = qr.rank(); i < p; ++i) names += (names.empty() ? "" : ", ") + error_parameter_name(kept[order[i]]);
    throw std::invalid_argument("these poses leave " + std::to_string(p - qr.rank()) +
                                " parameter(s) unidentifiable (repeated or degenerate poses): " + names +
                                "; use more varied poses (kinegen plan-poses)");
  }
}

}  // namespace kinegen::calibration_detail
