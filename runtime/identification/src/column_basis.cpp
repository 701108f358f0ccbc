#include "column_basis.hpp"

#include <random>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen::identification_detail {

ColumnBasis::ColumnBasis(const ChainModel& model, Measurement measurement, int configurations, std::uint64_t seed) {
  const int rows = measurement == Measurement::Position ? 3 : 6;
  std::mt19937_64 rng(seed);
  stacked_ = Eigen::MatrixXd(rows * configurations, error_parameter_count(model.dof()));
  for (int k = 0; k < configurations; ++k) {
    Eigen::MatrixXd j = numeric::error_jacobian(model, random_configuration(model, rng)).topRows(rows);
    if (rows == 6) j.bottomRows(3) *= model.reach();
    for (int c = 0; c < j.cols(); ++c) {
      if (is_rotation_parameter(c)) j.col(c) /= model.reach();
    }
    stacked_.middleRows(rows * k, rows) = j;
  }
  basis_ = Eigen::MatrixXd(stacked_.rows(), 0);
}

bool ColumnBasis::add(int c) {
  Eigen::MatrixXd grown(basis_.rows(), basis_.cols() + 1);
  grown << basis_, stacked_.col(c);
  if (linalg::numeric_rank(grown, 1e-9) <= basis_.cols()) return false;
  basis_ = grown;
  return true;
}

}  // namespace kinegen::identification_detail
