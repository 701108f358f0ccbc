// The one least-squares problem behind every Levenberg-Marquardt calibration
// (internal to the calibration component): the kept geometric error
// parameters, optionally one sensor frame per series (measurements in the
// instrument's own frame) or one unknown fixed point per series (the tool held
// at it; known distances between points), and optionally the coefficients of
// chosen joint-term columns (kinematics/joint_terms.hpp), all identified in
// one Ceres solve.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen::calibration_detail {

// A sensor frame's six parameters: world_from_sensor's rotation vector, then its translation.
using FrameParameters = Eigen::Matrix<double, 6, 1>;
FrameParameters frame_parameters(const Eigen::Isometry3d& world_from_sensor);
Eigen::Isometry3d frame_isometry(const FrameParameters& s);

// Rows of joint_term_basis(model, q) restricted to `columns` (n x columns);
// a column 3n + i is joint i's constant zero offset (a unit column).
Eigen::MatrixXd selected_basis(const ChainModel& model, const Eigen::VectorXd& q, const std::vector<int>& columns);

// Weighted residual of measurement k (model minus measured, row_weights) with
// up to three parameter blocks, in this order: the kept geometric parameters
// (analytic Jacobian); the frame, when frame_size is 6 (a sensor frame,
// FrameParameters) or 3 (a fixed point: the frame's translation alone, the
// measured position 0), by central differences; the joint-term coefficients,
// when `basis` has columns (the joint values become q + basis c, on top of the
// terms the robot applies itself, as joints_with_terms; the arm's Jacobian
// with its errors, jacobian_at, times the basis).
class ArmCost final : public ceres::CostFunction {
 public:
  ArmCost(const Robot& robot, const Measurements& m, std::size_t k, const std::vector<int>& kept, int frame_size,
          Eigen::MatrixXd basis);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::Isometry3d frame(const FrameParameters& s) const;
  Eigen::VectorXd joints(const double* terms) const;
  const Robot& robot_;
  const Measurements& m_;
  std::size_t k_;
  const std::vector<int>& kept_;
  int frame_size_;
  Eigen::MatrixXd basis_;
  Eigen::VectorXd own_;  // the deflection of the robot's own terms at q (empty: it applies none, or no basis)
};

// A known distance between fixed points a and b (frames; series a and b when every series has its own).
struct PointDistance {
  std::size_t a = 0, b = 0;
  double value = 0;
};

// What to identify: every series' measurements, the kept geometric
// parameters, the joint-term columns, and whether each series is in its own
// (free) sensor frame or in the world frame.
// With fixed_points, series s holds the rows at fixed point s (positions 0),
// frames[s]'s translation is that point, and `distances` tie points together
// (one residual each, in the length unit).
// The chain series s is measured through when the series do not all share
// one (the chains of a tree, several points on one tool): its robot, and for
// each of the problem's geometric unknowns the index of the chain's error
// parameter it is, or -1 when the chain does not have it.
struct SeriesChain {
  const Robot* robot = nullptr;
  std::vector<int> kept;
  int frame = -1;  // the free frame or fixed point its rows are in (-1: its own, the series' index)
};

struct ArmProblem {
  const std::vector<Measurements>& series;
  const std::vector<int>& kept;
  std::vector<int> columns;
  bool free_frames = false;
  bool fixed_points = false;
  std::vector<PointDistance> distances;
  // A robust loss on every measurement's residual block, at this scale (the
  // weighted residuals' unit); the noise level then is their robust spread.
  RobustLoss loss = RobustLoss::None;
  double loss_scale = 0;
  // A zero-mean Gaussian prior on the kept parameters, then the columns'
  // coefficients: the residual prior[i] x value, in the weighted residuals'
  // unit (empty: none; relevance.hpp chooses it).
  std::vector<double> prior;
  // The relevance prior's groups, one per prior entry: entries of one group
  // share one precision (shared_prior_groups); empty: each its own.
  std::vector<int> prior_groups;
  // One per series when they do not all share the robot the solve is given
  // (and its error parameters `kept`); empty: they do. Joint terms need one chain.
  std::vector<SeriesChain> chains;
  // Kept parameters (positions in `kept`) held at 0, nominal: constant in the
  // solve, no variance (what the relevance prior holds at nominal).
  std::vector<int> held;
  int frame_size() const { return fixed_points ? 3 : free_frames ? 6 : 0; }
  // The free frame (or fixed point) of series s; distances name frames.
  std::size_t frame_of(std::size_t s) const {
    return chains.empty() || chains[s].frame < 0 ? s : static_cast<std::size_t>(chains[s].frame);
  }
};

struct ArmSolution {
  Eigen::VectorXd geometric;            // values of the kept parameters
  std::vector<FrameParameters> frames;  // free frames or fixed points (translation): one per series
  Eigen::VectorXd terms;                // values of the columns
  Eigen::MatrixXd covariance;           // of [geometric; frames (frame_size each); terms] (with statistics)
  Eigen::MatrixXd information;          // J^T J of the weighted residuals and the prior's, the same order (with statistics)
  double sigma = 0;                     // noise level from the residuals (with statistics)
  // Pose rows (with statistics): the leverages (the hat matrix's diagonal)
  // summed over the position rows and over the rotation rows, the degrees of
  // freedom the fit takes from each kind.
  Eigen::Vector2d fit_dof = Eigen::Vector2d::Zero();
  int iterations = 0;
  Termination termination = Termination::Converged;
  std::string message;  // the solver's, when it did not converge
};

// Runs Ceres' Levenberg-Marquardt (dense QR, silent, tight tolerances) on a
// problem: the iterations, how it ended, and the solver's message when not
// converged (Failure also when its cost ends higher than it started or not finite).
struct SolveOutcome {
  int iterations = 0;
  Termination termination = Termination::Converged;
  std::string message;
};
// `eliminate`: parameter blocks no residual shares (e.g. unknown 3D points),
// eliminated by the Schur complement (DENSE_SCHUR) instead of a dense QR of everything.
SolveOutcome run_levenberg_marquardt(ceres::Problem& problem, int max_iterations, const std::vector<double*>& eliminate = {});

// A cost whose Jacobian is taken by central differences over its parameter
// blocks, some of which may be absent (Ceres has no empty block): `present`
// lists which of the cost's blocks (0, 1, ...) are there, in order; at()
// evaluates the residuals from all blocks (absent ones empty); step(b, i) is
// the difference step of parameter i of block b.
class CentralDifferenceCost : public ceres::CostFunction {
 public:
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 protected:
  // Declares the residual count and the blocks of `sizes` that are not empty.
  void declare(int residuals, const std::vector<int>& sizes);
  virtual Eigen::VectorXd at(const std::vector<Eigen::VectorXd>& x) const = 0;
  virtual double step(std::size_t block, int i) const = 0;

 private:
  std::vector<std::size_t> present_;
  std::size_t blocks_ = 0;
};

// Solves from `start` (its frames start the free frames; empty geometric or
// terms start at zero). With `statistics`, also arm_statistics.
ArmSolution solve_arm(const Robot& robot, const ArmProblem& problem, ArmSolution start, int max_iterations, bool statistics);
// The weighted residuals of every measurement row at x (no distances, no prior), as the costs of the solve.
Eigen::VectorXd arm_residuals(const Robot& robot, const ArmProblem& problem, ArmSolution x);
// Levenberg-Marquardt by `solve` (from its start) with problem.loss: least
// squares first; with a robust loss then iteratively reweighted, the loss scale
// following the weighted residuals' robust spread (MAD, arm_residuals),
// re-estimated after each robust fit. problem.loss is as given at the end.
ArmSolution solve_robustly(const Robot& robot, ArmProblem& problem, const ArmSolution& start,
                           const std::function<ArmSolution(const ArmSolution&)>& solve);
// The noise level (sigma: from the residual sum of squares and the degrees of
// freedom, or with a robust loss their robust spread), the information J^T J
// and the covariance sigma^2 (J^T J)^-1 at x, from the same costs as the solve
// (with a prior, its rows too: the posterior's; sigma from the data alone).
void arm_statistics(const Robot& robot, const ArmProblem& problem, ArmSolution& x);
// Where the prior's entries sit in [geometric; frames; terms]: the kept
// parameters, then the columns' coefficients.
std::vector<int> prior_positions(const ArmProblem& problem, const ArmSolution& x);
// 1.4826 x the median absolute value: a noise level that outliers do not move.
double robust_sigma(const Eigen::VectorXd& r);
// Enough equations (rows of m against the kept parameters) and poses that
// excite every kept parameter; throws std::invalid_argument naming those they leave unidentifiable.
void check_excitation(const ChainModel& model, const Measurements& m, const IdentifiabilityReport& report);
// Every kept parameter (kept[c]: its error parameter, the first kept.size()
// of x's unknowns) whose variance correlation inflates 100-fold, worst first,
// into result.poorly_observable, and one warning that sums them up.
void warn_poorly_observable(const ArmSolution& x, const std::vector<int>& kept, CalibrationResult& result);
// Records how a solve ended (`solve` names it in the message): the iteration
// limit sets the result's termination and message and adds a warning (never
// silently returned); a failure throws CalibrationFailure (no calibration).
void note_termination(Termination termination, const std::string& message, CalibrationResult& result,
                      const std::string& solve = "the Levenberg-Marquardt solve");
// parameter_choice, but with `offset_terms` (a loop's calibration, which
// identifies such offsets as constant joint terms, offset_term_columns) a
// joint-offsets level's joint whose zero offset is no single error parameter
// goes into *offset_terms (0-based) instead of being refused.
ParameterChoice choice_with_offset_terms(const ChainModel& model, Measurement measurement, const CalibrationOptions& options,
                                         std::vector<int>* offset_terms);
// A calibration's identifiability analysis, `analyze`, on the parameters
// `options` choose (parameter_choice; choice_with_offset_terms with
// `offset_terms`), with result.choice, its summary against the full analysis
// (analyze({}), run only when there is a choice).
IdentifiabilityReport chosen_analysis(const ChainModel& model, Measurement measurement, const CalibrationOptions& options,
                                      const std::function<IdentifiabilityReport(const ParameterChoice&)>& analyze,
                                      CalibrationResult& result, std::vector<int>* offset_terms = nullptr);

}  // namespace kinegen::calibration_detail
