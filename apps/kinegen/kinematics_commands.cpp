// Kinematics commands: robots, fk, jacobian (and their batch files), check, model, ik (the fast
// `kinegen` executable: no Ceres, OpenCV or GiNaC); the answers are the library's (io, ik, identification).
#include <fmt/format.h>

#include <iostream>

#include "arguments.hpp"
#include "cli.hpp"
#include "cli_choices.hpp"
#include "helper_commands.hpp"
#include "kinegen/check/c_target.hpp"
#include "kinegen/check/check_output.hpp"
#include "kinegen/check/robot_file_check.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/identification/model_report.hpp"
#include "kinegen/ik/check_ik.hpp"
#include "kinegen/ik/closed_form.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/ik/ik_output.hpp"
#include "kinegen/ik/turns.hpp"
#include "kinegen/io/batch_file.hpp"
#include "kinegen/io/kinematics_output.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/registry/compiled_robot.hpp"

namespace kinegen::cli {

namespace {

struct RobotsOptions {
  bool json = false;
};
struct JointsOptions {  // fk, jacobian
  RobotArgument robot;
  std::string q, configurations, out;
  bool degrees = false, json = false;
};
struct CheckOptions {
  RobotArgument robot;
  std::string target = "cpp", scalar = "double";
  int samples = 0;  // 1000 for the C++ code, 10 000 for the C target
  std::uint64_t seed = 1;
  bool json = false;
};
struct ModelOptions {
  RobotArgument robot;
  std::string measure = "position";  // identification/model_report.hpp: kModelMeasurementWords
  bool json = false;
};
struct IkCommandOptions {
  RobotArgument robot;
  std::string xyz, rpy, matrix, calibration, current, weights, poses, out;
  std::optional<double> free_value;
  int free_joint = 0, scan = 0;  // free_joint 1-based (0: the robot file's or the chosen one)
  bool position_only = false, all_turns = false, json = false;
};

// A batch's CSV (io/batch_file.hpp) to --out, or to standard output when none.
void emit(const std::string& text, const std::string& out) {
  if (out.empty()) {
    std::cout << text;
  } else {
    write_file_atomically(out, text);
  }
}

// --configurations FILE's rows, with a warning on stderr for those outside the joint limits (as --q warns for one).
std::vector<Eigen::VectorXd> configurations_of(const ChainModel& model, const std::string& file) {
  auto rows = read_configurations(file, model);
  if (const std::string w = outside_limits_warning(model, rows, file); !w.empty()) std::cerr << "warning: " << w << "\n";
  return rows;
}

int run_fk(const JointsOptions& o) {
  const auto robot = load_robot(o.robot);
  if (!o.configurations.empty()) {
    emit(fk_batch_text(*robot, configurations_of(robot->model(), o.configurations)), o.out);
    return 0;
  }
  const Eigen::VectorXd q = parse_joints(o.q, robot->model(), o.degrees);
  std::cout << (o.json ? fk_json(*robot, q) : fk_text(*robot, q));
  return 0;
}

int run_jacobian(const JointsOptions& o) {
  const auto robot = load_robot(o.robot);
  if (!o.configurations.empty()) {
    emit(jacobian_batch_text(*robot, configurations_of(robot->model(), o.configurations)), o.out);
    return 0;
  }
  const Eigen::VectorXd q = parse_joints(o.q, robot->model(), o.degrees);
  std::cout << (o.json ? jacobian_json(*robot, q) : jacobian_text(*robot, q));
  return 0;
}

// --poses FILE (header x,y,z,roll,pitch,yaw) -> --out: the chosen solution per row, every target checked before any is solved.
int run_ik_batch(const Robot& robot, const IkCommandOptions& o, const IkOptions& options,
                 const std::optional<Eigen::VectorXd>& errors) {
  const auto rows = read_ik_targets(o.poses);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    check_target_range(rows[r].head<3>(), rows[r].tail<3>(), robot.model(), fmt::format("{} line {}", o.poses, r + 2));
  }
  int unreachable = 0;
  emit(ik_batch_text(robot, rows, options, errors, &unreachable), o.out);
  if (unreachable) std::cerr << "kinegen ik: " << unreachable << " of " << rows.size() << " targets unreachable\n";
  return 0;
}

int run_model(const ModelOptions& o) {
  const auto robot = load_robot(o.robot);
  const ModelReport report = analyze_model(robot->model(), *model_measurement_from_string(o.measure));
  std::optional<ModelLoop> loop;
  TreeModel tree;
  TreeChain chain;
  if (!o.robot.loop.empty()) {  // its way, what it does not see, and what each error frame is in the tree
    const auto [a, b] = loop_links(o.robot);
    tree = load_urdf_tree(o.robot.file);
    chain = tree_chain(tree, a, b);
    loop.emplace(ModelLoop{tree, chain});
  }
  std::cout << (o.json ? model_report_json(robot->model(), report, loop) : model_report_text(robot->model(), report, loop));
  return 0;
}

// This kinegen's CMake package: installed beside the executable, or the build tree's.
std::string package_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string dir = find_package_dir(exe.parent_path().parent_path());
  if (dir.empty()) {
    throw UsageError("kinegen check FILE: kinegen's CMake package (kinegenConfig.cmake) is not installed beside " + exe.string() +
                     " (Debian: libkinegen-dev)");
  }
  return dir;
}

// A compiled-in robot is checked here; any other robot file is generated and
// compiled into a temporary checker with the system compiler (check/robot_file_check.hpp).
int run_check(const CheckOptions& o) {
  if (o.target != "cpp" && o.target != "c") {
    throw UsageError("--target " + o.target +
                     ": kinegen check checks the targets cpp and c (cpp-standalone is the C target's "
                     "code in one C++ header)");
  }
  if (o.scalar != "double" && o.scalar != "float") throw UsageError("--scalar " + o.scalar + ": expected double or float");
  if (o.target == "c") {
    const auto robot = load_robot(o.robot);
    const CTargetReport report = check_c_target(*robot, {helper_executable("kinegen-generate"), o.robot.base, o.robot.tip},
                                                o.scalar == "float", o.samples ? o.samples : 10000, o.seed);
    const char* unit = to_string(robot->model().length_unit);
    std::cout << (o.json ? c_target_json(report, unit) : c_target_text(report, unit));
    return report.pass ? 0 : 1;
  }
  if (o.scalar != "double") throw UsageError("--scalar float: the C++ code is templated on its scalar; it takes --target c");
  const int samples = o.samples ? o.samples : 1000;
  const auto robot = load_robot(o.robot);
  // --loop A:B: the loop's links as the chain's ends (kinegen_add_robot's LOOP A B).
  const bool loop = !o.robot.loop.empty();
  const auto [base, tip] = loop ? loop_links(o.robot) : std::pair{o.robot.base, o.robot.tip};
  CheckReport report = std::string(robot->backend()) == "generated"
                           ? check_against_reference(*robot, samples, o.seed)
                           : check_robot_file(o.robot.file, base, tip, loop, samples, o.seed, package_dir());
  if (std::string(robot->backend()) == "generated") {  // the checker program adds it for other files
    report.functions.push_back(check_ik(*robot, samples, o.seed));
    report.pass = report.pass && report.functions.back().pass;
  }
  const char* unit = to_string(robot->model().length_unit);
  std::cout << (o.json ? check_report_output_json(report, unit) : check_report_text(report, unit));
  return report.pass ? 0 : 1;
}

IkOptions ik_options(const IkCommandOptions& o, const ChainModel& model) {
  IkOptions options;
  options.position_only = o.position_only;
  if (!o.current.empty()) options.current = parse_joints(o.current, model, false, "--current");
  if (!o.weights.empty()) {
    const std::vector<double> w = parse_numbers(o.weights, model.dof(), "--weights");
    options.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), model.dof());
  }
  options.free_value = o.free_value;
  options.free_joint = o.free_joint - 1;
  return options;
}

// --all-turns: every 2 pi copy within the limits, of a complete (closed-form) solution set only.
IkResult every_turn(const Robot& robot, const Eigen::Isometry3d& target, const IkResult& result, bool position_only,
                    const std::optional<Eigen::VectorXd>& errors) {
  if (result.method != IkSolveMethod::Analytic) {
    throw UsageError(
        fmt::format("--all-turns needs the complete solution set of a closed form; {} was solved by the "
                    "numeric search, which finds some solutions, not all{}",
                    robot.model().name, result.note.empty() ? "" : " (" + result.note + ")"));
  }
  return usage_errors([&] { return all_turns(robot, target, result, position_only, errors); }, "--all-turns: ");
}

// The target of --matrix or --xyz/--rpy, checked.
Eigen::Isometry3d ik_target(const IkCommandOptions& o, const ChainModel& model) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  if (!o.matrix.empty()) {
    const std::vector<double> m = parse_numbers(o.matrix, 12, "--matrix");
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) target.linear()(r, c) = m[4 * r + c];
      target.translation()[r] = m[4 * r + 3];
    }
    check_target_range(target.translation(), Eigen::Vector3d::Zero(), model, "--matrix");
    if ((target.linear().transpose() * target.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        target.linear().determinant() < 0) {
      throw UsageError("--matrix: the 3 x 3 block is not a rotation (orthonormal, determinant +1) within 1e-6");
    }
    return target;
  }
  if (o.xyz.empty()) throw UsageError("give the target as --xyz x,y,z [--rpy r,p,y] or as --matrix m11,...,m34");
  const std::vector<double> p = parse_numbers(o.xyz, 3, "--xyz");
  std::vector<double> a = {0, 0, 0};
  if (!o.rpy.empty()) a = parse_numbers(o.rpy, 3, "--rpy");
  else if (!o.position_only) throw UsageError("--rpy is required unless --position-only");
  check_target_range({p[0], p[1], p[2]}, {a[0], a[1], a[2]}, model, o.rpy.empty() ? "--xyz" : "--xyz/--rpy");
  return xyz_rpy(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector3d(a[0], a[1], a[2]));
}

// IkOptions::validate in the CLI's words.
void check_ik_options(const IkOptions& options, const ChainModel& model) {
  if (std::string why; !options.validate(model, &why)) {
    throw option_error(
        std::invalid_argument(why),
        {{"weights", "--weights"}, {"current", "--current"}, {"free_value", "--free"}, {"free_joint", "--free-joint"}});
  }
}

// The rules of the CLI's own options (--scan, --all-turns; --free-joint counted from 1), before IkOptions::validate.
void check_ik_request(const IkCommandOptions& o, const ChainModel& model) {
  if ((o.free_value || o.scan) && model.dof() != 7) {
    throw UsageError(fmt::format("--free and --scan are for 7-joint arms; {} has {} joints", model.name, model.dof()));
  }
  if (o.free_joint > model.dof()) throw UsageError(fmt::format("--free-joint: {} has joints 1 to {}", model.name, model.dof()));
  if (o.scan && o.position_only) {
    throw UsageError(
        "--scan needs a full pose (it holds the free joint and solves the other six in closed form), not "
        "--position-only");
  }
  if (o.all_turns && model.dof() == 7 && !o.free_value && !o.scan) {
    throw UsageError(
        fmt::format("--all-turns: {} has 7 joints, so a pose has infinitely many solutions; hold the free "
                    "joint with --free VALUE (or --scan N)",
                    model.name));
  }
}

int run_ik(const IkCommandOptions& o) {
  auto robot = load_robot(o.robot);
  const Eigen::VectorXd eps = apply_calibration(robot, o.calibration);
  // A calibration file's errors: the calibrated arm itself is solved (its
  // nominal structure's closed form polished on it, ClosedFormIk).
  if (eps.any() && robot->model().joint_terms.empty()) {
    ChainModel calibrated = robot->model();
    apply_errors(calibrated, eps);
    robot = numeric_robot(std::move(calibrated));
  }
  const auto& model = robot->model();
  const IkOptions options = ik_options(o, model);
  if (!o.poses.empty()) {
    std::optional<Eigen::VectorXd> errors;
    if (eps.any() && !model.joint_terms.empty()) errors = eps;
    check_ik_options(options, model);
    return run_ik_batch(*robot, o, options, errors);
  }
  const Eigen::Isometry3d target = ik_target(o, model);
  check_ik_request(o, model);
  check_ik_options(options, model);
  // --scan: every solution at that many values of a 7-joint arm's free joint.
  IkResult result = o.scan ? usage_errors([&] { return scan_free_joint(*robot, target, o.scan, options); }, "", "",
                                          {{"scan_free_joint", "--scan"}})
                           : solve_ik(*robot, target, options);
  const std::string refined_for = eps.any() ? o.calibration : "";
  const bool terms = eps.any() && !model.joint_terms.empty();  // the old refinement: an arm with joint terms
  if (terms && result.reachable) result = refine_for_errors(*robot, eps, target, result, options);
  if (o.all_turns) result = every_turn(*robot, target, result, o.position_only, terms ? std::optional(eps) : std::nullopt);
  const int chosen = choose_solution(model, result, options.current, options.weights);
  std::cout << (o.json ? ik_result_json(model, result, chosen, refined_for, o.all_turns)
                       : ik_result_text(model, result, chosen, refined_for));
  return result.reachable ? 0 : 1;
}

int run_robots(const RobotsOptions& o) {
  json list = json::array();
  for (const std::string& name : compiled_robot_names()) {
    const auto robot = load_robot(name);
    const auto& m = robot->model();
    list.push_back(
        {{"name", name}, {"dof", m.dof()}, {"source", m.source_path}, {"description", m.description}, {"units", units_json(m)}});
    if (!o.json) {
      std::cout << fmt::format("{:<10} {} joints  {:<8} {:<20} {}\n", name, m.dof(),
                               m.convention ? to_string(*m.convention) : "chain", m.source_path, m.description);
    }
  }
  if (o.json) std::cout << json{{"robots", list}, {"build", build_json()}}.dump(2) << "\n";
  return 0;
}

// ik: its target forms (one at a time), the chooser's inputs and the free joint of a 7-joint arm.
void add_ik_command(CLI::App& app, Command& command) {
  auto ik = std::make_shared<IkCommandOptions>();
  auto* ik_cmd = app.add_subcommand("ik", "Inverse kinematics: every solution, flags, residuals and the chosen one");
  add_robot_options(ik_cmd, ik->robot);
  auto* xyz = ik_cmd->add_option("--xyz", ik->xyz, "Target position x,y,z (length unit)");
  auto* rpy = ik_cmd->add_option("--rpy", ik->rpy, "Target orientation roll,pitch,yaw (rad; fixed axes x, y, z as in URDF)");
  auto* matrix = ik_cmd->add_option("--matrix", ik->matrix, "Target as the 3 x 4 [R | p], row by row");
  ik_cmd->add_option("--calibration", ik->calibration, "Calibrated robot file: refine the solutions for the real arm");
  ik_cmd->add_option("--current", ik->current,
                     "Current joint values q1,...,qn (rad): each solution at its turn nearest "
                     "them, and the nearest solution chosen");
  ik_cmd->add_option("--weights", ik->weights,
                     "Per-joint weights w1,...,wn of the chooser's distance to --current "
                     "(sqrt(sum w dq^2); default all 1)");
  auto* all_turns = ik_cmd->add_flag("--all-turns", ik->all_turns, "Every 2 pi copy of every solution within the joint limits");
  ik_cmd->add_flag("--position-only", ik->position_only, "Orientation free");
  auto* poses =
      ik_cmd->add_option("--poses", ik->poses, "CSV of targets (header x,y,z,roll,pitch,yaw): the chosen solution per row");
  // One target form at a time: a second one would silently lose.
  matrix->excludes(xyz)->excludes(rpy)->excludes(poses);
  poses->excludes(xyz)->excludes(rpy)->excludes(all_turns);  // a batch writes one chosen solution per row
  as_output(ik_cmd->add_option("--out", ik->out, "With --poses: the CSV to write (default: standard output)"))->needs(poses);
  auto* free = ik_cmd
                   ->add_option("--free", ik->free_value,
                                "7-joint arms: hold the free joint at this value (rad), solve the rest in "
                                "closed form")
                   ->check(finite_in(-limits::kMaxAngle, limits::kMaxAngle));  // as every joint value
  ik_cmd
      ->add_option("--free-joint", ik->free_joint,
                   "7-joint arms: the free joint, 1-7 (default: the robot file's ik.free_joint, "
                   "else the one leaving the simplest closed form)")
      ->check(CLI::Range(1, 7));
  ik_cmd->add_option("--scan", ik->scan, "7-joint arms: solve at this many free-joint values across its limits")
      ->check(CLI::Range(1, 100000))
      ->excludes(free);  // one or the other: the held value, or values across the limits
  ik_cmd->add_flag("--json", ik->json, "Print one JSON object");
  on_run(ik_cmd, command, ik, run_ik);
}

}  // namespace

void add_kinematics_commands(CLI::App& app, Command& command) {
  auto robots = std::make_shared<RobotsOptions>();
  auto* robots_cmd = app.add_subcommand("robots", "List the compiled-in robots");
  robots_cmd->add_flag("--json", robots->json, "Print one JSON object");
  on_run(robots_cmd, command, robots, run_robots);

  for (const auto& [name, help, run] :
       {std::tuple{"fk", "Forward kinematics: tool pose in the world frame", &run_fk},
        std::tuple{"jacobian", "Geometric Jacobian of the tool point in the world frame", &run_jacobian}}) {
    auto o = std::make_shared<JointsOptions>();
    auto* cmd = app.add_subcommand(name, help);
    add_robot_options(cmd, o->robot);
    auto* input = cmd->add_option_group("joint values");
    auto* q = input->add_option("--q", o->q, "Joint values q1,...,qn (radians; the file's length unit for prismatic)");
    auto* batch =
        input->add_option("--configurations", o->configurations, "CSV of configurations (header q1..qn): one row out per row in");
    input->require_option(1);
    // Options that would do nothing are refused: --out writes a batch, --deg reads --q.
    as_output(cmd->add_option("--out", o->out, "With --configurations: the CSV to write (default: standard output)"))->needs(batch);
    cmd->add_flag("--deg", o->degrees, "Revolute joint values of --q are in degrees")->needs(q);
    cmd->add_flag("--json", o->json, "Print one JSON object");
    on_run(cmd, command, o, run);
  }

  auto check = std::make_shared<CheckOptions>();
  auto* check_cmd = app.add_subcommand("check", "Compare generated code with the numeric reference");
  add_robot_options(check_cmd, check->robot);
  check_cmd->add_option("--target", check->target,
                        "The code to check: cpp (default; the Eigen header) or c (generated, compiled with the system C "
                        "compiler as strict C99, and loaded)");
  check_cmd->add_option("--scalar", check->scalar, "With --target c: double (default) or float (the accuracy of float)");
  check_cmd->add_option("--samples", check->samples, "Random configurations inside the limits (default 1000; --target c: 10000)")
      ->check(CLI::Range(1, limits::kMaxCount));
  check_cmd->add_option("--seed", check->seed, "Random seed");
  check_cmd->add_flag("--json", check->json, "Print one JSON object");
  on_run(check_cmd, command, check, run_check);

  auto model = std::make_shared<ModelOptions>();
  auto* model_cmd = app.add_subcommand("model", "Error model: which parameters a measurement can identify, and why");
  add_robot_options(model_cmd, model->robot);
  model_cmd
      ->add_option("--measure", model->measure,
                   "position, pose, points (the tool held at fixed points of unknown "
                   "position, a known distance between two) or cameras (a camera on the "
                   "tool sees a fixed board; the tool touches it) or features (a stereo "
                   "pair on the tool sees natural features of unknown position)")
      ->check(one_of(kModelMeasurementWords));
  model_cmd->add_flag("--json", model->json, "Print one JSON object");
  on_run(model_cmd, command, model, run_model);

  add_ik_command(app, command);
}

}  // namespace kinegen::cli
