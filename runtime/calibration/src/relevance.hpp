// The relevance prior (Prior::Relevance; internal to the calibration
// component): automatic relevance determination on the one arm problem.
#pragma once

#include <vector>

#include "arm_problem.hpp"

namespace kinegen::calibration_detail {

struct Relevance {
  // For each prior entry (kept parameters, then columns): how much the data
  // determine it, 1 - prior precision x posterior variance (0: the prior
  // alone, 1: the data alone).
  std::vector<double> determined;
  double effective = 0;  // their sum
};

// From x, a least-squares solution of `problem` with its statistics (solve_arm
// with `statistics`), chooses one
// prior precision per kept parameter and column coefficient by maximizing the
// evidence of the problem linearized at the solution (MacKay's fixed-point
// updates; the points or frames keep a flat prior), re-solves with that prior
// (problem.prior) and re-linearizes, three times. x becomes the posterior
// mode, with statistics.
Relevance solve_with_relevance_prior(const Robot& robot, ArmProblem& problem, ArmSolution& x, int max_iterations);

// The relevance prior on x, a least-squares solution with its statistics,
// and what it says in `result`: how many parameters the data determine, and
// which they leave at nominal (held_by_prior). Those are then nominal: the
// terms left out, the geometric parameters held at 0, the rest solved again
// (their prior kept), and a term the data still leave undetermined left out too.
void apply_relevance_prior(const Robot& robot, ArmProblem& problem, ArmSolution& x, int max_iterations, CalibrationResult& result);

}  // namespace kinegen::calibration_detail
