// The error Jacobian's columns stacked over random configurations (scaled as
// the identification matrix: rotation rows times the reach, rotation columns
// divided by it), grown one column at a time while each raises the rank: the
// rank test behind free frames and chosen parameter sets (internal).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/error_model.hpp"

namespace kinegen::identification_detail {

class ColumnBasis {
 public:
  ColumnBasis(const ChainModel& model, Measurement measurement, int configurations = 60, std::uint64_t seed = 7);
  // Adds parameter c's column when it raises the rank; false (nothing added) when it does not.
  bool add(int c);

 private:
  Eigen::MatrixXd stacked_;  // every column
  Eigen::MatrixXd basis_;    // the columns added
};

}  // namespace kinegen::identification_detail
