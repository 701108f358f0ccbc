// Checks of values given in memory (the command line, the Python module, a
// caller's arrays) against the ranges of docs/limits.md, with the messages the
// file readers give: joint values, positions and a target pose. Each returns
// "" when the value is accepted, or the reason; the callers add where.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

// The largest length accepted in the robot's unit (limits::kMaxLengthMetres).
double length_value_max(const ChainModel& model);
// The largest magnitude joint i's value may have: limits::kMaxAngle (rad) for
// a revolute joint, length_value_max in the robot's length unit for a prismatic one.
double joint_value_max(const ChainModel& model, int i);
// "rad" or the robot's length unit.
const char* joint_value_unit(const ChainModel& model, int i);
// "joint 2 (elbow)": how messages name joint i (0-based).
std::string joint_label(const ChainModel& model, int i);
// "" or the reason ("must be finite", "is out of range (the magnitude must be at most 100 rad)").
std::string joint_value_problem(const ChainModel& model, int i, double value);
// The first refused value among `rows` configurations of model.dof() values
// each (row-major) as "row K: joint I (NAME) <reason>, got V" (row 0-based;
// without "row K: " when rows is 1), or "".
std::string configuration_problem(const ChainModel& model, const double* q, std::size_t rows);

// A position in the robot's length unit: "" or the reason it is refused:
// not finite, beyond limits::max_length, or (given `first`, another position
// of the same set) more than 20 reaches from it, which a wrong unit gives.
std::string position_problem(const ChainModel& model, const Eigen::Vector3d& p, const Eigen::Vector3d* first = nullptr);

// A target pose as xyz (length unit) and roll, pitch, yaw (rad): "" or "the position's y <reason>, got V".
std::string target_problem(const ChainModel& model, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

}  // namespace kinegen
