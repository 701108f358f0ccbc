// Calibration pose planning: configurations inside the limits that maximize
// an observability index (identification/identifiability.hpp) of the
// identification matrix.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/identification/point_identifiability.hpp"

namespace kinegen {

// Greedy selection from `candidates` random configurations, then one exchange
// pass. Throws std::invalid_argument when `count` is not between 1 and `candidates`.
std::vector<Eigen::VectorXd> plan_poses(const ChainModel& model, Measurement kind, int count,
                                        ObservabilityIndex criterion, std::uint64_t seed, int candidates = 1500);

}  // namespace kinegen

namespace kinegen {

// Fixed-point contacts (fixed_points.hpp): for each target point, `per_point`
// configurations inside the limits that hold the nominal tool point there,
// chosen greedily from `pool` random ones per point to maximize the
// determinant of the arm parameters' information with the points' unknown
// positions eliminated (D-optimal). Throws std::invalid_argument when a point
// is out of reach (fewer than per_point configurations hold it).
std::vector<std::vector<Eigen::VectorXd>> plan_point_poses(const ChainModel& model, const std::vector<Eigen::Vector3d>& targets,
                                                           int per_point, std::uint64_t seed, int pool = 600);

}  // namespace kinegen
