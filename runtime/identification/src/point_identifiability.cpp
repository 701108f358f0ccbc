#include "kinegen/identification/point_identifiability.hpp"

#include <algorithm>
#include <random>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

Eigen::Vector3d mean_tool_point(const ChainModel& model, const std::vector<Eigen::VectorXd>& qs) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& q : qs) sum += numeric::fk(model, q).translation();
  return sum / static_cast<double>(std::max<std::size_t>(qs.size(), 1));
}

// Every error column (scaled), for the configurations given.
Eigen::MatrixXd arm_columns(const ChainModel& model, const std::vector<int>& columns, const std::vector<Eigen::VectorXd>& qs) {
  IdentifiabilityReport all;
  all.measurement = Measurement::Position;
  all.kept = columns;
  return scaled_identification_matrix(model, all, qs);
}

// Rows of the points' parameters: -I at the point of each configuration, then
// (a - b)^T / |a - b| for each known distance.
Eigen::MatrixXd point_columns(const ChainModel& model, const PointLayout& layout, std::size_t rows) {
  const int points = static_cast<int>(layout.configurations.size());
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(rows + layout.distances.size(), 3 * points);
  std::size_t row = 0;
  std::vector<Eigen::Vector3d> where;
  for (int p = 0; p < points; ++p) {
    where.push_back(mean_tool_point(model, layout.configurations[p]));
    for (std::size_t k = 0; k < layout.configurations[p].size(); ++k, row += 3)
      P.block(row, 3 * p, 3, 3) = -Eigen::Matrix3d::Identity();
  }
  for (const auto& [a, b] : layout.distances) {
    const Eigen::Vector3d u = (where[a] - where[b]).normalized();
    P.block(row, 3 * a, 1, 3) = u.transpose();
    P.block(row, 3 * b, 1, 3) = -u.transpose();
    ++row;
  }
  return P;
}

std::vector<Eigen::VectorXd> all_configurations(const PointLayout& layout) {
  std::vector<Eigen::VectorXd> qs;
  for (const auto& group : layout.configurations) qs.insert(qs.end(), group.begin(), group.end());
  return qs;
}

// Greedy: the points' columns first, then each candidate arm column from the
// tip back to the base, kept when it raises the rank; E_0 never. Going back
// to the base, what a rigid motion of the points imitates is found in the
// first frames, where it stands for E_0 exactly (e.g. a translation along
// the first joint's axis), not as a first-order combination further out.
// Returns the kept ones, in parameter order.
std::vector<int> kept_next_to_points(const ChainModel& model, const PointLayout& layout, const std::vector<int>& candidates) {
  const std::vector<Eigen::VectorXd> qs = all_configurations(layout);
  const Eigen::MatrixXd arm = arm_columns(model, candidates, qs);
  Eigen::MatrixXd basis = point_columns(model, layout, arm.rows());
  std::vector<int> kept;
  for (std::size_t c = candidates.size(); c-- > 0;) {
    if (error_frame(candidates[c]) == 0) continue;
    Eigen::MatrixXd grown(basis.rows(), basis.cols() + 1);
    grown << basis, Eigen::VectorXd::Zero(basis.rows());
    grown.col(basis.cols()).head(arm.rows()) = arm.col(c);
    if (linalg::numeric_rank(grown, 1e-9) <= basis.cols()) continue;
    basis = grown;
    kept.insert(kept.begin(), candidates[c]);
  }
  return kept;
}

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

std::vector<Eigen::VectorXd> held_at(const ChainModel& model, const Eigen::Vector3d& target,
                                     const std::vector<Eigen::VectorXd>& starts) {
  std::vector<Eigen::VectorXd> out;
  const double tolerance = 1e-10 * model.reach();
  for (Eigen::VectorXd q : starts) {
    for (int iteration = 0; iteration < 50; ++iteration) {
      const Eigen::Vector3d e = target - numeric::fk(model, q).translation();
      if (e.norm() < tolerance) {
        out.push_back(q);
        break;
      }
      q += linalg::min_norm_solve(numeric::jacobian(model, q).topRows(3), e);
    }
  }
  return out;
}

PointLayout sample_point_layout(const ChainModel& model, int points, int per_point,
                                const std::vector<std::pair<int, int>>& distances, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  PointLayout layout;
  layout.distances = distances;
  for (int p = 0; p < points; ++p) {
    const Eigen::Vector3d target = numeric::fk(model, random_configuration(model, rng)).translation();
    std::vector<Eigen::VectorXd> starts;
    for (int k = 0; k < 4 * per_point; ++k) starts.push_back(random_configuration(model, rng));
    std::vector<Eigen::VectorXd> held = held_at(model, target, starts);
    if (static_cast<int>(held.size()) > per_point) held.resize(per_point);
    layout.configurations.push_back(held);
  }
  return layout;
}

IdentifiabilityReport analyze_point_identifiability(const ChainModel& model, const PointLayout& layout,
                                                    const ParameterChoice& choice) {
  IdentifiabilityReport report = analyze_identifiability(model, Measurement::Position);
  apply_choice(model, report, choice);
  const std::vector<int> kept = kept_next_to_points(model, layout, report.kept);
  // What a known distance would add: the same check with one between points 0 and 1.
  std::vector<int> with_distance = kept;
  if (layout.distances.empty()) {
    PointLayout scaled = layout;
    if (scaled.configurations.size() < 2)
      scaled.configurations.push_back(sample_point_layout(model, 1, 20, {}, 9).configurations[0]);
    scaled.distances.emplace_back(0, 1);
    with_distance = kept_next_to_points(model, scaled, report.kept);
  }
  for (int c : report.kept) {
    if (contains(kept, c)) continue;
    ErrorParameter& p = report.parameters[c];
    p.kept = false;
    p.rule = "fixed-points";
    if (error_frame(c) == 0) {
      p.explanation = "the base error E_0 moves every fixed point rigidly: the unknown points absorb it";
    } else if (contains(with_distance, c)) {
      p.explanation =
          "with no known distance between the points, a common scale of the arm's lengths fits unknown points "
          "as well (give a known distance)";
    } else {
      p.explanation = "a rigid motion of the unknown fixed points has the same effect";
    }
  }
  report.kept = kept;
  const Eigen::MatrixXd A = point_identification_matrix(model, report, layout);
  // The kept columns with the points' columns projected out.
  const Eigen::MatrixXd P = A.rightCols(A.cols() - kept.size());
  const Eigen::MatrixXd K = A.leftCols(kept.size());
  Eigen::MatrixXd reduced = K;
  for (Eigen::Index c = 0; c < K.cols(); ++c) reduced.col(c) -= P * linalg::min_norm_solve(P, K.col(c));
  report.configurations = static_cast<int>(all_configurations(layout).size());
  report.singular_values = linalg::singular_values(reduced);
  const auto& s = report.singular_values;
  report.condition_number = s.size() && s[s.size() - 1] > 0 ? s[0] / s[s.size() - 1] : 0;
  return report;
}

Eigen::MatrixXd point_identification_matrix(const ChainModel& model, const IdentifiabilityReport& report,
                                            const PointLayout& layout) {
  const Eigen::MatrixXd arm = arm_columns(model, report.kept, all_configurations(layout));
  const Eigen::MatrixXd P = point_columns(model, layout, arm.rows());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(P.rows(), arm.cols() + P.cols());
  A.topLeftCorner(arm.rows(), arm.cols()) = arm;
  A.rightCols(P.cols()) = P;
  return A;
}

}  // namespace kinegen
