#include "relevance.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace kinegen::calibration_detail {

namespace {

// x's parameters in the order of its information matrix: [geometric; frames; terms].
Eigen::VectorXd stacked(const ArmProblem& problem, const ArmSolution& x) {
  const int g = static_cast<int>(x.geometric.size()), fs = problem.frame_size();
  Eigen::VectorXd v(g + fs * static_cast<int>(x.frames.size()) + x.terms.size());
  v.head(g) = x.geometric;
  for (std::size_t s = 0; s < x.frames.size(); ++s) v.segment(g + fs * s, fs) = x.frames[s].tail(fs);
  v.tail(x.terms.size()) = x.terms;
  return v;
}

// One linearization: the data's precision H (information over the noise
// variance) and least-squares point t0. MacKay's updates of the prior
// precisions `alpha` (entries at `at`; the others 0, a flat prior) until they
// settle: alpha_i = gamma_i / theta_i^2, gamma_i = 1 - alpha_i Sigma_ii, with
// theta the posterior mean and Sigma = (H + diag alpha)^-1; at most `held`.
// Returns the gammas.
std::vector<double> update_precisions(const Eigen::MatrixXd& H, const Eigen::VectorXd& t0, const std::vector<int>& at,
                                      double held, Eigen::VectorXd& alpha) {
  std::vector<double> gamma(at.size(), 1.0);
  for (int iteration = 0; iteration < 500; ++iteration) {
    const Eigen::MatrixXd A = H + Eigen::MatrixXd(alpha.asDiagonal());
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
    const Eigen::MatrixXd sigma = ldlt.solve(Eigen::MatrixXd::Identity(A.rows(), A.cols()));
    const Eigen::VectorXd theta = t0 - ldlt.solve(alpha.cwiseProduct(t0));
    double change = 0;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const int k = at[i];
      gamma[i] = std::clamp(1 - alpha[k] * sigma(k, k), 0.0, 1.0);
      const double next = std::clamp(std::max(gamma[i], 1e-12) / (theta[k] * theta[k] + 1e-300), 1e-12, held);
      change = std::max(change, std::abs(std::log(next / alpha[k])));
      alpha[k] = next;
    }
    if (change < 1e-6) break;
  }
  return gamma;
}

}  // namespace

Relevance solve_with_relevance_prior(const Robot& robot, ArmProblem& problem, ArmSolution& x, int max_iterations) {
  problem.prior.clear();
  arm_statistics(robot, problem, x);
  // The least-squares noise level: the data's precision is information / sigma^2,
  // and a prior precision alpha is the residual weight sigma sqrt(alpha).
  const double sigma = std::max(x.sigma, 1e-150);
  const std::vector<int> at = prior_positions(problem, x);
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(x.information.rows());
  for (int k : at) alpha[k] = 1e-6;  // weak: no parameter of the arm is held at first
  const double held = 1e8 / (sigma * sigma);  // a residual weight of 1e4: held at nominal
  Relevance out;
  for (int round = 0; round < 3; ++round) {
    // Linearized at x (the posterior mode of the previous prior): the data's
    // information, and the least-squares point of the quadratic model there
    // (at the mode the data's gradient balances the prior's, w^2 theta).
    Eigen::MatrixXd H = x.information;
    Eigen::VectorXd w2 = Eigen::VectorXd::Zero(H.rows());
    for (std::size_t i = 0; i < problem.prior.size(); ++i) w2[at[i]] = problem.prior[i] * problem.prior[i];
    H -= Eigen::MatrixXd(w2.asDiagonal());
    const Eigen::VectorXd mode = stacked(problem, x);
    const Eigen::VectorXd t0 = mode + H.ldlt().solve(w2.cwiseProduct(mode));
    out.determined = update_precisions(H / (sigma * sigma), t0, at, held, alpha);
    problem.prior.assign(at.size(), 0);
    for (std::size_t i = 0; i < at.size(); ++i) problem.prior[i] = sigma * std::sqrt(alpha[at[i]]);
    x = solve_arm(robot, problem, x, max_iterations, true);
  }
  out.effective = 0;
  for (double g : out.determined) out.effective += g;
  return out;
}

}  // namespace kinegen::calibration_detail
