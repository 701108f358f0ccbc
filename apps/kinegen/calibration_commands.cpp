// Calibration commands: simulate, calibrate, validate (plan-poses: plan_commands.cpp).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include "cli.hpp"
#include "helper_commands.hpp"
#include "loop_commands.hpp"
#include "arguments.hpp"
#include "tree_commands.hpp"
#include "parameter_options.hpp"
#include "plan_commands.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/report/calibration_runs.hpp"
#include "kinegen/report/simulation.hpp"
#include "kinegen/report/validation.hpp"

namespace kinegen::cli {

namespace {

using kinegen::to_string;

struct SimulateOptions {
  RobotArgument robot;
  std::string truth_out, truth_in, configurations, out;
  int poses = 100;
  double noise = 0, outliers = 0, outlier_size = -1, translation_error = -1, rotation_error_deg = -1, compliance = 0;
  double rotation_noise_deg = -1;  // pose measurements: per rotation coordinate (default: noise / reach)
  Measurement measure = Measurement::Position;
  std::uint64_t seed = 1;
  bool json = false;
  ViewOptions view;                  // --loop: where the camera sees the target
  std::vector<std::string> markers;  // --marker: several points per pose
  double hidden = 0;
  TreeSimulationArguments tree;  // --tree-marker or --tree-tool: a tree's several chains
};
struct CalibrateOptions {
  RobotArgument robot;
  std::vector<std::string> measurements, distances;
  std::string points;
  std::string out, format, frame = "world", frames_out, report, validation;
  std::string points_out;  // --tool-points-out: a format with several points per pose
  CalibrationMethod method = CalibrationMethod::LevenbergMarquardt;
  std::string loss = "none";  // or auto: chosen by holding each file out in turn
  JointTermSet terms = JointTermSet::None;
  PoseWeights pose_weights = PoseWeights::Reach;
  std::string prior;  // empty: the default (relevance with --points and --target-poses)
  std::string target_poses;
  std::vector<std::string> joints;                   // --joint NAME=VALUE with --target-poses
  const CLI::Option* pose_weights_option = nullptr;  // given on the command line (else a loop's default: estimated)
  ParameterOptions parameters;                       // --parameters, --fix
  TreeArguments tree;
  std::string cross_validate;  // --cross-validate sessions
  bool json = false, verbose = false;
};
struct ValidateOptions {
  RobotArgument robot;
  std::string calibration, measurements, format, frames, frame = "world", points, target_poses;
  std::string tool_points;  // --tool-points: a format with several points per pose
  std::vector<std::string> joints;
  std::vector<std::string> distances;
  TreeArguments tree;
  int series = 0;
  bool json = false;
};

int run_simulate(const SimulateOptions& o) {
  if (o.tree.given()) {
    if (o.measure == Measurement::Pose || o.outliers > 0 || o.rotation_noise_deg >= 0 || o.compliance != 0 ||
        !o.configurations.empty() || !o.markers.empty() || o.view.given())
      throw UsageError(
          "--tree-marker, --tree-tool: positions (markers) or contacts, without --measure pose, --outliers, --rotation-noise, "
          "--compliance, --configurations, --marker or view limits");
    return simulate_tree_command(
        o.robot, o.tree,
        {o.out, o.truth_in, o.truth_out, o.poses, o.noise, o.hidden, o.seed, o.translation_error, o.rotation_error_deg, o.json});
  }
  if (o.hidden > 0 && o.markers.empty()) throw UsageError("--hidden: only with --marker or --tree-marker");
  if (o.tree.frame != "world" || !o.tree.points.empty())
    throw UsageError("--frame, --point: only with --tree-marker or --tree-tool");
  const auto robot = load_robot(o.robot);
  const auto& model = robot->model();
  if (o.noise < 0 || !std::isfinite(o.noise)) throw UsageError("--noise must be a non-negative number");
  if (o.outliers < 0 || o.outliers > 1) throw UsageError("--outliers is a fraction between 0 and 1");
  check_output_kind(model, o.truth_out, "--truth-out");
  if (!model.urdf_loop && o.view.given())
    throw UsageError("--fov, --range, --facing, --target-normal, --clearance, --joint, --no-view-limits: only with --loop");
  if (model.urdf_loop && o.measure != Measurement::Pose)
    throw UsageError("simulate --loop: a loop's measurements are target poses: give --measure pose");
  if (o.rotation_noise_deg >= 0 && o.measure != Measurement::Pose) throw UsageError("--rotation-noise: only with --measure pose");
  std::optional<ChainModel> true_arm;
  if (!o.truth_in.empty()) {
    true_arm = model.urdf_loop ? load_urdf_loop(o.truth_in, model.urdf_base, model.urdf_tip) : load_robot_file(o.truth_in);
    check_same_robot(model, *true_arm, o.truth_in);
  }
  report::CampaignSimulation in;
  in.true_arm = true_arm ? &*true_arm : nullptr;
  in.truth_out = o.truth_out, in.out = o.out, in.poses = o.poses, in.seed = o.seed, in.hidden = o.hidden;
  in.translation_error = o.translation_error, in.compliance = o.compliance;
  in.rotation_error = (o.rotation_error_deg < 0 ? 0.15 : o.rotation_error_deg) * M_PI / 180;
  in.options.kind = o.measure, in.options.noise = o.noise, in.options.outlier_fraction = o.outliers,
  in.options.outlier_size = o.outlier_size;
  if (o.rotation_noise_deg >= 0) in.options.rotation_noise = o.rotation_noise_deg * M_PI / 180;
  const bool terms = o.compliance != 0 || (true_arm && !model.urdf_loop && !true_arm->joint_terms.empty());
  if (!o.markers.empty() && (model.urdf_loop || o.measure == Measurement::Pose || o.outliers > 0 || terms)) {
    throw UsageError(
        "--marker: positions of a chain's arm, without --outliers or joint terms (--compliance, a --truth-in file's)");
  }
  for (const std::string& m : o.markers) {
    const std::vector<double> v = parse_numbers(m, 3, "--marker");
    in.markers.emplace_back(v[0], v[1], v[2]);
    check_target_range(in.markers.back(), Eigen::Vector3d::Zero(), model, "--marker");
  }
  if (model.urdf_loop) {
    in.draw_postures = [&](std::mt19937_64& rng) {
      return loop_simulation_postures(o.robot, o.view, o.configurations, o.poses, rng);
    };
  } else if (!o.configurations.empty()) {
    in.configurations = read_configurations(o.configurations, model);
  }
  const report::RunOutput run = report::simulate_campaign(*robot, in);
  for (const auto& w : run.warnings) std::cerr << "warning: " << w << "\n";
  std::cout << (o.json ? run.json.dump(2) + "\n" : run.text);
  return 0;
}

// --distance A,B,VALUE texts as known distances (UsageError naming the bad one).
std::vector<KnownDistance> parse_distances(const std::vector<std::string>& texts) {
  std::vector<KnownDistance> out;
  for (const std::string& t : texts) out.push_back(usage_errors([&] { return parse_known_distance(t); }, "--distance "));
  return out;
}

// What each input of calibrate and validate takes (docs/calibration.md), as data: an option given with an
// input that does not take it is refused, with the option's own message or else the input's.
enum Mode { kLoop = 1, kPoints = 2, kToolPoints = 4, kToolPointsSensor = 8, kSensor = 16, kWorld = 32, kTree = 64 };
struct Rule {
  const char* option;
  int modes;            // the inputs that take it
  const char* message;  // its own message, or nullptr: the input's
  bool first = false;   // its own message even before the input's
};
struct Given {
  const char* option;
  bool given;
};

void check_rules(int mode, const std::vector<Given>& given, const std::vector<Rule>& rules,
                 const std::map<int, const char*>& mode_messages) {
  for (int pass = 0; pass < 3; ++pass) {
    for (const Rule& r : rules) {
      const bool refused = !(r.modes & mode) && std::any_of(given.begin(), given.end(), [&](const Given& g) {
        return g.given && std::string(g.option) == r.option;
      });
      if (!refused) continue;
      if (pass == 0 && r.first) throw UsageError(r.message);
      if (pass == 1 && mode_messages.count(mode)) throw UsageError(mode_messages.at(mode));
      if (pass == 2 && r.message) throw UsageError(r.message);
    }
  }
}

const int kInstrument = kToolPoints | kToolPointsSensor | kSensor | kWorld;
const std::vector<Rule> kCalibrateRules = {
    {"--joint", kLoop | kTree, "--joint: only with --target-poses, --tree-points or --tree-contacts", true},
    {"--distance", kPoints, "--distance: only with --points", true},
    {"--prior", kLoop | kPoints | kTree, "--prior: only with --points or --target-poses (fixed-point and loop calibrations)", true},
    {"--frame", kInstrument | kTree, nullptr},
    {"--format", kInstrument | kTree, nullptr},
    {"--validation", kSensor | kWorld, nullptr},
    {"--method", kSensor | kWorld, nullptr},
    {"--loss", kSensor | kWorld, nullptr},
    {"--terms", kLoop | kPoints | kSensor | kWorld, nullptr},
    {"--pose-weights", kLoop | kInstrument, nullptr},
    {"--report", kLoop | kPoints | kSensor | kWorld | kTree, nullptr},
    {"--tool-points-out", kToolPoints | kToolPointsSensor,
     "--tool-points-out: only with a --format that gives several points per pose (positions)"},
    {"--frames-out", kToolPointsSensor | kSensor, "--frames-out: only with --frame sensor"},
    {"--verbose", kWorld, "--verbose: only with --frame world (the sensor frames' solve lists nothing more)"},
    {"--cross-validate", kPoints | kInstrument, nullptr},
};
const char* const kToolPointsOnly =
    "--format with several points per pose (positions): only with --frame, --frames-out, --pose-weights, "
    "--cross-validate, --out, --tool-points-out and --json (no method, loss, joint terms, report, validation or --verbose yet)";
const std::map<int, const char*> kCalibrateInputs = {
    {kLoop,
     "--target-poses: only with --loop, --joint, --prior, --pose-weights, --terms, --out, --report and --json (no "
     "instrument frame, format, validation, method, loss or distances yet)"},
    {kPoints,
     "--points: only with --distance, --terms, --prior, --out, --report and --json (no instrument frame, format, "
     "validation, method, loss, pose weights or --verbose)"},
    {kToolPoints, kToolPointsOnly},
    {kToolPointsSensor, kToolPointsOnly},
    {kTree, "--tree-points, --tree-contacts: only with --format, --frame, --base, --joint, --prior, --out, --report and --json"},
};

int calibrate_mode(const CalibrateOptions& o, const ChainModel* model) {
  if (!o.target_poses.empty()) return kLoop;
  if (!o.points.empty()) return kPoints;
  if (report::gives_point_series(o.format, *model)) return o.frame == "sensor" ? kToolPointsSensor : kToolPoints;
  return o.frame == "sensor" ? kSensor : kWorld;
}

void check_calibrate_options(const CalibrateOptions& o, int mode) {
  const bool weights = o.pose_weights_option && o.pose_weights_option->count() > 0;
  const std::vector<Given> given = {{"--joint", !o.joints.empty()},
                                    {"--distance", !o.distances.empty()},
                                    {"--prior", !o.prior.empty()},
                                    {"--frame", o.frame != "world"},
                                    {"--format", !o.format.empty()},
                                    {"--validation", !o.validation.empty()},
                                    {"--method", o.method != CalibrationMethod::LevenbergMarquardt},
                                    {"--loss", o.loss != "none"},
                                    {"--terms", o.terms != JointTermSet::None},
                                    {"--pose-weights", weights},
                                    {"--report", !o.report.empty()},
                                    {"--tool-points-out", !o.points_out.empty()},
                                    {"--frames-out", !o.frames_out.empty()},
                                    {"--verbose", o.verbose},
                                    {"--cross-validate", !o.cross_validate.empty()}};
  check_rules(mode, given, kCalibrateRules, kCalibrateInputs);
  if (!o.validation.empty() && o.report.empty()) throw UsageError("--validation: only with --report");
}

int run_calibrate(const CalibrateOptions& o) {
  if (o.tree.given()) {
    check_calibrate_options(o, kTree);
    return tree_command(o.robot, o.tree, o.format, o.frame, o.joints, o.prior, o.out, false, o.json, o.report);
  }
  if (!o.target_poses.empty()) {
    check_calibrate_options(o, kLoop);
    LoopInputs in{o.target_poses, o.joints, o.prior.empty() ? Prior::Relevance : *prior_from_string(o.prior),
                  PoseWeights::Estimated, o.parameters};
    if (o.pose_weights_option && o.pose_weights_option->count() > 0) in.pose_weights = o.pose_weights;
    in.terms = o.terms;
    return calibrate_through_loop(o.robot, in, o.out, o.report, o.json);
  }
  const auto robot = load_robot(o.robot);
  const auto& model = robot->model();
  check_output_kind(model, o.out, "--out");
  const int mode = calibrate_mode(o, &model);
  check_calibrate_options(o, mode);
  CalibrationOptions options = parameter_options(o.parameters);
  options.terms = o.terms;
  if (mode == kPoints) {
    options.prior = o.prior.empty() ? Prior::Relevance : *prior_from_string(o.prior);
    const report::FixedPointCalibration in{o.points,      parse_distances(o.distances), options, o.out, o.report,
                                           "--distance ", !o.cross_validate.empty()};
    return print_run(calibrate_errors([&] { return report::calibrate_fixed_points(*robot, in); }), o.json);
  }
  options.method = o.method;
  options.loss = o.loss == "auto" ? RobustLoss::None : *robust_loss_from_string(o.loss);
  options.pose_weights = o.pose_weights;
  const report::MeasurementCalibration in{
      o.measurements, o.format,     o.validation,     o.frame == "sensor",       options,         o.out, o.report,
      o.frames_out,   o.points_out, "--measurements", !o.cross_validate.empty(), o.loss == "auto"};
  return print_run(calibrate_errors([&] { return report::calibrate_measurements(*robot, in); }), o.json, o.verbose);
}

const std::vector<Rule> kValidateRules = {
    {"--joint", kLoop, "--joint: only with --target-poses", true},
    {"--distance", kPoints, "--distance: only with --points", true},
    {"--frames", kInstrument, nullptr},
    {"--frame", kInstrument, nullptr},
    {"--format", kInstrument, nullptr},
    {"--tool-points", kToolPoints, "--tool-points: only with a --format that gives several points per pose (positions)"},
};
const std::map<int, const char*> kValidateInputs = {
    {kLoop, "--target-poses: only with --loop, --joint, --calibration and --json"},
    {kPoints, "--points: only with --distance and --json"}};

int run_validate(const ValidateOptions& o) {
  if (o.tree.given()) return tree_command(o.robot, o.tree, o.format, o.frame, o.joints, "", o.calibration, true, o.json);
  const std::vector<Given> given = {{"--joint", !o.joints.empty()},  {"--distance", !o.distances.empty()},
                                    {"--frames", !o.frames.empty()}, {"--frame", o.frame != "world"},
                                    {"--format", !o.format.empty()}, {"--tool-points", !o.tool_points.empty()}};
  if (!o.target_poses.empty()) {
    check_rules(kLoop, given, kValidateRules, kValidateInputs);
    return validate_through_loop(o.robot, o.calibration, {o.target_poses, o.joints}, o.json);
  }
  const auto nominal = load_robot(o.robot);
  // A calibrated URDF (ours or another tool's) is read along the robot's chain.
  const auto calibrated = is_urdf_path(o.calibration)
                              ? load_calibration_urdf(nominal->model(), o.calibration, o.robot.base, o.robot.tip)
                              : load_robot(RobotArgument{o.calibration, "", "", ""});
  check_same_robot(nominal->model(), calibrated->model(), o.calibration);
  const int mode = !o.points.empty() ? kPoints : report::gives_point_series(o.format, nominal->model()) ? kToolPoints : kWorld;
  check_rules(mode, given, kValidateRules, kValidateInputs);
  if (mode == kPoints) {
    const auto v = usage_errors(
        [&] { return report::validate_fixed_points(*nominal, *calibrated, o.points, parse_distances(o.distances), "--distance "); },
        "");
    std::cout << (o.json ? report::fixed_point_validation_json(v).dump(2) + "\n" : report::fixed_point_validation_text(v));
    return 0;
  }
  if (mode == kToolPoints && o.tool_points.empty()) {
    throw UsageError(
        "a --format with several points per pose (positions): give --tool-points (written by calibrate --tool-points-out)");
  }
  const report::MeasurementValidation in{o.measurements,      o.format,        o.frames, o.tool_points, o.calibration, o.series,
                                         o.frame == "sensor", "--measurements"};
  const report::ValidationSummary s = usage_errors([&] { return report::validate_measurements(*nominal, *calibrated, in); }, "",
                                                   "", {{"series", "--series"}, {"tool_points", "--tool-points"}});
  if (o.json) {
    std::cout << report::validation_json(s).dump(2) << "\n";
    return 0;
  }
  for (const auto& n : s.notes) std::cerr << "note: " << n << "\n";
  std::cout << report::validation_text(s);
  return 0;
}

void add_simulate(CLI::App& app, Command& command) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", helper_description("simulate"));
  add_robot_options(cmd, o->robot);
  auto* poses = cmd->add_option("--poses", o->poses, "Number of random configurations inside the limits")
                    ->check(CLI::Range(1, limits::kMaxCount));
  cmd->add_option("--configurations", o->configurations, "CSV of configurations to use instead (q1..qn)")->excludes(poses);
  cmd->add_option("--noise", o->noise, "Gaussian measurement noise per coordinate (length unit)")->required()->check(finite_in(0, 1e6));
  auto* outliers = cmd->add_option("--outliers", o->outliers, "Fraction of gross outliers")->check(finite_in(0, 1));
  cmd->add_option("--outlier-size", o->outlier_size, "With --outliers: outlier size per coordinate (default 10 x noise)")
      ->check(finite_in(0, 1e6))
      ->needs(outliers);
  cmd->add_option("--measure", o->measure, "position or pose")->transform(words_of({Measurement::Position, Measurement::Pose}));
  cmd->add_option("--rotation-noise", o->rotation_noise_deg,
                  "With --measure pose: Gaussian rotation noise per coordinate, degrees "
                  "(default: the noise over the reach)")
      ->check(finite_in(0, 45));
  cmd->add_option("--seed", o->seed, "Random seed");
  auto* translation = cmd->add_option("--translation-error", o->translation_error,
                                      "True error sigma per frame (default 5e-4 x reach; a tree's joints: 1 mm)")
                          ->check(finite_in(0, 1e6));
  auto* rotation = cmd->add_option("--rotation-error", o->rotation_error_deg,
                                   "True rotation error sigma per frame, degrees (default 0.15; a tree's joints: 0.25)")
                       ->check(finite_in(0, 180));
  auto* compliance = cmd->add_option("--compliance", o->compliance,
                                     "The true arm sags: joint compliance under gravity, the "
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
  cmd->add_option("--marker", o->markers,
                  "Several points per pose: a marker X,Y,Z on the last link (its frame, "
                  "length unit); repeatable. Columns x1,y1,z1, ... (docs/calibration.md)");
  cmd->add_option("--hidden", o->hidden,
                  "With --marker or --tree-marker: the fraction of rows that miss each marker (empty cells)")
      ->check(finite_in(0, 0.9));
  add_tree_simulation_options(cmd, o->tree);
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
  inputs->add_option("--points", o->points,
                     "No instrument: contacts at fixed points of unknown position, CSV q1..qn,point "
                     "(docs/calibration.md)");
  inputs->add_option("--target-poses", o->target_poses,
                     "With --loop A:B: a camera on link A saw a target on link B, CSV of URDF "
                     "joint names then x,y,z,qx,qy,qz,qw (metres; docs/trees.md)");
  add_tree_options(inputs, o->tree);
  inputs->require_option(1);
  cmd->add_option("--joint", o->joints,
                  "With --target-poses: NAME=VALUE for a joint of the loop the file has no column for; repeatable");
  cmd->add_option("--distance", o->distances,
                  "With --points: a known distance A,B,VALUE between two points (length unit); "
                  "repeatable");
  cmd->add_option("--format", o->format, "Tracker format file (columns by name, delimiter, units; docs/calibration.md)");
  cmd->add_option("--frame", o->frame,
                  "world: measured in the robot's world frame; sensor: in the instrument's own "
                  "frame, one frame per file, identified with the arm")
      ->check(CLI::IsMember({"world", "sensor"}));
  as_output(cmd->add_option("--frames-out", o->frames_out, "With --frame sensor: write the identified sensor frames here"));
  as_output(cmd->add_option("--tool-points-out", o->points_out,
                            "With a --format of several points per pose: write each point on the "
                            "last link here (validate --tool-points)"));
  cmd->add_option("--method", o->method, "linear (iterated linear least squares) or lm (Levenberg-Marquardt, Ceres)")
      ->transform(words_of({CalibrationMethod::Linear, CalibrationMethod::LevenbergMarquardt}));
  cmd->add_option("--loss", o->loss,
                  "Robust loss for lm: none, huber, cauchy, or auto (with several --measurements files: each held out in "
                  "turn, the loss with the lowest held-out RMS)")
      ->check(CLI::IsMember({"none", "huber", "cauchy", "auto"}));
  as_output(cmd->add_option("--out", o->out, "Write the calibrated robot file"));
  cmd->add_option("--terms", o->terms,
                  "Non-geometric joint terms: none, compliance, harmonics, all, or auto (k-fold "
                  "cross-validation keeps those that help)")
      ->transform(words_of(
          {JointTermSet::None, JointTermSet::Compliance, JointTermSet::Harmonics, JointTermSet::All, JointTermSet::Auto}));
  cmd->add_option("--prior", o->prior,
                  "With --points or --target-poses: relevance (the default: a prior the fit data choose "
                  "holds the parameters they barely determine at nominal) or none (least squares)")
      ->check(CLI::IsMember({to_string(Prior::None), to_string(Prior::Relevance)}));
  o->pose_weights_option = cmd->add_option("--pose-weights", o->pose_weights,
                                           "Pose measurements without sigma columns: reach (1 rad weighs like the "
                                           "reach) or estimated (position and rotation rows by their residual levels; "
                                           "the default with --target-poses)")
                               ->transform(words_of({PoseWeights::Reach, PoseWeights::Estimated}));
  as_output(cmd->add_option("--report", o->report,
                            "Write report.html and report.json (plots, parameters, correlations, ISO 9283) here"));
  cmd->add_option("--validation", o->validation, "With --report: held-out measurements (same format and frame)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_flag("--verbose", o->verbose, "Every poorly observable parameter, not only their summary (the JSON has them all)");
  add_parameter_options(cmd, o->parameters);
  cmd->add_option("--cross-validate", o->cross_validate,
                  "sessions: hold each --measurements file (each placement of --points) out "
                  "in turn, fit every level on the others and score it (docs/calibration.md)")
      ->check(CLI::IsMember({"sessions"}));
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
  add_tree_options(inputs, v->tree);
  inputs->require_option(1);
  validate->add_option("--joint", v->joints, "With --target-poses: NAME=VALUE for a joint the file has no column for; repeatable");
  validate->add_option("--distance", v->distances, "With --points: a known distance A,B,VALUE (length unit); repeatable");
  validate->add_option("--format", v->format, "Tracker format file (docs/calibration.md)");
  validate->add_option("--tool-points", v->tool_points,
                       "With a --format of several points per pose: the points calibrate "
                       "--tool-points-out wrote");
  auto* frames = validate->add_option("--frames", v->frames,
                                      "Sensor frames written by calibrate --frames-out (measurements in that "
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
