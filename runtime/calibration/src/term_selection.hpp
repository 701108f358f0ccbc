// Which joint terms a calibration identifies, and its result from a solve of
// the arm problem (internal to the calibration component: calibrate.cpp and
// sensor_frames.cpp).
#pragma once

#include <vector>

#include "arm_problem.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/calibration/loop.hpp"

namespace kinegen::calibration_detail {

// "compliance_2", "sine_1", ... (joint_term_coefficient_name), "offset_3" for
// column 3n + 2 (joint 3's constant zero offset, selected_basis).
std::string term_column_name(int column, int dof);

// Of these term columns, those the measurements can tell from the geometric
// parameters, from a rigid motion of each free frame (or each fixed point's
// position) and from each other, and those they cannot, with the reason.
struct TermColumns {
  std::vector<int> usable;
  std::vector<TermElimination> eliminated;
};
TermColumns usable_term_columns(const Robot& robot, const ArmProblem& problem, const std::vector<int>& columns);

// The joint-term columns options.terms asks for that the poses can identify
// (next to the geometric parameters and a rigid motion of every free frame).
// For Auto, the set is chosen by k-fold cross-validation of the whole problem
// (frames re-identified in every fold), started from the geometric solution
// `start`; the candidates go into result.term_selection. Empty: no terms (a
// warning says so when the asked-for terms are all unidentifiable).
std::vector<int> choose_term_columns(const Robot& robot, const ArmProblem& problem, const ArmSolution& start,
                                     const CalibrationOptions& options, CalibrationResult& result);

// Removes term column i of `problem` (and its value in x, its prior entry).
void drop_term_column(ArmProblem& problem, ArmSolution& x, std::size_t i);

// Leaves out, one at a time (re-solving after each), the term column the data
// determine least while its estimate is fewer than kTermSignificance standard
// deviations from 0 (or its deviation is not finite), each named in
// result.terms_eliminated. x: a solution of `problem` with statistics (its
// prior, if any, loses the column's entry too).
void eliminate_undetermined_terms(const Robot& robot, ArmProblem& problem, ArmSolution& x, int max_iterations,
                                  CalibrationResult& result);

// The terms of options.terms (choose_term_columns into problem.columns)
// identified with the rest of `problem` from `start`, in one solve with
// statistics; with `test_terms`, the undetermined ones then left out
// (eliminate_undetermined_terms). No columns: start re-solved.
ArmSolution solve_with_terms(const Robot& robot, ArmProblem& problem, const ArmSolution& start, const CalibrationOptions& options,
                             CalibrationResult& result, bool test_terms);

// The joint-offsets level's zero offsets that are no single error parameter
// (choice.offset_terms, joints 0-based) as term columns 3n + i with a constant
// basis: those the measurements can tell from the chosen error parameters
// (usable_term_columns); the others (an offset the mount next to it makes, a
// joint that moves both ends alike) named in result.terms_eliminated.
std::vector<int> offset_term_columns(const Robot& robot, const ArmProblem& problem, const std::vector<int>& joints,
                                     CalibrationResult& result);

// The offset columns' values of a solve (after store_solution) folded exactly
// into result.errors (LoopCalibration::offsets says where), with their
// standard deviations; result.rms_after again on the first series. Nothing
// without offset columns.
std::vector<LoopCalibration::Offset> fold_offset_terms(const Robot& robot, const ArmProblem& problem, const ArmSolution& x,
                                                       CalibrationResult& result);

// result's errors, covariance, standard deviations, sigma, joint terms and
// position RMS (every series through its frame) from a solve with statistics;
// returns each series' position RMS.
std::vector<double> store_solution(const Robot& robot, const ArmProblem& problem, const ArmSolution& x, CalibrationResult& result);

// The joint terms of options.terms identified with the geometric errors of
// `result` (a world-frame calibration of m, whose kept parameters it
// re-estimates).
void add_joint_terms(const Robot& robot, const Measurements& m, const CalibrationOptions& options, CalibrationResult& result);

}  // namespace kinegen::calibration_detail
