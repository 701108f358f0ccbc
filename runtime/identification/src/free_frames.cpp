#include "kinegen/identification/free_frames.hpp"

#include <algorithm>
#include <random>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

std::vector<int> kept_with_free_frames(const ChainModel& model, IdentifiabilityReport& report,
                                       const std::vector<FreeFrame>& frames, const std::string& imitated) {
  const int rows = report.measurement == Measurement::Position ? 3 : 6;
  std::mt19937_64 rng(7);
  std::vector<Eigen::MatrixXd> J;
  for (int k = 0; k < 60; ++k) {
    Eigen::MatrixXd j = numeric::error_jacobian(model, random_configuration(model, rng)).topRows(rows);
    if (rows == 6) j.bottomRows(3) *= model.reach();
    for (int c = 0; c < j.cols(); ++c) {
      if (is_rotation_parameter(c)) j.col(c) /= model.reach();
    }
    J.push_back(j);
  }
  auto column = [&](int c) {
    Eigen::VectorXd v(rows * J.size());
    for (std::size_t k = 0; k < J.size(); ++k) v.segment(rows * k, rows) = J[k].col(c);
    return v;
  };
  Eigen::MatrixXd basis(rows * J.size(), 0);
  auto add = [&](int c) {
    Eigen::MatrixXd grown(basis.rows(), basis.cols() + 1);
    grown << basis, column(c);
    if (linalg::numeric_rank(grown, 1e-9) <= basis.cols()) return false;
    basis = grown;
    return true;
  };
  auto free_frame = [&](int c) {
    return std::find_if(frames.begin(), frames.end(), [&](const FreeFrame& f) { return f.frame == error_frame(c); });
  };
  for (const FreeFrame& f : frames) {
    for (int c = 0; c < kErrorsPerFrame; ++c) add(kErrorsPerFrame * f.frame + c);
  }
  std::vector<int> kept;
  for (int c : report.kept) {
    ErrorParameter& p = report.parameters[c];
    const auto own = free_frame(c);
    if (own != frames.end() || !add(c)) {
      p.kept = false;
      p.rule = own != frames.end() ? own->rule : frames.front().rule;
      p.explanation = own != frames.end() ? own->absorbed : imitated;
      continue;
    }
    kept.push_back(c);
  }
  report.kept = kept;
  return kept;
}

}  // namespace kinegen
