// Calibration pose planning: configurations inside the limits that maximize
// an observability index (identification/identifiability.hpp) of the
// identification matrix.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/identification/identifiability.hpp"

namespace kinegen {

// Greedy selection from `candidates` random configurations, then one exchange
// pass. Throws std::invalid_argument when `count` is not between 1 and `candidates`.
std::vector<Eigen::VectorXd> plan_poses(const ChainModel& model, Measurement kind, int count,
                                        ObservabilityIndex criterion, std::uint64_t seed, int candidates = 1500);

}  // namespace kinegen
