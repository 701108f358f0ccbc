// Which joint terms a calibration identifies, and its result from a solve of
// the arm problem (internal to the calibration component: solver.cpp and
// sensor_frames.cpp).
#pragma once

#include <vector>

#include "arm_problem.hpp"
#include "kinegen/calibration/solver.hpp"

namespace kinegen::calibration_detail {

// The joint-term columns options.terms asks for that the poses can identify
// (next to the geometric parameters and a rigid motion of every free frame).
// For Auto, the set is chosen by k-fold cross-validation of the whole problem
// (frames re-identified in every fold), started from the geometric solution
// `start`; the candidates go into result.term_selection. Empty: no terms (a
// warning says so when the asked-for terms are all unidentifiable).
std::vector<int> choose_term_columns(const Robot& robot, const ArmProblem& problem, const ArmSolution& start,
                                     const CalibrationOptions& options, CalibrationResult& result);

// result's errors, covariance, standard deviations, sigma, joint terms and
// position RMS (every series through its frame) from a solve with statistics;
// returns each series' position RMS.
std::vector<double> store_solution(const Robot& robot, const ArmProblem& problem, const ArmSolution& x,
                                   CalibrationResult& result);

// The joint terms of options.terms identified with the geometric errors of
// `result` (a world-frame calibration of m, whose kept parameters it
// re-estimates).
void add_joint_terms(const Robot& robot, const Measurements& m, const CalibrationOptions& options, CalibrationResult& result);

}  // namespace kinegen::calibration_detail
