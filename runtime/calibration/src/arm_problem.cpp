#include "arm_problem.hpp"

#include <algorithm>
#include <cmath>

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
  for (std::size_t c = 0; c < columns.size(); ++c) S.col(c) = B.col(columns[c]);
  return S;
}

ArmCost::ArmCost(const Robot& robot, const Measurements& m, std::size_t k, const std::vector<int>& kept, bool free_frame,
                 Eigen::MatrixXd basis)
    : robot_(robot), m_(m), k_(k), kept_(kept), free_frame_(free_frame), basis_(std::move(basis)) {
  set_num_residuals(m.kind == Measurement::Position ? 3 : 6);
  mutable_parameter_block_sizes()->push_back(static_cast<int>(kept.size()));
  if (free_frame_) mutable_parameter_block_sizes()->push_back(6);
  if (basis_.cols() > 0) mutable_parameter_block_sizes()->push_back(static_cast<int>(basis_.cols()));
}

Eigen::VectorXd ArmCost::at(const Eigen::VectorXd& q, const Eigen::VectorXd& eps, const FrameParameters& s) const {
  const Eigen::Isometry3d S = free_frame_ ? frame_isometry(s) : Eigen::Isometry3d::Identity();
  return residual(robot_.fk_errors(q, eps), m_, k_, robot_.model().reach(), S).cwiseProduct(
      row_weights(m_, k_, robot_.model().reach()));
}

bool ArmCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::VectorXd eps = expand_kept(parameters[0], kept_, robot_.model().dof());
  const FrameParameters s = free_frame_ ? FrameParameters(Eigen::Map<const FrameParameters>(parameters[1])) : FrameParameters::Zero();
  const int terms_block = free_frame_ ? 2 : 1;
  Eigen::VectorXd q = m_.q[k_];
  if (basis_.cols() > 0) q += basis_ * Eigen::Map<const Eigen::VectorXd>(parameters[terms_block], basis_.cols());
  const double reach = robot_.model().reach();
  const Eigen::Isometry3d T = robot_.fk_errors(q, eps);
  const Eigen::VectorXd w = row_weights(m_, k_, reach);
  const Eigen::VectorXd r = residual(T, m_, k_, reach, free_frame_ ? frame_isometry(s) : Eigen::Isometry3d::Identity()).cwiseProduct(w);
  if (!r.allFinite()) return false;  // Ceres shrinks the step instead of accepting garbage
  Eigen::Map<Eigen::VectorXd>(residuals, r.size()) = r;
  if (!jacobians) return true;
  if (jacobians[0]) {
    const Eigen::MatrixXd J = w.asDiagonal() * residual_jacobian(robot_, m_.kind, q, eps, kept_);
    if (!J.allFinite()) return false;
    Eigen::Map<RowMajor>(jacobians[0], r.size(), kept_.size()) = J;
  }
  if (free_frame_ && jacobians[1]) {
    RowMajor J(r.size(), 6);
    for (int i = 0; i < 6; ++i) {
      const double h = i < 3 ? 1e-6 : 1e-6 * robot_.model().reach();
      FrameParameters plus = s, minus = s;
      plus[i] += h;
      minus[i] -= h;
      J.col(i) = (residual(T, m_, k_, reach, frame_isometry(plus)) - residual(T, m_, k_, reach, frame_isometry(minus)))
                     .cwiseProduct(w) / (2 * h);
    }
    Eigen::Map<RowMajor>(jacobians[1], r.size(), 6) = J;
  }
  if (basis_.cols() > 0 && jacobians[terms_block]) {
    Eigen::MatrixXd dq(r.size(), q.size());
    for (int i = 0; i < q.size(); ++i) {
      Eigen::VectorXd plus = q, minus = q;
      plus[i] += 1e-7;
      minus[i] -= 1e-7;
      dq.col(i) = (at(plus, eps, s) - at(minus, eps, s)) / 2e-7;
    }
    Eigen::Map<RowMajor>(jacobians[terms_block], r.size(), basis_.cols()) = dq * basis_;
  }
  return true;
}

namespace {

// The stacked weighted residuals and Jacobian (columns [geometric; frames; terms]) at the solution.
void add_statistics(const std::vector<ArmCost*>& costs, const std::vector<std::size_t>& series_of, int per,
                    ArmSolution& x) {
  const int g = static_cast<int>(x.geometric.size()), f = 6 * static_cast<int>(x.frames.size());
  const int t = static_cast<int>(x.terms.size()), p = g + f + t;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(per * costs.size(), p);
  Eigen::VectorXd r(per * costs.size());
  for (std::size_t k = 0; k < costs.size(); ++k) {
    RowMajor Jg(per, g), Jf(per, 6), Jt(per, t);
    std::vector<const double*> parameters = {x.geometric.data()};
    std::vector<double*> jac = {Jg.data()};
    if (f > 0) parameters.push_back(x.frames[series_of[k]].data()), jac.push_back(Jf.data());
    if (t > 0) parameters.push_back(x.terms.data()), jac.push_back(Jt.data());
    Eigen::VectorXd rk(per);
    costs[k]->Evaluate(parameters.data(), rk.data(), jac.data());
    r.segment(per * k, per) = rk;
    J.block(per * k, 0, per, g) = Jg;
    if (f > 0) J.block(per * k, g + 6 * series_of[k], per, 6) = Jf;
    if (t > 0) J.block(per * k, g + f, per, t) = Jt;
  }
  x.sigma = std::sqrt(r.squaredNorm() / std::max(1, static_cast<int>(r.size()) - p));
  x.covariance = x.sigma * x.sigma * (J.transpose() * J).inverse();
}

}  // namespace

ArmSolution solve_arm(const Robot& robot, const ArmProblem& problem, ArmSolution x, int max_iterations, bool statistics) {
  if (x.geometric.size() == 0) x.geometric = Eigen::VectorXd::Zero(problem.kept.size());
  if (x.terms.size() == 0) x.terms = Eigen::VectorXd::Zero(problem.columns.size());
  if (!problem.free_frames) x.frames.clear();
  ceres::Problem p;
  std::vector<ArmCost*> costs;
  std::vector<std::size_t> series_of;
  for (std::size_t s = 0; s < problem.series.size(); ++s) {
    const Measurements& m = problem.series[s];
    for (std::size_t k = 0; k < m.size(); ++k) {
      Eigen::MatrixXd basis = problem.columns.empty() ? Eigen::MatrixXd(m.q[k].size(), 0)
                                                      : selected_basis(robot.model(), m.q[k], problem.columns);
      costs.push_back(new ArmCost(robot, m, k, problem.kept, problem.free_frames, std::move(basis)));
      series_of.push_back(s);
      std::vector<double*> blocks = {x.geometric.data()};
      if (problem.free_frames) blocks.push_back(x.frames[s].data());
      if (!problem.columns.empty()) blocks.push_back(x.terms.data());
      p.AddResidualBlock(costs.back(), nullptr, blocks);
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.function_tolerance = so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-15;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &p, &summary);
  x.iterations = static_cast<int>(summary.iterations.size());
  x.converged = summary.termination_type == ceres::CONVERGENCE;
  if (!x.converged) x.message = std::string(ceres::TerminationTypeToString(summary.termination_type)) + ": " + summary.message;
  const int per = problem.series.empty() || problem.series[0].kind == Measurement::Position ? 3 : 6;
  if (statistics) add_statistics(costs, series_of, per, x);
  return x;
}

}  // namespace kinegen::calibration_detail
