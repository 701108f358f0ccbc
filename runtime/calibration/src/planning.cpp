#include "kinegen/calibration/planning.hpp"
#include "kinegen/core/value_checks.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace kinegen {

std::vector<Eigen::VectorXd> plan_poses(const ChainModel& model, Measurement kind, int count, ObservabilityIndex criterion,
                                        std::uint64_t seed, int candidates) {
  if (count < 1 || count > candidates) {
    throw std::invalid_argument("count: " + std::to_string(count) + " poses asked, between 1 and " + std::to_string(candidates) +
                                " (the candidate set) can be planned");
  }
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> pool;
  for (int k = 0; k < candidates; ++k) pool.push_back(random_configuration(model, rng));
  return plan_from_pool(model, kind, pool, count, criterion, rng);
}

std::vector<Eigen::VectorXd> plan_from_pool(const ChainModel& model, Measurement kind, const std::vector<Eigen::VectorXd>& pool,
                                            int count, ObservabilityIndex criterion, std::mt19937_64& rng) {
  const int candidates = static_cast<int>(pool.size());
  if (count < 1 || count > candidates) {
    throw std::invalid_argument(std::to_string(count) + " poses asked from " + std::to_string(candidates) +
                                " candidates: between 1 and the candidates can be planned");
  }
  const IdentifiabilityReport report = analyze_identifiability(model, kind);
  const int p = static_cast<int>(report.kept.size());
  const int rows = kind == Measurement::Position ? 3 : 6;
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

namespace kinegen {

namespace {

bool inside_limits(const ChainModel& model, const Eigen::VectorXd& q) {
  for (int i = 0; i < model.dof(); ++i) {
    if (!(q[i] >= model.joints[i].lower && q[i] <= model.joints[i].upper)) return false;
  }
  return true;
}

// The information of the kept parameters from one point's rows, its position
// eliminated: sum J^T J - (sum J)^T (sum J) / count.
struct PointInformation {
  Eigen::MatrixXd jtj, sum;
  int count = 0;
  Eigen::MatrixXd value() const { return count ? Eigen::MatrixXd(jtj - sum.transpose() * sum / count) : jtj; }
  PointInformation with(const Eigen::MatrixXd& J) const { return {jtj + J.transpose() * J, sum + J, count + 1}; }
};

// Every refusal of plan_point_poses that needs no work (its header comment).
void check_point_plan(const ChainModel& model, const std::vector<NamedPoint>& points, int per_point, int pool) {
  if (points.empty()) throw std::invalid_argument("points: expected at least one point to plan contacts at, got none");
  for (std::size_t p = 0; p < points.size(); ++p) {
    const NamedPoint& point = points[p];
    if (const std::string problem = point_name_problem(point.name); !problem.empty())
      throw std::invalid_argument("points: " + problem);
    for (std::size_t k = 0; k < p; ++k) {
      if (points[k].name == point.name) {
        throw std::invalid_argument("points: point '" + point.name + "' is given twice (points " + std::to_string(k + 1) +
                                    " and " + std::to_string(p + 1) + "): one name is one fixed point");
      }
    }
    if (const std::string problem = position_problem(model, point.position); !problem.empty()) {
      throw std::invalid_argument("points: point '" + point.name + "': " + problem);
    }
  }
  if (per_point < 2 || per_point > pool) {
    throw std::invalid_argument("count: " + std::to_string(per_point) +
                                " configurations per point asked; a fixed point needs 2 or "
                                "more, and at most " +
                                std::to_string(pool) + " (the candidates drawn per point) can be planned");
  }
}

}  // namespace

std::vector<std::vector<Eigen::VectorXd>> plan_point_poses(const ChainModel& model, const std::vector<NamedPoint>& points,
                                                           int per_point, std::uint64_t seed, int pool) {
  check_point_plan(model, points, per_point, pool);
  std::vector<Eigen::Vector3d> targets;
  for (const NamedPoint& p : points) targets.push_back(p.position);
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t p = 1; p < targets.size(); ++p) pairs.emplace_back(0, static_cast<int>(p));
  const IdentifiabilityReport report =
      analyze_point_identifiability(model, sample_point_layout(model, static_cast<int>(targets.size()), 20, pairs, seed));
  const int n = static_cast<int>(report.kept.size());
  std::mt19937_64 rng(seed);
  std::vector<std::vector<Eigen::VectorXd>> candidates;
  std::vector<Eigen::MatrixXd> blocks;  // scaled rows of every candidate, per point
  for (std::size_t p = 0; p < targets.size(); ++p) {
    std::vector<Eigen::VectorXd> starts, held;
    for (int k = 0; k < 3 * pool; ++k) starts.push_back(random_configuration(model, rng));
    for (const auto& q : held_at(model, targets[p], starts)) {
      if (inside_limits(model, q) && static_cast<int>(held.size()) < pool) held.push_back(q);
    }
    if (static_cast<int>(held.size()) < per_point) {
      throw std::invalid_argument("points: point '" + points[p].name + "' is held by only " + std::to_string(held.size()) +
                                  " of " + std::to_string(3 * pool) + " tries inside the joint limits, fewer than the " +
                                  std::to_string(per_point) + " asked: is it out of reach?");
    }
    blocks.push_back(scaled_identification_matrix(model, report, held));
    candidates.push_back(held);
  }
  std::vector<PointInformation> info(targets.size(), {Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(3, n), 0});
  std::vector<std::vector<int>> chosen(targets.size());
  auto total = [&](std::size_t p, const PointInformation& changed) {
    Eigen::MatrixXd I = 1e-9 * Eigen::MatrixXd::Identity(n, n);
    for (std::size_t i = 0; i < info.size(); ++i) I += i == p ? changed.value() : info[i].value();
    return std::log(I.determinant());
  };
  for (int step = 0; step < per_point * static_cast<int>(targets.size()); ++step) {
    const std::size_t p = step % targets.size();
    int best = -1;
    double best_score = -INFINITY;
    for (int k = 0; k < static_cast<int>(candidates[p].size()); ++k) {
      if (std::find(chosen[p].begin(), chosen[p].end(), k) != chosen[p].end()) continue;
      const double s = total(p, info[p].with(blocks[p].middleRows(3 * k, 3)));
      if (s > best_score) best_score = s, best = k;
    }
    chosen[p].push_back(best);
    info[p] = info[p].with(blocks[p].middleRows(3 * best, 3));
  }
  std::vector<std::vector<Eigen::VectorXd>> out(targets.size());
  for (std::size_t p = 0; p < targets.size(); ++p) {
    for (int k : chosen[p]) out[p].push_back(candidates[p][k]);
  }
  return out;
}

}  // namespace kinegen

namespace kinegen {

LoopPlan plan_loop_poses(const LoopView& view, int count, ObservabilityIndex criterion, std::uint64_t seed, int candidates) {
  if (count < 1 || count > candidates) {
    throw std::invalid_argument("--count: " + std::to_string(count) + " postures asked, between 1 and " +
                                std::to_string(candidates) + " (the candidate set) can be planned");
  }
  LoopPlan plan;
  std::mt19937_64 rng(seed);
  const std::vector<Eigen::VectorXd> pool =
      draw_seen(view, candidates, rng, kMaxDrawsPerCandidate * static_cast<std::size_t>(candidates), &plan.counts, count);
  const ChainModel& model = view.loop().chain;
  plan.configurations = plan_from_pool(model, Measurement::Pose, pool, count, criterion, rng);
  const IdentifiabilityReport report = analyze_identifiability(model, Measurement::Pose);
  const std::vector<Eigen::VectorXd> random(pool.begin(), pool.begin() + count);  // the draws are random and seen
  plan.planned = observability(scaled_identification_matrix(model, report, plan.configurations), count);
  plan.random = observability(scaled_identification_matrix(model, report, random), count);
  return plan;
}

}  // namespace kinegen
