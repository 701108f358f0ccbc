#include "kinegen/calibration/loop.hpp"

#include <cmath>
#include <stdexcept>

#include "arm_problem.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/identification/free_frames.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "pose_weights.hpp"
#include "relevance.hpp"
#include "residuals.hpp"
#include "term_selection.hpp"  // store_solution

namespace kinegen {

namespace {

LoopCalibration calibrate_weighted(const Robot& robot, const Measurements& poses, const CalibrationOptions& options) {
  using namespace calibration_detail;
  const ChainModel& model = robot.model();
  LoopCalibration out;
  CalibrationResult& result = out.chain;
  std::vector<int> offset_joints;  // the joint-offsets level's offsets that are no single error parameter (the way up)
  result.identifiability = chosen_analysis(
      model, Measurement::Pose, options,
      [&](const ParameterChoice& choice) {
        IdentifiabilityReport report = analyze_identifiability(model, Measurement::Pose);
        apply_choice(model, report, choice);
        return report;
      },
      result, &offset_joints);
  check_excitation(model, poses, result.identifiability);
  const std::vector<Measurements> series = {poses};
  ArmProblem problem{series, result.identifiability.kept, {}, false, false, {}};
  problem.columns = offset_term_columns(robot, problem, offset_joints, result);  // those offsets as constant joint terms
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  result.rms_before = loop_fit(robot, zero, poses).position_rms;
  ArmSolution x = solve_arm(robot, problem, {}, options.max_iterations, options.terms == JointTermSet::None);
  if (options.terms != JointTermSet::None) {
    // The terms with the geometric errors, in one solve (as the chain's fixed points: with the prior, it decides
    // which the poses determine).
    result.iterations = x.iterations;
    x = solve_with_terms(robot, problem, x, options, result, options.prior == Prior::None);
  }
  problem.prior_groups = shared_prior_groups(problem.kept, model.dof(), problem.columns.size());
  if (options.prior == Prior::Relevance) apply_relevance_prior(robot, problem, x, options.max_iterations, result);
  store_solution(robot, problem, x, result);
  out.offsets = fold_offset_terms(robot, problem, x, result);
  out.registration = register_loop(robot, poses);
  out.nominal = loop_fit(robot, zero, poses);
  out.registered = loop_fit(robot, out.registration, poses);
  out.calibrated = loop_fit(robot, result.errors, poses, result.joint_terms);
  return out;
}

}  // namespace

// For with_estimated_weights (found by argument-dependent lookup).
CalibrationResult& arm_of(LoopCalibration& c) { return c.chain; }
std::vector<Eigen::Isometry3d> frames_of(const LoopCalibration&) { return {}; }

LoopCalibration calibrate_loop(const Robot& robot, const Measurements& poses, const CalibrationOptions& options) {
  using namespace calibration_detail;
  if (std::string why; !options.validate(&why, CalibrationKind::Loop)) throw std::invalid_argument("loop: " + why);
  if (poses.kind != Measurement::Pose)
    throw std::invalid_argument("loop: target poses are pose measurements (position and rotation)");
  if (const std::string problem = measurements_problem(robot.model(), poses); !problem.empty()) {
    throw std::invalid_argument("loop: " + problem);
  }
  if (!estimates_pose_weights(options, {poses})) return calibrate_weighted(robot, poses, options);
  return with_estimated_weights<LoopCalibration>(
      robot, {poses}, options,
      [&](const std::vector<Measurements>& s, const CalibrationOptions& o) { return calibrate_weighted(robot, s[0], o); });
}

Eigen::VectorXd register_loop(const Robot& robot, const Measurements& poses) {
  using namespace calibration_detail;
  const ChainModel& model = robot.model();
  IdentifiabilityReport report = analyze_identifiability(model, Measurement::Pose);
  // A loop's registration level: E_0 and E_n, its two mounts (registration_parameters of pose measurements).
  kept_within_chosen(model, report, registration_parameters(model, Measurement::Pose), "not-a-mount",
                     "a registration fits the mounts alone");
  const std::vector<Measurements> series = {poses};
  const ArmProblem problem{series, report.kept, {}, false, false, {}};
  const ArmSolution x = solve_arm(robot, problem, {}, 100, false);
  return expand_kept(x.geometric.data(), report.kept, model.dof());
}

LoopResiduals loop_residuals(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& poses, const JointTerms& terms) {
  LoopResiduals r;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Isometry3d T = robot.fk_errors(effective_joints(robot.model(), terms, poses.q[k]), eps);
    r.position.push_back((T.translation() - poses.position[k]).norm());
    r.rotation.push_back(so3::log(T.linear() * so3::exp(poses.rotation[k]).transpose()).norm());
  }
  return r;
}

LoopFit loop_fit(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& poses, const JointTerms& terms) {
  const LoopResiduals r = loop_residuals(robot, eps, poses, terms);
  auto rms = [&](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x * x;
    return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(v.size(), 1)));
  };
  return {rms(r.position), rms(r.rotation), poses.size()};
}

LoopValidation validate_loop(const ChainModel& nominal, const ChainModel& calibrated, const Measurements& poses) {
  if (const std::string problem = nominal_mismatch(nominal, calibrated); !problem.empty()) {
    throw std::invalid_argument(calibrated.source_path + " is not a calibration of the loop " + nominal.urdf_base + " -> " +
                                nominal.urdf_tip + " of '" + nominal.name + "': " + problem);
  }
  const auto nominal_arm = numeric_robot(nominal), calibrated_arm = numeric_robot(calibrated);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(nominal.dof()));
  LoopValidation v;
  v.nominal = loop_fit(*nominal_arm, zero, poses);
  if (const std::optional<Eigen::VectorXd> r = loop_registration(calibrated)) v.registration = loop_fit(*nominal_arm, *r, poses);
  v.calibrated = loop_fit(*calibrated_arm, zero, poses);
  return v;
}

}  // namespace kinegen
