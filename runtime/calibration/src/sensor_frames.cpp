#include "kinegen/calibration/sensor_frames.hpp"

#include <Eigen/SVD>

#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/identification/free_frames.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "arm_problem.hpp"
#include "residuals.hpp"
#include "pose_weights.hpp"
#include "term_selection.hpp"

namespace kinegen {

Eigen::Isometry3d register_points(const std::vector<Eigen::Vector3d>& world, const std::vector<Eigen::Vector3d>& sensor) {
  if (world.size() != sensor.size() || world.size() < 3) throw std::invalid_argument("registration needs 3 points or more");
  Eigen::Vector3d cw = Eigen::Vector3d::Zero(), cs = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < world.size(); ++k) cw += world[k], cs += sensor[k];
  cw /= world.size();
  cs /= sensor.size();
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < world.size(); ++k) H += (world[k] - cw) * (sensor[k] - cs).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()[1] < 1e-12 * svd.singularValues()[0]) {
    throw std::invalid_argument("registration: the measured points lie on one line; the sensor frame is undetermined");
  }
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = svd.matrixU() * D * svd.matrixV().transpose();
  T.translation() = cw - T.linear() * cs;
  return T;
}

Eigen::Isometry3d register_series(const Robot& robot, const Eigen::VectorXd& eps, const Measurements& m, const JointTerms& terms) {
  std::vector<Eigen::Vector3d> world;
  for (const auto& q : m.q) world.push_back(robot.fk_errors(joints_with_terms(robot, terms, q), eps).translation());
  return register_points(world, m.position);
}

Measurements to_world(const Measurements& series, const Eigen::Isometry3d& S) {
  Measurements m = series;
  for (std::size_t k = 0; k < m.size(); ++k) {
    m.position[k] = S * series.position[k];
    if (m.kind == Measurement::Pose) m.rotation[k] = so3::log(S.linear() * so3::exp(series.rotation[k]));
  }
  return m;
}

namespace {

// The identified frames with their statistics, and the nominal arm's RMS in them.
void add_frames(const Robot& robot, const calibration_detail::ArmProblem& problem, const calibration_detail::ArmSolution& x,
                const std::vector<double>& series_rms, SeriesCalibration& out) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof()));
  double before = 0;
  std::size_t rows = 0;
  for (std::size_t s = 0; s < problem.series.size(); ++s) {
    SensorFrame f;
    f.world_from_sensor = calibration_detail::frame_isometry(x.frames[s]);
    f.rows = problem.series[s].size();
    const Measurements world = to_world(problem.series[s], f.world_from_sensor);
    f.rms_after = series_rms[s];
    const double nominal = position_errors(robot, zero, world).rms;
    before += nominal * nominal * f.rows;
    rows += f.rows;
    for (int i = 0; i < 6; ++i) {
      const int c = static_cast<int>(problem.kept.size() + 6 * s) + i;
      f.stddev[i] = std::sqrt(x.covariance(c, c));
    }
    out.frames.push_back(f);
  }
  out.arm.rms_before = std::sqrt(before / std::max<std::size_t>(rows, 1));
}

}  // namespace

SeriesCalibration calibrate_with_sensor_frames(const Robot& robot, const std::vector<Measurements>& series,
                                               const CalibrationOptions& options) {
  using namespace calibration_detail;
  if (series.empty()) throw std::invalid_argument("no measurement series");
  if (std::string why; !options.validate(&why, CalibrationKind::SensorFrames))
    throw std::invalid_argument("sensor frames: " + why);
  if (estimates_pose_weights(options, series)) {
    return with_estimated_weights<SeriesCalibration>(robot, series, options,
                                                     [&](const std::vector<Measurements>& s, const CalibrationOptions& o) {
                                                       return calibrate_with_sensor_frames(robot, s, o);
                                                     });
  }
  const ChainModel& model = robot.model();
  SeriesCalibration out;
  out.arm.identifiability = chosen_analysis(
      model, series[0].kind, options,
      [&](const ParameterChoice& choice) {
        IdentifiabilityReport report = analyze_identifiability(model, series[0].kind);
        apply_choice(model, report, choice);
        kept_with_free_frames(model, report, {{0, "sensor-frame", "the base error E_0 is absorbed by the sensor frames"}},
                              "a rigid motion of the sensor frame has the same effect");
        return report;
      },
      out.arm);
  const std::vector<int> kept = out.arm.identifiability.kept;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  ArmSolution x;
  std::size_t rows = 0;
  for (const Measurements& m : series) {
    if (m.kind != series[0].kind) throw std::invalid_argument("every series must measure the same (positions or poses)");
    x.frames.push_back(frame_parameters(register_series(robot, zero, m)));  // the closed-form start
    rows += m.size();
  }
  const int per = series[0].kind == Measurement::Position ? 3 : 6;
  if (rows * per < kept.size() + 6 * series.size()) {
    throw std::invalid_argument(std::to_string(rows) + " measurements are too few for " + std::to_string(kept.size()) +
                                " error parameters and " + std::to_string(series.size()) + " sensor frames");
  }
  CalibrationOptions o = options;
  o.max_iterations = std::max(options.max_iterations, 100);
  ArmProblem problem{series, kept, {}, true, false, {}};
  problem.loss = options.loss;
  int iterations = 0;  // of every solve; store_solution notes how the last ended
  x = solve_robustly(robot, problem, x, [&](const ArmSolution& start) {
    ArmSolution y = solve_arm(robot, problem, start, o.max_iterations, false);
    if (y.termination == Termination::Failure) note_termination(y.termination, y.message, out.arm);
    iterations += y.iterations;
    return y;
  });
  x.iterations = iterations;
  if (options.terms == JointTermSet::None) arm_statistics(robot, problem, x);
  if (options.terms != JointTermSet::None) {
    // The terms with the frames and the geometric errors, in one solve.
    out.arm.iterations = x.iterations;
    x = solve_with_terms(robot, problem, x, o, out.arm, true);
  }
  add_frames(robot, problem, x, store_solution(robot, problem, x, out.arm), out);
  if (!options.registration_baseline) return out;
  // The baseline: the frames and the tool point alone fitted on the same series, with its own frames.
  const SeriesCalibration registration =
      is_registration_level(options) ? out : calibrate_with_sensor_frames(robot, series, registration_options(options));
  out.arm.registration = registration.arm.errors;
  for (const SensorFrame& f : registration.frames) out.registration_frames.push_back(f.world_from_sensor);
  return out;
}

}  // namespace kinegen
