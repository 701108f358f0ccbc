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
#include "kinegen/io/point_file.hpp"

namespace kinegen {

// Greedy selection from `candidates` random configurations, then one exchange
// pass. Throws std::invalid_argument ("count: ...") when `count` is not between 1 and `candidates`.
std::vector<Eigen::VectorXd> plan_poses(const ChainModel& model, Measurement kind, int count,
                                        ObservabilityIndex criterion, std::uint64_t seed, int candidates = 1500);

}  // namespace kinegen

namespace kinegen {

// Fixed-point contacts (fixed_points.hpp): for each point, `per_point`
// configurations inside the limits that hold the nominal tool point there,
// chosen greedily from `pool` random ones per point to maximize the
// determinant of the arm parameters' information with the points' unknown
// positions eliminated (D-optimal). Checked before any work, each refusal a
// std::invalid_argument that names the argument and the point: "points: ..."
// for no point, a name point_name_problem refuses or one given twice, a
// position out of range; "count: ..." for per_point outside 2 .. pool. A point
// out of reach (fewer than per_point configurations hold it) is refused by name.
std::vector<std::vector<Eigen::VectorXd>> plan_point_poses(const ChainModel& model, const std::vector<NamedPoint>& points,
                                                           int per_point, std::uint64_t seed, int pool = 600);

}  // namespace kinegen
