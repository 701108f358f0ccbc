// Calibration commands: simulate, calibrate, validate (plan-poses: plan_commands.cpp).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <random>

#include "cli.hpp"
#include "helper_commands.hpp"
#include "loop_commands.hpp"
#include "parameter_options.hpp"
#include "plan_commands.hpp"
#include "point_commands.hpp"
#include "sensor_frame_commands.hpp"
#include "tool_point_commands.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/report/cross_validation.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/calibration_report.hpp"

namespace kinegen::cli {

namespace {

using kinegen::to_string;

struct SimulateOptions {
  RobotArgument robot;
  std::string truth_out, truth_in, configurations, out;
  int poses = 100;
  double noise = 0, outliers = 0, outlier_size = -1, translation_error = -1, rotation_error_deg = 0.15, compliance = 0;
  double rotation_noise_deg = -1;  // pose measurements: per rotation coordinate (default: noise / reach)
  Measurement measure = Measurement::Position;
  std::uint64_t seed = 1;
  bool json = false;
  ViewOptions view;  // --loop: where the camera sees the target
  std::vector<std::string> markers;  // --marker: several points per pose
  double hidden = 0;
};
struct CalibrateOptions {
  RobotArgument robot;
  std::vector<std::string> measurements, distances;
  std::string points;
  std::string out, format, frame = "world", frames_out, report, validation;
  std::string points_out;  // --tool-points-out: a format with several points per pose
  CalibrationMethod method = CalibrationMethod::LevenbergMarquardt;
  RobustLoss loss = RobustLoss::None;
  JointTermSet terms = JointTermSet::None;
  PoseWeights pose_weights = PoseWeights::Reach;
  std::string prior;  // empty: the default (relevance with --points and --target-poses)
  std::string target_poses;
  std::vector<std::string> joints;  // --joint NAME=VALUE with --target-poses
  const CLI::Option* pose_weights_option = nullptr;  // given on the command line (else a loop's default: estimated)
  ParameterOptions parameters;  // --parameters, --fix
  std::string cross_validate;   // --cross-validate sessions
  bool json = false, verbose = false;
};
struct ValidateOptions {
  RobotArgument robot;
  std::string calibration, measurements, format, frames, frame = "world", points, target_poses;
  std::string tool_points;  // --tool-points: a format with several points per pose
  std::vector<std::string> joints;
  std::vector<std::string> distances;
  int series = 0;
  bool json = false;
};

int run_simulate(const SimulateOptions& o) {
  const auto robot = load_robot(o.robot);
  const auto& model = robot->model();
  if (o.noise < 0 || !std::isfinite(o.noise)) throw UsageError("--noise must be a non-negative number");
  if (o.outliers < 0 || o.outliers > 1) throw UsageError("--outliers is a fraction between 0 and 1");
  check_output_kind(model, o.truth_out, "--truth-out");
  std::mt19937_64 rng(o.seed);
  Eigen::VectorXd truth;
  std::unique_ptr<Robot> true_robot;  // a true arm whose errors are folded into its geometry (a calibrated URDF)
  if (!o.truth_in.empty()) {
    const ChainModel true_arm = model.urdf_loop ? load_urdf_loop(o.truth_in, model.urdf_base, model.urdf_tip) : load_robot_file(o.truth_in);
    check_same_robot(model, true_arm, o.truth_in);
    truth = true_arm.errors.size() ? true_arm.errors : Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
    if (!true_arm.urdf_tip.empty()) true_robot = numeric_robot(true_arm);
  } else {
    const double t = o.translation_error >= 0 ? o.translation_error : 5e-4 * model.reach();
    truth = draw_errors(model, t, o.rotation_error_deg * M_PI / 180.0, rng);
  }
  if (!model.urdf_loop && o.view.given()) throw UsageError("--fov, --range, --facing, --target-normal, --clearance, --joint, --no-view-limits: only with --loop");
  LoopPostures drawn;  // a loop's: where its camera sees the target
  if (model.urdf_loop) drawn = loop_simulation_postures(o.robot, o.view, o.configurations, o.poses, rng);
  std::vector<Eigen::VectorXd> qs = drawn.q;
  if (!model.urdf_loop && !o.configurations.empty()) qs = read_configurations(o.configurations, model);
  for (int k = 0; !model.urdf_loop && o.configurations.empty() && k < o.poses; ++k) qs.push_back(random_configuration(model, rng));
  SimulationOptions options;
  options.kind = o.measure;
  options.noise = o.noise;
  if (o.rotation_noise_deg >= 0) options.rotation_noise = o.rotation_noise_deg * M_PI / 180;
  if (model.urdf_loop && o.measure != Measurement::Pose) throw UsageError("simulate --loop: a loop's measurements are target poses: give --measure pose");
  if (o.rotation_noise_deg >= 0 && o.measure != Measurement::Pose) throw UsageError("--rotation-noise: only with --measure pose");
  options.outlier_fraction = o.outliers;
  options.outlier_size = o.outlier_size >= 0 ? o.outlier_size : 10 * std::max(o.noise, 1e-6 * model.reach());
  if (o.compliance != 0) options.terms.compliance = Eigen::VectorXd::Constant(model.dof(), o.compliance);
  if (!o.truth_in.empty() && !model.urdf_loop) options.terms = load_robot_file(o.truth_in).joint_terms;
  if (!o.markers.empty() && (model.urdf_loop || o.measure == Measurement::Pose || o.outliers > 0 || !options.terms.empty())) {
    throw UsageError("--marker: positions of a chain's arm, without --outliers or joint terms (--compliance, a --truth-in file's)");
  }
  const std::string markers = o.markers.empty() ? "" : simulated_markers_csv(true_robot ? *true_robot : *robot, truth, qs, o.markers, o.noise,
                                                                             o.hidden, rng);
  const Measurements m = simulate_measurements(true_robot ? *true_robot : *robot, truth, qs, options, rng);
  check_writable({o.out, o.truth_out});  // refuse before either file is written
  const std::string truth_note = "simulated TRUE errors (seed " + std::to_string(o.seed) + "); hidden from calibration";
  const std::string truth_text = o.truth_out.empty() ? "" : calibrated_robot_text(model, truth, options.terms, truth_note);
  if (model.urdf_loop) {
    write_target_poses(o.out, model, m);  // the format calibrate --target-poses reads
  } else if (!markers.empty()) {
    write_file_atomically(o.out, markers);
  } else {
    write_measurements(o.out, model, m);
  }
  if (!o.truth_out.empty()) write_file_atomically(o.truth_out, truth_text);
  if (o.json) {
    std::cout << json{{"robot", model.name}, {"measurements", o.out}, {"poses", m.size()},
                      {"measurement", to_string(m.kind)}, {"noise", o.noise}, {"outliers", o.outliers},
                      {"units", units_json(model)}, {"truth", o.truth_out}, {"view", drawn.view}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("simulated {} {} measurements of {} (noise {} {}) -> {}\n", m.size(),
                             to_string(m.kind), model.name, o.noise, to_string(model.length_unit), o.out);
    if (!drawn.text.empty()) std::cout << drawn.text << "\n";
  }
  return 0;
}

// calibrate's answer (report/calibration_result.hpp: the one schema), as JSON or text; notes and warnings on stderr with text.
void print_calibration(const ChainModel& model, const CalibrateOptions& o, const Measurements& m, const CalibrationResult& r,
                       const std::vector<std::string>& notes, const std::vector<std::string>& warnings, const SessionCrossValidation* cv) {
  report::CalibrationSummary s = report::instrument_summary(model, m, r, o.method, o.loss, o.measurements);
  report::set_output(s, "calibrated_robot", o.out);
  report::set_output(s, "report", o.report);
  s.notes = notes;
  s.warnings = warnings;
  if (cv) report::add_cross_validation(s, *cv);
  if (o.json) {
    std::cout << report::calibration_json(s).dump(2) << "\n";
    return;
  }
  print_read_messages({{}, notes});
  for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
  for (const PoorlyObservable& p : o.verbose ? r.poorly_observable : std::vector<PoorlyObservable>{}) {
    std::cerr << fmt::format("  {:<8} poorly observable: variance inflated {}x by correlation\n", p.name, number_text(p.variance_inflation));
  }
  std::cout << report::calibration_text(s);
}

// calibrate --loop A:B --target-poses FILE: only the options a loop takes.
int calibrate_loop_command(const CalibrateOptions& o) {
  if (o.frame != "world" || !o.frames_out.empty() || !o.validation.empty() || !o.format.empty() ||
      o.method != CalibrationMethod::LevenbergMarquardt || o.loss != RobustLoss::None || o.terms != JointTermSet::None ||
      !o.distances.empty() || !o.cross_validate.empty()) {
    throw UsageError("--target-poses: only with --loop, --joint, --prior, --pose-weights, --out, --report and --json (no "
                     "instrument frame, format, validation, method, loss, joint terms or distances yet)");
  }
  LoopInputs in{o.target_poses, o.joints, o.prior.empty() ? Prior::Relevance : *prior_from_string(o.prior), PoseWeights::Estimated,
                o.parameters};
  if (o.pose_weights_option && o.pose_weights_option->count() > 0) in.pose_weights = o.pose_weights;
  return calibrate_through_loop(o.robot, in, o.out, o.report, o.json);
}

int run_calibrate(const CalibrateOptions& o) {
  if (!o.target_poses.empty()) return calibrate_loop_command(o);
  if (!o.joints.empty()) throw UsageError("--joint: only with --target-poses");
  const auto robot = load_robot(o.robot);
  const auto& model = robot->model();
  check_output_kind(model, o.out, "--out");
  if (!o.points.empty()) {
    if (o.frame != "world" || !o.frames_out.empty() || !o.validation.empty() || !o.format.empty() ||
        o.method != CalibrationMethod::LevenbergMarquardt || o.loss != RobustLoss::None || o.pose_weights != PoseWeights::Reach ||
        o.verbose) {
      throw UsageError("--points: only with --distance, --terms, --prior, --out, --report and --json (no instrument frame, "
                       "format, validation, method, loss, pose weights or --verbose)");
    }
    const Prior prior = o.prior.empty() ? Prior::Relevance : *prior_from_string(o.prior);
    return calibrate_at_fixed_points(*robot, {o.points, o.distances, o.terms, prior, o.parameters, !o.cross_validate.empty()}, o.out,
                                     o.report, o.json);
  }
  if (!o.distances.empty()) throw UsageError("--distance: only with --points");
  if (!o.prior.empty()) throw UsageError("--prior: only with --points or --target-poses (fixed-point and loop calibrations)");
  if (gives_tool_points(o.format, model)) {
    if (o.method != CalibrationMethod::LevenbergMarquardt || o.loss != RobustLoss::None || o.terms != JointTermSet::None ||
        !o.report.empty() || !o.validation.empty() || o.verbose || !o.cross_validate.empty()) {
      throw UsageError("--format with several points per pose (positions): only with --frame, --frames-out, --pose-weights, --out, "
                       "--tool-points-out and --json (no method, loss, joint terms, report, validation or --verbose yet)");
    }
    if (!o.frames_out.empty() && o.frame != "sensor") throw UsageError("--frames-out: only with --frame sensor");
    return calibrate_with_tool_points(*robot, {o.measurements, o.format, o.out, o.frames_out, o.points_out, o.frame == "sensor",
                                               o.pose_weights}, o.json);
  }
  if (!o.points_out.empty()) throw UsageError("--tool-points-out: only with a --format that gives several points per pose (positions)");
  if (o.frame == "sensor") {
    if (o.verbose) throw UsageError("--verbose: only with --frame world (the sensor frames' solve lists nothing more)");
    return calibrate_in_sensor_frames(
        *robot, {o.measurements, o.format, o.out, o.frames_out, o.report, o.validation, o.terms, o.pose_weights, o.method, o.loss,
                 o.parameters, !o.cross_validate.empty()},
        o.json);
  }
  if (!o.frames_out.empty()) throw UsageError("--frames-out: only with --frame sensor");
  ReadMessages read;
  const std::vector<Measurements> series = read_series(model, o.measurements, o.format, &read);
  const Measurements m = joined(series);
  std::string sources;
  for (const auto& f : o.measurements) sources += (sources.empty() ? "" : ", ") + f;
  CalibrationOptions options;
  options.method = o.method;
  options.loss = o.loss;
  options.terms = o.terms;
  options.pose_weights = o.pose_weights;
  use_parameters(o.parameters, model, CalibrationKind::Instrument, m.kind, options);
  check_writable({o.out});
  std::optional<Measurements> validation;
  if (!o.validation.empty()) validation = joined(read_series(model, {o.validation}, o.format, &read));
  if (!o.validation.empty() && o.report.empty()) throw UsageError("--validation: only with --report");
  CalibrationResult r = usage_errors([&] { return calibrate(*robot, m, options); }, "", "", {{"pose_weights", "--pose-weights"}});
  std::optional<SessionCrossValidation> cv;
  if (!o.cross_validate.empty()) {
    cv = usage_errors([&] { return cross_validate_sessions(*robot, series, o.measurements, options, SessionFrame::World); }, "--");
  }
  std::vector<std::string> warnings = read.warnings;
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  // Checked to reproduce the fit on these rows before anything is written.
  const std::string text = o.out.empty() ? "" : calibrated_file_text(
      *robot, r, m.q, o.out,
      fmt::format("{} {} measurements from {}, method {}, loss {}, residual RMS {:.4g} -> {:.4g} {}", m.size(), to_string(m.kind),
                  sources, to_string(o.method), to_string(o.loss), r.rms_before, r.rms_after, to_string(model.length_unit)));
  if (!o.report.empty()) {
    report::CalibrationReport info{sources, fmt::format("{}, loss {}", to_string(o.method), to_string(o.loss)),
                                   validation ? &*validation : nullptr, o.validation, read.notes};
    info.notes.insert(info.notes.end(), warnings.begin(), warnings.end());
    if (cv) info.notes.insert(info.notes.end(), cv->warnings.begin(), cv->warnings.end()), info.cross_validation = &*cv;
    for (const std::string& missing : report::write_calibration_report(o.report, *robot, m, r, info)) {
      std::cerr << "warning: report: " << missing << "\n";
    }
  }
  if (!o.out.empty()) write_file_atomically(o.out, text);
  print_calibration(model, o, m, r, read.notes, warnings, cv ? &*cv : nullptr);
  return 0;
}

int run_validate(const ValidateOptions& o) {
  if (!o.target_poses.empty()) {
    if (!o.frames.empty() || o.frame != "world" || !o.format.empty() || !o.distances.empty()) {
      throw UsageError("--target-poses: only with --loop, --joint, --calibration and --json");
    }
    return validate_through_loop(o.robot, o.calibration, {o.target_poses, o.joints}, o.json);
  }
  if (!o.joints.empty()) throw UsageError("--joint: only with --target-poses");
  const auto nominal = load_robot(o.robot);
  // A calibrated URDF (ours or another tool's) is read along the robot's chain.
  const bool urdf = is_urdf_path(o.calibration);
  const auto calibrated = urdf ? load_calibration_urdf(nominal->model(), o.calibration, o.robot.base, o.robot.tip)
                                : load_robot(RobotArgument{o.calibration, "", "", ""});
  check_same_robot(nominal->model(), calibrated->model(), o.calibration);
  if (!o.points.empty()) {
    if (!o.frames.empty() || o.frame != "world" || !o.format.empty()) throw UsageError("--points: only with --distance and --json");
    return validate_at_fixed_points(*nominal, *calibrated, {o.points, o.distances, JointTermSet::None}, o.json);
  }
  if (!o.distances.empty()) throw UsageError("--distance: only with --points");
  if (gives_tool_points(o.format, nominal->model())) {
    return validate_with_tool_points(*nominal, *calibrated, {o.measurements, o.format, o.tool_points, o.frames, o.series, o.frame == "sensor"},
                                     o.json);
  }
  if (!o.tool_points.empty()) throw UsageError("--tool-points: only with a --format that gives several points per pose (positions)");
  const Measurements read = read_series(nominal->model(), {o.measurements}, o.format, nullptr).front();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(nominal->model().dof()));
  // In a sensor's frame: the calibrated arm through its identified frame (or one
  // registered in closed form), the nominal arm through its own best rigid fit.
  const bool sensor = o.frame == "sensor" || !o.frames.empty();
  Measurements m = read, m_nominal = read;
  if (sensor) {
    const auto frames = o.frames.empty() ? std::vector<Eigen::Isometry3d>{} : read_sensor_frames(o.frames);
    if (!o.frames.empty() && (o.series < 0 || o.series >= static_cast<int>(frames.size()))) {
      throw UsageError(fmt::format("--series: {} has frames 0 to {}", o.frames, frames.size() - 1));
    }
    m_nominal = in_world_frame(*nominal, read);
    m = in_world_frame(*calibrated, read, frames.empty() ? nullptr : &frames[o.series]);
  }
  const ErrorStatistics a = position_errors(*nominal, zero, m_nominal);
  const ErrorStatistics b = position_errors(*calibrated, zero, m);  // load_robot applies its joint terms
  // The registration the calibration stored (its base and tool fitted alone on
  // its own training data), in the world frame only: in a sensor's frame it
  // would need a frame fitted on these rows.
  const std::optional<Eigen::VectorXd> stored = urdf ? std::nullopt : registration_of(calibrated->model());
  std::optional<ErrorStatistics> registration;
  if (!sensor && stored && stored->size() == zero.size()) registration = position_errors(*nominal, *stored, m);
  const char* unit = to_string(nominal->model().length_unit);
  if (o.json) {
    json out = {{"robot", nominal->model().name}, {"units", units_json(nominal->model())}, {"poses", m.size()},
                {"nominal", a}, {"calibrated", b}, {"improvement_rms", a.rms / b.rms}};
    if (registration) out["registration"] = *registration, out["improvement_rms_over_registration"] = registration->rms / b.rms;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fmt::format("{}: position error on {} poses ({})\n", nominal->model().name, m.size(), unit);
    std::cout << fmt::format("  {:<12} {:>10} {:>10} {:>10} {:>10}\n", "", "rms", "mean", "p95", "max");
    for (const auto& [name, s] : {std::pair{"nominal", &a}, {"registration", registration ? &*registration : nullptr}, {"calibrated", &b}}) {
      if (s) std::cout << fmt::format("  {:<12} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g}\n", name, s->rms, s->mean, s->p95, s->max);
    }
    if (!sensor && !registration) {
      std::cout << "  (no registration row: " << o.calibration << " stores none; calibrate writes one into a calibrated YAML)\n";
    }
    // A ratio, said the right way round (a worse calibration "increases" it).
    if (a.rms >= b.rms) {
      std::cout << fmt::format("calibration reduces the RMS error {:.1f}x\n", b.rms > 0 ? a.rms / b.rms : INFINITY);
    } else {
      std::cout << fmt::format("calibration INCREASES the RMS error {:.3g}x: it does not fit these measurements\n", b.rms / std::max(a.rms, 1e-300));
    }
  }
  return 0;
}

void add_simulate(CLI::App& app, Command& command) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", helper_description("simulate"));
  add_robot_options(cmd, o->robot);
  auto* poses = cmd->add_option("--poses", o->poses, "Number of random configurations inside the limits")
      ->check(CLI::Range(1, limits::kMaxCount));
  cmd->add_option("--configurations", o->configurations, "CSV of configurations to use instead (q1..qn)")->excludes(poses);
  cmd->add_option("--noise", o->noise, "Gaussian measurement noise per coordinate (length unit)")
      ->required()
      ->check(finite_in(0, 1e6));
  auto* outliers = cmd->add_option("--outliers", o->outliers, "Fraction of gross outliers")->check(finite_in(0, 1));
  cmd->add_option("--outlier-size", o->outlier_size, "With --outliers: outlier size per coordinate (default 10 x noise)")
      ->check(finite_in(0, 1e6))
      ->needs(outliers);
  cmd->add_option("--measure", o->measure, "position or pose")->transform(CLI::CheckedTransformer(kMeasures));
  cmd->add_option("--rotation-noise", o->rotation_noise_deg, "With --measure pose: Gaussian rotation noise per coordinate, degrees "
                                                              "(default: the noise over the reach)")
      ->check(finite_in(0, 45));
  cmd->add_option("--seed", o->seed, "Random seed");
  auto* translation = cmd->add_option("--translation-error", o->translation_error, "True error sigma per frame (default 5e-4 x reach)")
      ->check(finite_in(0, 1e6));
  auto* rotation = cmd->add_option("--rotation-error", o->rotation_error_deg, "True rotation error sigma per frame, degrees")
      ->check(finite_in(0, 180));
  auto* compliance = cmd->add_option("--compliance", o->compliance, "The true arm sags: joint compliance under gravity, the "
                                                                    "same for every joint (rad per unit mass x length unit; "
                                                                    "docs/calibration.md)")
      ->check(finite_in(0, 1));
  auto* truth = cmd->add_option_group("truth");
  as_output(truth->add_option("--truth-out", o->truth_out, "Write the true arm as a robot file"));
  // The true arm of a file replaces the drawn errors and the sag: those options would do nothing with it.
  truth->add_option("--truth-in", o->truth_in, "Use the true errors (and joint terms) of this robot file")
      ->excludes(translation)
      ->excludes(rotation)
      ->excludes(compliance);
  truth->require_option(0, 1);
  as_output(cmd->add_option("--out", o->out, "Measurement CSV"))->required();
  auto* marker = cmd->add_option("--marker", o->markers, "Several points per pose: a marker X,Y,Z on the last link (its frame, "
                                                          "length unit); repeatable. Columns x1,y1,z1, ... (docs/calibration.md)");
  cmd->add_option("--hidden", o->hidden, "With --marker: the fraction of rows that miss each marker (empty cells)")
      ->check(finite_in(0, 0.9))
      ->needs(marker);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  add_view_options(cmd, o->view, true);
  on_run(cmd, command, o, run_simulate);
}

void add_calibrate(CLI::App& app, Command& command) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand("calibrate", helper_description("calibrate"));
  add_robot_options(cmd, o->robot);
  auto* inputs = cmd->add_option_group("inputs");
  inputs->add_option("--measurements", o->measurements, "Measurement file; repeat it for several series");
  inputs->add_option("--points", o->points, "No instrument: contacts at fixed points of unknown position, CSV q1..qn,point "
                                            "(docs/calibration.md)");
  inputs->add_option("--target-poses", o->target_poses, "With --loop A:B: a camera on link A saw a target on link B, CSV of URDF "
                                                        "joint names then x,y,z,qx,qy,qz,qw (metres; docs/trees.md)");
  inputs->require_option(1);
  cmd->add_option("--joint", o->joints, "With --target-poses: NAME=VALUE for a joint of the loop the file has no column for; repeatable");
  cmd->add_option("--distance", o->distances, "With --points: a known distance A,B,VALUE between two points (length unit); "
                                              "repeatable");
  cmd->add_option("--format", o->format, "Tracker format file (columns by name, delimiter, units; docs/calibration.md)");
  cmd->add_option("--frame", o->frame, "world: measured in the robot's world frame; sensor: in the instrument's own "
                  "frame, one frame per file, identified with the arm")->check(CLI::IsMember({"world", "sensor"}));
  as_output(cmd->add_option("--frames-out", o->frames_out, "With --frame sensor: write the identified sensor frames here"));
  as_output(cmd->add_option("--tool-points-out", o->points_out, "With a --format of several points per pose: write each point on the "
                                                                "last link here (validate --tool-points)"));
  std::map<std::string, CalibrationMethod> methods;  // the library's words (solver.hpp)
  for (CalibrationMethod m : {CalibrationMethod::Linear, CalibrationMethod::LevenbergMarquardt}) methods[to_string(m)] = m;
  cmd->add_option("--method", o->method, "linear (iterated linear least squares) or lm (Levenberg-Marquardt, Ceres)")->transform(CLI::CheckedTransformer(methods));
  std::map<std::string, RobustLoss> losses;
  for (RobustLoss l : {RobustLoss::None, RobustLoss::Huber, RobustLoss::Cauchy}) losses[to_string(l)] = l;
  cmd->add_option("--loss", o->loss, "Robust loss for lm: none, huber or cauchy")->transform(CLI::CheckedTransformer(losses));
  as_output(cmd->add_option("--out", o->out, "Write the calibrated robot file"));
  std::map<std::string, JointTermSet> terms;
  for (JointTermSet t : {JointTermSet::None, JointTermSet::Compliance, JointTermSet::Harmonics, JointTermSet::All, JointTermSet::Auto}) {
    terms[to_string(t)] = t;  // the library's words (joint_term_set_from_string)
  }
  cmd->add_option("--terms", o->terms, "Non-geometric joint terms: none, compliance, harmonics, all, or auto (k-fold "
                                       "cross-validation keeps those that help)")
      ->transform(CLI::CheckedTransformer(terms));
  cmd->add_option("--prior", o->prior, "With --points or --target-poses: relevance (the default: a prior the fit data choose "
                                       "holds the parameters they barely determine at nominal) or none (least squares)")
      ->check(CLI::IsMember({to_string(Prior::None), to_string(Prior::Relevance)}));
  const std::map<std::string, PoseWeights> weights = {{"reach", PoseWeights::Reach}, {"estimated", PoseWeights::Estimated}};
  o->pose_weights_option = cmd->add_option("--pose-weights", o->pose_weights, "Pose measurements without sigma columns: reach (1 rad weighs like the "
                                                     "reach) or estimated (position and rotation rows by their residual levels; "
                                                     "the default with --target-poses)")
      ->transform(CLI::CheckedTransformer(weights));
  as_output(cmd->add_option("--report", o->report, "Write report.html and report.json (plots, parameters, correlations, ISO 9283) here"));
  cmd->add_option("--validation", o->validation, "With --report: held-out measurements (same format and frame)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_flag("--verbose", o->verbose, "Every poorly observable parameter, not only their summary (the JSON has them all)");
  add_parameter_options(cmd, o->parameters);
  cmd->add_option("--cross-validate", o->cross_validate, "sessions: hold each --measurements file (each placement of --points) out "
                  "in turn, fit every level on the others and score it (docs/calibration.md)")->check(CLI::IsMember({"sessions"}));
  on_run(cmd, command, o, run_calibrate);
}

void add_validate(CLI::App& app, Command& command) {
  auto v = std::make_shared<ValidateOptions>();
  auto* validate = app.add_subcommand("validate", helper_description("validate"));
  add_robot_options(validate, v->robot);
  validate->add_option("--calibration", v->calibration, "Calibrated robot file")->required();
  auto* inputs = validate->add_option_group("inputs");
  inputs->add_option("--measurements", v->measurements, "Held-out measurement file");
  inputs->add_option("--points", v->points, "Held-out contacts at fixed points (CSV q1..qn,point): the spread of each point");
  inputs->add_option("--target-poses", v->target_poses, "With --loop A:B: held-out target poses (docs/trees.md)");
  inputs->require_option(1);
  validate->add_option("--joint", v->joints, "With --target-poses: NAME=VALUE for a joint the file has no column for; repeatable");
  validate->add_option("--distance", v->distances, "With --points: a known distance A,B,VALUE (length unit); repeatable");
  validate->add_option("--format", v->format, "Tracker format file (docs/calibration.md)");
  validate->add_option("--tool-points", v->tool_points, "With a --format of several points per pose: the points calibrate "
                                                        "--tool-points-out wrote");
  auto* frames = validate->add_option("--frames", v->frames, "Sensor frames written by calibrate --frames-out (measurements in that "
                                                            "frame)");
  validate->add_option("--series", v->series, "With --frames: which frame the measurements were taken in (0-based)")
      ->check(CLI::NonNegativeNumber)
      ->needs(frames);
  validate->add_option("--frame", v->frame, "sensor without --frames: register the sensor frame in closed form")
      ->check(CLI::IsMember({"world", "sensor"}));
  validate->add_flag("--json", v->json, "Print one JSON object");
  on_run(validate, command, v, run_validate);
}

}  // namespace

void add_calibration_commands(CLI::App& app, Command& command) {
  add_simulate(app, command);
  add_calibrate(app, command);
  add_validate(app, command);
  add_plan_poses(app, command);
}

}  // namespace kinegen::cli
