// kinegen ik's answer for one target, as JSON or as text (the CLI prints them,
// Python returns them): the solutions, the chosen one, the method, a
// degenerate arm's family, or why the target is unreachable.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kinegen/ik/ik.hpp"

namespace kinegen {

// `chosen`: choose_solution's index (-1: none); `refined_for`: the calibration
// file the solutions were refined on ("" for none); `all_turns`: every 2 pi
// copy was asked for. One JSON object (units, method, code, structure, note,
// family_dimension, reachable, distance_outside, unreachable, calibration,
// all_turns, solutions with residuals and flags, chosen), ending in a newline.
std::string ik_result_json(const ChainModel& model, const IkResult& result, int chosen, const std::string& refined_for,
                           bool all_turns);
// The same as text: one line per solution (the chosen one starred), or why unreachable.
std::string ik_result_text(const ChainModel& model, const IkResult& result, int chosen, const std::string& refined_for);

// kinegen ik --poses: the chosen solution of each target (x, y, z, roll, pitch, yaw; URDF rpy in rad) as io's
// IK batch CSV (io/batch_file.hpp: a header, one row per target, empty cells for an unreachable one), solved
// by one IkSolver and refined for the arm's `errors` when given; `unreachable` counts the targets without one.
std::string ik_batch_text(const Robot& robot, const std::vector<Eigen::VectorXd>& targets, const IkOptions& options,
                          const std::optional<Eigen::VectorXd>& errors, int* unreachable = nullptr);

}  // namespace kinegen
