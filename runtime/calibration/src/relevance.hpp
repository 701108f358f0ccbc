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

// ArmProblem::prior_groups for a chain's kept error parameters and `columns`
// joint-term coefficients: the translations of the joints' frames (E_1 ..
// E_n-1) share one precision, their rotations another; each parameter of the
// two end frames (E_0, E_n: the base or a mount, the tool or a mount) and each
// coefficient has its own. With few poses, one precision per parameter lets
// the evidence explain the noise by the few parameters it leaves free (it
// overfits); a shared one is a ridge whose width the data choose.
std::vector<int> shared_prior_groups(const std::vector<int>& kept, int dof, std::size_t columns);

// From x, a least-squares solution of `problem` with its statistics (solve_arm
// with `statistics`), chooses one
// prior precision per group of kept parameters and column coefficients
// (problem.prior_groups; without, one per entry) by maximizing the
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
