// Calibration pose planning: configurations inside the limits that maximize
// an observability index (identification/identifiability.hpp) of the
// identification matrix.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "kinegen/calibration/loop_views.hpp"
#include "kinegen/core/chain_model.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/identification/point_identifiability.hpp"
#include "kinegen/io/point_file.hpp"

namespace kinegen {

// Greedy selection from `candidates` random configurations, then one exchange
// pass. Throws std::invalid_argument ("count: ...") when `count` is not between 1 and `candidates`.
std::vector<Eigen::VectorXd> plan_poses(const ChainModel& model, Measurement kind, int count, ObservabilityIndex criterion,
                                        std::uint64_t seed, int candidates = 1500);

// The same selection from given candidates (configurations of `model`), `rng`
// for the exchange pass. Throws std::invalid_argument when `count` is not
// between 1 and the number of candidates.
std::vector<Eigen::VectorXd> plan_from_pool(const ChainModel& model, Measurement kind, const std::vector<Eigen::VectorXd>& pool,
                                            int count, ObservabilityIndex criterion, std::mt19937_64& rng);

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

namespace kinegen {

// A loop's plan (plan_loop_poses): the chosen configurations (the loop
// chain's joints, in its order), what the candidate draws refused, and the
// observability indices of the plan and of as many random seen postures.
struct LoopPlan {
  std::vector<Eigen::VectorXd> configurations;
  ViewCounts counts;
  ObservabilityIndices planned, random;
};

// Target-pose postures for the loop of `view` (a camera on link A sees the
// target on link B, docs/trees.md): `candidates` random configurations the
// view accepts (in view, in range, facing, free of self-collision), drawn
// from at most kMaxDrawsPerCandidate times as many, then `count` of them
// chosen to maximize `criterion` of the loop chain's pose identification
// matrix, the two mounts (E_0, E_n) free with the joints' parameters
// (plan_from_pool). With fewer seen candidates than `candidates` but at least
// `count`, it chooses among those. Throws std::invalid_argument (the draws'
// counts by limit) when fewer than `count` are seen, and for a count below 1
// or above `candidates`.
inline constexpr std::size_t kMaxDrawsPerCandidate = 100;
LoopPlan plan_loop_poses(const LoopView& view, int count, ObservabilityIndex criterion, std::uint64_t seed, int candidates = 600);

}  // namespace kinegen
