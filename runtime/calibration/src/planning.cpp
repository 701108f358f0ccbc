#include "kinegen/calibration/planning.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace kinegen {

std::vector<Eigen::VectorXd> plan_poses(const ChainModel& model, Measurement kind, int count,
                                        ObservabilityIndex criterion, std::uint64_t seed, int candidates) {
  if (count < 1 || count > candidates) {
    throw std::invalid_argument("--count: " + std::to_string(count) + " poses asked, between 1 and " +
                                std::to_string(candidates) + " (the candidate set) can be planned");
  }
  const IdentifiabilityReport report = analyze_identifiability(model, kind);
  const int p = static_cast<int>(report.kept.size());
  const int rows = kind == Measurement::Position ? 3 : 6;
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> pool;
  for (int k = 0; k < candidates; ++k) pool.push_back(random_configuration(model, rng));
  const Eigen::MatrixXd A = scaled_identification_matrix(model, report, pool);
  auto block = [&](int k) { return A.middleRows(rows * k, rows); };
  auto score = [&](const Eigen::MatrixXd& M) { return value_of(observability_of_information(M, count), criterion); };
  Eigen::MatrixXd M = 1e-9 * Eigen::MatrixXd::Identity(p, p);
  std::vector<int> chosen;
  std::vector<char> used(candidates, 0);
  // Greedy: the candidate that raises the criterion most (a random subset of
  // candidates per step keeps it fast; D-optimal uses the determinant lemma).
  for (int step = 0; step < count; ++step) {
    const Eigen::MatrixXd Minv = M.inverse();
    int best = -1;
    double best_score = -INFINITY;
    for (int k = 0; k < candidates; ++k) {
      if (used[k]) continue;
      double s;
      if (criterion == ObservabilityIndex::O1) {
        const Eigen::MatrixXd B = block(k);
        s = std::log((Eigen::MatrixXd::Identity(rows, rows) + B * Minv * B.transpose()).determinant());
      } else {
        if (k % 5 != step % 5) continue;
        s = score(M + block(k).transpose() * block(k));
      }
      if (s > best_score) best_score = s, best = k;
    }
    used[best] = 1;
    chosen.push_back(best);
    M += block(best).transpose() * block(best);
  }
  // One exchange pass: swap a chosen pose for a better unused one.
  double current = score(M);
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const Eigen::MatrixXd without = M - block(chosen[i]).transpose() * block(chosen[i]);
    for (int trial = 0; trial < 40; ++trial) {
      const int k = static_cast<int>(rng() % candidates);
      if (used[k]) continue;
      const Eigen::MatrixXd with = without + block(k).transpose() * block(k);
      const double s = score(with);
      if (s > current) {
        used[chosen[i]] = 0;
        used[k] = 1;
        chosen[i] = k;
        M = with;
        current = s;
        break;
      }
    }
  }
  std::vector<Eigen::VectorXd> result;
  for (int k : chosen) result.push_back(pool[k]);
  return result;
}

}  // namespace kinegen
