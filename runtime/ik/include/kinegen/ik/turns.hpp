// Whole turns of revolute joints. A solution of the closed form is one value
// per joint modulo 2 pi; a joint whose limits span more than a turn reaches the
// same pose at every 2 pi copy inside them (UR arms, +-2 pi: 2^6 copies of each
// of 8 solutions). These functions list every copy, and move each solution to
// the copy nearest a configuration (the arm's current one).
#pragma once

#include <cstddef>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kinegen/ik/ik.hpp"

namespace kinegen {

// The value of revolute joint i, by whole turns, nearest `reference` among the
// copies inside the joint's limits (the nearest of all when none is inside).
// Prismatic joints, and joints without finite limits, keep their value.
double nearest_turn(const Joint& joint, double value, double reference);

// Every solution's revolute joints moved to nearest_turn of `reference`, but
// joint `keep` (0-based; a 7-joint arm's free joint, held where it was asked).
void turn_toward(const ChainModel& model, IkResult& result, const Eigen::VectorXd& reference, int keep = -1);

// Every 2 pi copy of every solution inside the joint limits (a joint with no copy
// inside keeps its value and the copy is flagged outside the limits), each
// checked on the target through the arm (fk, or fk_errors with `errors`).
// Throws std::invalid_argument when a revolute joint has no finite limits (its
// copies are endless) or the copies would exceed `max_solutions`.
IkResult all_turns(const Robot& robot, const Eigen::Isometry3d& target, const IkResult& result, bool position_only,
                   const std::optional<Eigen::VectorXd>& errors = std::nullopt, std::size_t max_solutions = 1 << 20);

}  // namespace kinegen
