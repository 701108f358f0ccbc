// Which error parameters fixed-point contacts identify: the tool held at
// points whose positions are unknown (a ball in a socket), optionally with
// known distances between them. The unknown points are three parameters each
// next to the arm's errors; an arm parameter is identifiable only when its
// effect differs from every motion of the points. So no contact identifies the
// base error E_0 (it moves all points rigidly), nor what a rigid motion of the
// points imitates (e.g. the first joint's offset), and without a known
// distance no contact fixes the arm's scale (scaling every length scales the
// points alike).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "kinegen/identification/identifiability.hpp"
#include "kinegen/identification/parameter_levels.hpp"

namespace kinegen {

// Contacts as the rank check sees them: per point, configurations that put the
// nominal tool point exactly at it, and the pairs of points whose distance is known.
struct PointLayout {
  std::vector<std::vector<Eigen::VectorXd>> configurations;
  std::vector<std::pair<int, int>> distances;
};

// Configurations near `starts` whose nominal tool point is `target`
// (minimum-norm Gauss-Newton on the position); those that do not get there
// within 1e-10 of the reach are left out.
std::vector<Eigen::VectorXd> held_at(const ChainModel& model, const Eigen::Vector3d& target,
                                     const std::vector<Eigen::VectorXd>& starts);

// A layout of the structure alone (what any contacts of this kind can
// identify, whatever the data): `points` points at random reachable places,
// `per_point` random configurations held at each, and known `distances`
// between pairs of them.
PointLayout sample_point_layout(const ChainModel& model, int points, int per_point,
                                const std::vector<std::pair<int, int>>& distances, std::uint64_t seed = 1);

// The position analysis (analyze_identifiability) with the parameters that the
// unknown points absorb eliminated: rule "fixed-points", with a sentence why
// ("scale" when a known distance would identify it). The report's
// singular_values and condition_number are those of the kept columns with the
// points' columns projected out. On the parameters `choice` leaves free
// (apply_choice, before the points' eliminations).
IdentifiabilityReport analyze_point_identifiability(const ChainModel& model, const PointLayout& layout,
                                                    const ParameterChoice& choice = {});

// The scaled identification matrix of contacts (scaled_identification_matrix's
// scaling): 3 rows per configuration, then one per known distance; the kept
// columns, then 3 per point. Points are where the nominal arm puts each
// point's configurations on average.
Eigen::MatrixXd point_identification_matrix(const ChainModel& model, const IdentifiabilityReport& report,
                                            const PointLayout& layout);

}  // namespace kinegen
