#include "relevance.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kinegen/kinematics/joint_terms.hpp"
#include "term_selection.hpp"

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
// variance) and b = H t0, t0 the least-squares point of the quadratic model.
// MacKay's updates of the prior precisions `alpha` (entries at `at`; the
// others 0, a flat prior) until they settle: for each group G of entries that
// share one precision, alpha_G = sum gamma_i / sum theta_i^2 over G,
// gamma_i = 1 - alpha_i Sigma_ii, with theta = Sigma b the posterior mean and
// Sigma = (H + diag alpha)^-1; alpha_G kept within the group members' bounds
// (low_i, high_i). Returns the gammas.
std::vector<double> update_precisions(const Eigen::MatrixXd& H, const Eigen::VectorXd& b, const std::vector<int>& at,
                                      const std::vector<int>& group, const Eigen::VectorXd& low, const Eigen::VectorXd& high,
                                      Eigen::VectorXd& alpha) {
  std::vector<double> gamma(at.size(), 1.0);
  const int groups = at.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
  const auto within = [](double value, double low, double high) { return std::clamp(value, std::min(low, high), high); };
  for (int iteration = 0; iteration < 500; ++iteration) {
    const Eigen::MatrixXd A = H + Eigen::MatrixXd(alpha.asDiagonal());
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
    const Eigen::MatrixXd sigma = ldlt.solve(Eigen::MatrixXd::Identity(A.rows(), A.cols()));
    const Eigen::VectorXd theta = ldlt.solve(b);
    std::vector<double> count(groups, 0), square(groups, 0), lo(groups, 0), hi(groups, 1e300);
    for (std::size_t i = 0; i < at.size(); ++i) {
      const int k = at[i];
      gamma[i] = std::clamp(1 - alpha[k] * sigma(k, k), 0.0, 1.0);
      count[group[i]] += std::max(gamma[i], 1e-12), square[group[i]] += theta[k] * theta[k];
      lo[group[i]] = std::max(lo[group[i]], low[k]), hi[group[i]] = std::min(hi[group[i]], high[k]);
    }
    double change = 0;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const int k = at[i], G = group[i];
      const double next = within(count[G] / (square[G] + 1e-300), lo[G], hi[G]);
      change = std::max(change, std::abs(std::log(next / alpha[k])));
      alpha[k] = next;
    }
    if (change < 1e-6) break;
  }
  return gamma;
}

// The information of the data alone (the prior's rows left out) at x.
Eigen::MatrixXd data_information(const Robot& robot, const ArmProblem& problem, const ArmSolution& x) {
  ArmProblem data = problem;
  data.prior.clear();
  ArmSolution at = x;
  arm_statistics(robot, data, at);
  return at.information;
}

}  // namespace

std::vector<int> shared_prior_groups(const std::vector<int>& kept, int dof, std::size_t columns) {
  std::vector<int> group;
  for (int k : kept) {
    const bool end = error_frame(k) == 0 || error_frame(k) == dof;
    group.push_back(end ? 2 + static_cast<int>(group.size()) : is_rotation_parameter(k) ? 1 : 0);
  }
  for (std::size_t c = 0; c < columns; ++c) group.push_back(2 + static_cast<int>(group.size()));
  return group;
}

Relevance solve_with_relevance_prior(const Robot& robot, ArmProblem& problem, ArmSolution& x, int max_iterations) {
  problem.prior.clear();  // x has the least-squares statistics already
  // The least-squares noise level: the data's precision is information / sigma^2,
  // and a prior precision alpha is the residual weight sigma sqrt(alpha).
  const double sigma = std::max(x.sigma, 1e-150);
  const std::vector<int> at = prior_positions(problem, x);
  std::vector<int> group = problem.prior_groups;
  if (group.empty()) {  // each entry its own precision
    for (std::size_t i = 0; i < at.size(); ++i) group.push_back(static_cast<int>(i));
  } else if (group.size() != at.size()) {
    throw std::logic_error("relevance prior: " + std::to_string(group.size()) + " prior groups for " + std::to_string(at.size()) +
                           " prior entries");
  }
  // Bounds relative to each parameter's own precision from the data (so that
  // they do not depend on its unit): weak at first, and at most 1e8 times
  // the data's (held at nominal).
  const Eigen::VectorXd own = x.information.diagonal().cwiseMax(1e-300) / (sigma * sigma);
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(own.size()), low = alpha, high = alpha;
  for (int k : at) alpha[k] = 1e-6 * own[k], low[k] = 1e-12 * own[k], high[k] = 1e8 * own[k];
  Relevance out;
  int iterations = x.iterations;
  for (int round = 0; round < 3; ++round) {
    // Linearized at x (the posterior mode of the previous prior): at the mode
    // the data's gradient balances the prior's, w^2 theta, so H t0 = H mode + w^2 mode.
    const Eigen::MatrixXd H = data_information(robot, problem, x) / (sigma * sigma);
    const Eigen::VectorXd mode = stacked(problem, x);
    Eigen::VectorXd b = H * mode;
    for (std::size_t i = 0; i < problem.prior.size(); ++i)
      b[at[i]] += problem.prior[i] * problem.prior[i] * mode[at[i]] / (sigma * sigma);
    out.determined = update_precisions(H, b, at, group, low, high, alpha);
    problem.prior.assign(at.size(), 0);
    for (std::size_t i = 0; i < at.size(); ++i) problem.prior[i] = sigma * std::sqrt(alpha[at[i]]);
    x = solve_arm(robot, problem, x, max_iterations, round == 2);  // the posterior's statistics at the end
    iterations += x.iterations;
  }
  x.iterations = iterations;  // every solve's
  out.effective = 0;
  for (double g : out.determined) out.effective += g;
  return out;
}

// The relevance prior on the least-squares solution x, and what it says: how
// many parameters the data determine, and which they leave at nominal.
void apply_relevance_prior(const Robot& robot, ArmProblem& problem, ArmSolution& x, int max_iterations, CalibrationResult& result) {
  const Relevance r = solve_with_relevance_prior(robot, problem, x, max_iterations);
  result.prior = Prior::Relevance;
  result.effective_parameters = r.effective;
  result.prior_parameters = r.determined.size();
  const std::size_t g = problem.kept.size();
  for (std::size_t i = r.determined.size(); i-- > 0;) {  // from the last, so that dropping a column keeps the others' places
    if (r.determined[i] >= 0.05) continue;
    const std::string name =
        i < g ? error_parameter_name(problem.kept[i]) : term_column_name(problem.columns[i - g], robot.model().dof());
    result.held_by_prior.insert(result.held_by_prior.begin(), name);
    if (i < g) {
      problem.held.insert(problem.held.begin(), static_cast<int>(i));
      continue;
    }
    result.terms_eliminated.push_back(
        {name, "held-by-prior", "the data determine it less than 5 %: held at nominal by the relevance prior"});
    drop_term_column(problem, x, i - g);
  }
  if (!result.held_by_prior.empty()) x = solve_arm(robot, problem, x, max_iterations, true);
  eliminate_undetermined_terms(robot, problem, x, max_iterations, result);
}

}  // namespace kinegen::calibration_detail
