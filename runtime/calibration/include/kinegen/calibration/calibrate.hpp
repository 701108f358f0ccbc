// Identification of the error parameters from measurements (Ceres
// Levenberg-Marquardt with the generated analytic error Jacobians, or the seed's
// linear iteration), and the position errors a model leaves on measurements.
// Every function takes any robot through the Robot interface.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinegen/identification/identifiability.hpp"
#include "kinegen/identification/parameter_levels.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

enum class CalibrationMethod { Linear, LevenbergMarquardt };
enum class RobustLoss { None, Huber, Cauchy };
// Non-geometric joint terms (kinematics/joint_terms.hpp) identified with the
// geometric errors: none, joint compliance under gravity, first harmonics of
// the joint angles, both, or (Auto) whichever of these k-fold cross-validation
// on the fit data says predicts held-out rows best.
enum class JointTermSet { None, Compliance, Harmonics, All, Auto };
// How the rotation rows of pose measurements weigh against their position rows
// when the measurements give no per-row standard deviations. Reach: a rotation
// residual of 1 rad weighs like the arm's reach in length. Estimated: variance
// components, each kind of row weighted by the inverse of its own residual
// level, re-estimated from the solution until the ratio settles (1 %).
enum class PoseWeights { Reach, Estimated };
// A prior on the error parameters (and joint-term coefficients). None: least
// squares. Relevance: automatic relevance determination (MacKay 1992, Tipping
// 2001): each parameter gets a zero-mean Gaussian prior whose precision is
// chosen from the fit data by maximizing the evidence, so a parameter the data
// barely determine is held near nominal instead of taking a large value that
// fits the noise and extrapolates badly. Fixed-point and loop calibrations only.
enum class Prior { None, Relevance };

// Which parameters a calibration identifies (calibrate --parameters): the
// registration (the base, or the sensor frames, and the tool point:
// registration_parameters), that and each joint's zero offset
// (joint_offset_parameters), every identifiable one (the default), or those
// named in CalibrationOptions::parameter_names (as `kinegen model` prints
// them: eps_x0, ...). The identifiability analysis runs on the chosen set.
enum class ParameterLevel { Registration, JointOffsets, Geometric, List };

// Which calibration the options are for (what CalibrationOptions::validate
// allows): from an instrument in the world frame (the arm's errors alone), in
// sensor frames, at fixed points, from the arm's own cameras, or through a
// loop of a tree (a camera on one link sees a target on another: loop.hpp).
enum class CalibrationKind { Instrument, SensorFrames, FixedPoints, Cameras, Loop };

// How a solve ended (as Ceres' TerminationType): at the optimum, stopped by the
// iteration limit, or failed (a residual that cannot be evaluated, a solver failure).
enum class Termination { Converged, IterationLimit, Failure };

// A calibration that cannot be delivered (a std::runtime_error: the CLI's exit
// 1): a solve whose objective ended worse than it started or not finite (a
// diverged linear iteration, a failed Levenberg-Marquardt solve), or a
// calibrated file that would not reproduce the fit. what() names the method
// that ran and the numbers. No result is returned, nothing is to be written.
class CalibrationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CalibrationOptions {
  CalibrationMethod method = CalibrationMethod::LevenbergMarquardt;
  RobustLoss loss = RobustLoss::None;
  int max_iterations = 50;
  JointTermSet terms = JointTermSet::None;
  int folds = 5;  // cross-validation folds for JointTermSet::Auto
  // Auto keeps a set of terms only when it lowers the cross-validated RMS by this
  // fraction below the best smaller set (none, compliance, harmonics, both, in that order).
  double minimum_gain = 0.01;
  PoseWeights pose_weights = PoseWeights::Reach;
  Prior prior = Prior::None;
  ParameterLevel parameters = ParameterLevel::Geometric;
  std::vector<std::string> parameter_names;  // ParameterLevel::List: error parameter names
  // Error parameters held at their start values (the robot file's: nominal, or
  // a calibrated file's), by name: left out of the analysis and the solve.
  std::vector<std::string> fixed;
  // Also fit the registration baseline on the same rows (CalibrationResult::registration;
  // cross-validation folds and the estimated pose weights' inner solves do without).
  bool registration_baseline = true;

  // As Ceres' Options::IsValid, checked by every calibration before any work:
  // false, with the reason in *why, for a value out of range (max_iterations
  // >= 1, folds >= 2, minimum_gain from 0 to 1) or a combination that cannot be
  // solved: the linear method has no robust loss; joint terms need
  // Levenberg-Marquardt without a robust loss, and so
  // does every solve with more unknowns than the arm (every kind but
  // Instrument), which has no linear method or robust loss; a prior is for
  // fixed points and loops only; a loop takes the harmonics alone;
  // parameter_names are given with ParameterLevel::List only (and then at
  // least one), each of them and of `fixed` an error parameter's name
  // (error_parameter_index; parameter_choice checks them against a chain);
  // a camera calibration has no registration level (its board and mount are
  // fitted with every level).
  bool validate(std::string* why, CalibrationKind kind = CalibrationKind::Instrument) const;
};

// One candidate of the cross-validation: its terms and the held-out position RMS.
struct TermCandidate {
  std::string name;  // to_string of the set: "none", "compliance", "harmonics", "all"
  double cv_rms = 0;
  bool chosen = false;
};

// A parameter the poses barely separate from others: its variance inflated by
// correlation (information_ii x covariance_ii) above 100.
struct PoorlyObservable {
  std::string name;
  double variance_inflation = 0;
};
// A joint-term coefficient (joint_term_coefficient_name) a calibration left
// out, and why (`rule`, then a sentence): "no-effect" (on these poses it does
// not move the measured point), "geometric-dependency" (its effect is one the
// geometric parameters, sensor frames or fixed points have, e.g. a constant
// load: an offset), "term-dependency" (a combination of the other terms'),
// "undetermined" (the data leave it within kTermSignificance standard
// deviations of 0), "held-by-prior" (the relevance prior holds it at nominal).
// It is 0 in the result and not written.
struct TermElimination {
  std::string name, rule, explanation;
  double estimate = 0, stddev = 0;  // "undetermined": the values it was left out at
};
// A joint term is kept only when its estimate is at least this many of its
// standard deviations from 0 (a two-sided test at about 95 %).
inline constexpr double kTermSignificance = 2.0;

struct CalibrationResult {
  IdentifiabilityReport identifiability;  // which parameters were estimated
  Eigen::VectorXd errors;                 // all 6(n+1); eliminated ones 0
  Eigen::VectorXd stddev;                 // all 6(n+1); eliminated ones 0
  Eigen::MatrixXd covariance;             // of the kept parameters, in identifiability.kept order
  double sigma = 0;                       // noise level estimated from the residuals
  double rms_before = 0, rms_after = 0;   // position residual RMS (length unit)
  int iterations = 0;
  Termination termination = Termination::Converged;
  std::string termination_message;  // the solver's own words when it did not converge (also in warnings)
  bool converged() const { return termination == Termination::Converged; }
  std::vector<std::string> warnings;
  // Every poorly observable parameter, worst first (warnings holds one line that sums them up).
  std::vector<PoorlyObservable> poorly_observable;
  JointTerms joint_terms;                         // identified non-geometric terms (empty without)
  JointTerms joint_terms_stddev;                  // their standard deviations
  std::vector<TermCandidate> term_selection;      // the cross-validation, with JointTermSet::Auto
  std::vector<TermElimination> terms_eliminated;  // of the set asked for (or chosen), those left out
  // PoseWeights::Estimated: the per-coordinate residual levels that weighted the
  // rows, position (length unit) and rotation (rad); 0 when not estimated.
  double estimated_position_sigma = 0, estimated_rotation_sigma = 0;
  // Pose measurements: the degrees of freedom the fit takes from the position
  // coordinates and from the rotation coordinates (its leverages summed over
  // each kind; they add up to the number of parameters the data determine).
  Eigen::Vector2d fit_dof = Eigen::Vector2d::Zero();
  // Prior::Relevance: how many parameters the data determine (the sum over the
  // parameters of 1 - prior precision x posterior variance, each from 0 to 1),
  // and the ones the data determine less than 5 % (the prior holds them at
  // nominal), by name. The covariance and stddev are then the posterior's.
  Prior prior = Prior::None;
  std::size_t prior_parameters = 0;  // how many it covers: the kept parameters and the terms' coefficients
  double effective_parameters = 0;
  std::vector<std::string> held_by_prior;
  // The baseline every level is compared with: the errors of the same
  // training data calibrated at ParameterLevel::Registration (the nominal
  // joints, the base and tool point alone fitted), written into the calibrated
  // file for validate's registration row. All 6(n+1), from calibrate (the
  // world frame), calibrate_with_sensor_frames (its own frames in
  // SeriesCalibration::registration_frames), calibrate_with_fixed_points
  // (its own points in PointCalibration::registration_points) and
  // calibrate_tool_points (its own offsets and frames in
  // ToolPointsCalibration::registration_points, registration_frames); empty without
  // options.registration_baseline, from the cameras (the board and mount are
  // their registration) and when the registration level is refused (fixed
  // points: a warning says why). Loops keep their own (loop.hpp).
  Eigen::VectorXd registration;
  // CalibrationOptions::parameters and fixed: the level identified, and what
  // it holds of the full model (choice_summary says it in a sentence).
  ChoiceSummary choice;
};

// Every enum both ways (Ceres' XToString / StringToX), in the words the CLI
// and Python take: "lm", "linear"; "none", "huber", "cauchy"; "none",
// "compliance", "harmonics", "all", "auto"; "reach", "estimated"; "none",
// "relevance"; "instrument", "sensor-frames", "fixed-points", "cameras", "loop";
// "converged", "iteration-limit", "failure". from_string: nothing for another word.
const char* to_string(CalibrationMethod method);
std::optional<CalibrationMethod> calibration_method_from_string(const std::string& word);
const char* to_string(RobustLoss loss);
std::optional<RobustLoss> robust_loss_from_string(const std::string& word);
const char* to_string(JointTermSet terms);
std::optional<JointTermSet> joint_term_set_from_string(const std::string& word);
const char* to_string(PoseWeights weights);
std::optional<PoseWeights> pose_weights_from_string(const std::string& word);
const char* to_string(Prior prior);
std::optional<Prior> prior_from_string(const std::string& word);
const char* to_string(CalibrationKind kind);
std::optional<CalibrationKind> calibration_kind_from_string(const std::string& word);
const char* to_string(Termination termination);
std::optional<Termination> termination_from_string(const std::string& word);
// "registration", "joint-offsets", "geometric", "list".
const char* to_string(ParameterLevel level);
std::optional<ParameterLevel> parameter_level_from_string(const std::string& word);

// The parameters `options` choose on this chain for these measurements (the
// level or list, less the fixed ones), for apply_choice. Throws
// std::invalid_argument "parameters: ..." or "fix: ..." (the option's name
// first) for a name that is not one of the chain's error parameters, or
// "parameters: ..." for a joint whose zero offset is no single parameter
// (joint-offsets; joint_offset_parameters).
ParameterChoice parameter_choice(const ChainModel& model, Measurement measurement, const CalibrationOptions& options);
// `options` at ParameterLevel::Registration, nothing fixed, no joint terms: the
// registration baseline of a calibration (CalibrationResult::registration).
// (registration_baseline off: it is its own baseline.)
CalibrationOptions registration_options(const CalibrationOptions& options);
// Whether `options` ask for the registration level itself (nothing fixed, no
// joint terms): then a calibration's errors are its registration baseline.
bool is_registration_level(const CalibrationOptions& options);

// Identifies the error parameters from measurements, and the joint terms of
// options.terms with them (one solve; Auto: by cross-validation, every
// candidate in term_selection). Throws std::invalid_argument for options that
// do not validate (before any work), for too few measurements or poses that leave parameters unidentifiable (it
// names them).
CalibrationResult calibrate(const Robot& robot, const Measurements& measurements, const CalibrationOptions& options);

// d(tool pose)/d delta of the chain with errors `eps`, where delta perturbs each
// E_k on its right (6 x 6(n+1), position rows then rotation rows, world frame).
Eigen::MatrixXd error_jacobian_at(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps);
// d(tool pose)/dq of the chain with errors `eps`: the calibrated arm's geometric
// Jacobian (6 x n, position rows then rotation rows, world frame).
Eigen::MatrixXd jacobian_at(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps);

struct ErrorStatistics {
  double rms = 0, mean = 0, max = 0, p95 = 0;
};
// Distances between the model's tool position (with errors eps, and the joint
// terms when given) and the measured one.
ErrorStatistics position_errors(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& measurements,
                                const JointTerms& terms = {});

}  // namespace kinegen
