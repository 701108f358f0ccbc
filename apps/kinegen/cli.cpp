#include "cli.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "arguments.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/core/internal/interrupt_cleanup.hpp"
#include "kinegen/core/value_checks.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/codegen/isa.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/registry/registry.hpp"

namespace kinegen::cli {

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "must be finite, got " + text;
        if (v < lo || v > hi) return fmt::format("must be between {} and {}, got {}", lo, hi, text);
        return "";
      },
      fmt::format("NUMBER in [{}, {}]", lo, hi));
}

// The instruction level this file was compiled for (that of the whole build
// but the batch kernels): baseline x86-64 unless KINEGEN_NATIVE or CXXFLAGS say otherwise.
constexpr const char* kBuiltFor =
#if defined(__AVX512F__)
    "x86-64-v4 (AVX-512)";
#elif defined(__AVX2__)
    "x86-64-v3 (AVX2)";
#elif defined(__SSE4_2__)
    "x86-64-v2 (SSE4.2)";
#else
    "x86-64 (SSE2, any x86-64 CPU)";
#endif

json build_json() {
  const IsaLevel level = batch_isa_level();
  json j = {{"version", KINEGEN_VERSION},
            {"built_for", kBuiltFor},
            {"cpu", to_string(cpu_isa_level())},
            {"batch_kernels", to_string(level)},
            {"batch_width", batch_width(level)}};
  if (!isa_level_note().empty()) j["batch_note"] = isa_level_note();
  return j;
}

std::string version_text() {
  const json b = build_json();
  std::string text = fmt::format("kinegen {}\nbuilt for: {}\nCPU: {}\nbatch kernels: {} ({} configurations per call)\n",
                                 b["version"].get<std::string>(), b["built_for"].get<std::string>(), b["cpu"].get<std::string>(),
                                 b["batch_kernels"].get<std::string>(), b["batch_width"].get<int>());
  if (b.contains("batch_note")) text += "note: " + b["batch_note"].get<std::string>() + "\n";
  return text;
}

json units_json(const ChainModel& model) { return {{"length", to_string(model.length_unit)}, {"angle", "rad"}}; }

Eigen::VectorXd parse_joints(const std::string& text, const ChainModel& model, bool degrees, const std::string& option) {
  const std::vector<double> values = parse_numbers(text, -1, option, true);  // NaN: the joint's own message
  if (static_cast<int>(values.size()) != model.dof()) {
    throw UsageError(fmt::format("{}: robot '{}' has {} joints, got {} values", option, model.name, model.dof(), values.size()));
  }
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const bool revolute = model.joints[i].type == JointType::Revolute;
    q[i] = degrees && revolute ? values[i] * M_PI / 180.0 : values[i];
    const std::string problem = joint_value_problem(model, i, q[i]);
    if (!problem.empty()) throw UsageError(fmt::format("{}: {} {}, got {}", option, joint_label(model, i), problem, values[i]));
    if (q[i] < model.joints[i].lower || q[i] > model.joints[i].upper) {
      const bool deg = degrees && revolute;  // in the unit the value was given in
      const double to = deg ? 180.0 / M_PI : 1.0;
      std::cerr << fmt::format("warning: joint {} ({}) = {:.6g} {} is outside its limits [{:.6g}, {:.6g}]\n", i + 1,
                               model.joints[i].name, q[i] * to,
                               deg        ? "deg"
                               : revolute ? "rad"
                                          : to_string(model.length_unit),
                               model.joints[i].lower * to, model.joints[i].upper * to);
    }
  }
  return q;
}

void check_target_range(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy, const ChainModel& model, const std::string& where) {
  const std::string problem = target_problem(model, xyz, rpy);
  if (!problem.empty()) throw UsageError(where + ": " + problem);
}

// The calibrated (or true) arm in `file` must be `model` plus errors.
void check_same_robot(const ChainModel& model, const ChainModel& other, const std::string& file) {
  const std::string problem = nominal_mismatch(model, other);
  if (!problem.empty()) throw UsageError(fmt::format("{} is not a calibration of robot '{}': {}", file, model.name, problem));
  if (other.nominal_hash.empty()) {
    std::cerr << fmt::format(
        "warning: {} does not say which nominal arm it was identified on (no kinegen nominal_hash); "
        "only its name, units and joints were compared with '{}'\n",
        file, model.name);
  }
}

void check_output_kind(const ChainModel& model, const std::string& out, const char* option) {
  const bool urdf_out = is_urdf_path(out);
  if (!out.empty() && !model.urdf_tip.empty() && !urdf_out) {
    throw UsageError(std::string(option) + ": robot '" + model.name +
                     "' comes from a URDF, so its calibrated file is a URDF: name it *.urdf, not '" + out + "'");
  }
  if (!out.empty() && model.urdf_tip.empty() && urdf_out) {
    throw UsageError(std::string(option) + ": robot '" + model.name +
                     "' comes from a YAML file, so its calibrated file is YAML "
                     "(every command reads a *.urdf file as a URDF): name it *.yaml, not '" +
                     out + "'");
  }
}

void add_robot_options(CLI::App* command, RobotArgument& robot) {
  command->add_option("ROBOT", robot.file, "Compiled-in robot name or robot file (YAML or URDF)")->required();
  command->add_option("--base", robot.base, "URDF: the chain's base link (default: the file's <kinegen base>)");
  command->add_option("--tip", robot.tip, "URDF: the chain's tip link (default: the file's <kinegen tip>)");
  command->add_option("--loop", robot.loop,
                      "URDF tree: the loop A:B instead of a chain, link B in link A's frame through their common ancestor "
                      "(a head camera A and a board B in the hand; docs/trees.md)");
}

std::pair<std::string, std::string> loop_links(const RobotArgument& robot) {
  const std::size_t colon = robot.loop.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == robot.loop.size() ||
      robot.loop.find(':', colon + 1) != std::string::npos) {
    throw UsageError("--loop '" + robot.loop + "': expected two link names A:B (link B seen from link A)");
  }
  if (!robot.base.empty() || !robot.tip.empty())
    throw UsageError("--loop names the way itself: give it without --base and --tip");
  return {robot.loop.substr(0, colon), robot.loop.substr(colon + 1)};
}

std::map<std::string, double> held_joints(const std::vector<std::string>& given) {
  std::map<std::string, double> held;
  for (const std::string& text : given) {
    const auto [name, value] = usage_errors([&] { return parse_joint_value(text); }, "");
    if (!held.emplace(name, value).second) throw UsageError("--joint " + name + ": given twice");
  }
  return held;
}

std::unique_ptr<Robot> load_robot(const RobotArgument& robot) {
  if (!robot.loop.empty()) {
    const auto [a, b] = loop_links(robot);
    return kinegen::load_robot(robot.file, a, b, true);
  }
  try {
    return kinegen::load_robot(robot.file, robot.base, robot.tip);  // base/tip for a file that is not a URDF: refused there
  } catch (const RobotFileError& e) {
    // The library names the chain's links by its arguments (base, tip); here they are options.
    if (e.key() == "base" || e.key() == "tip") throw RobotFileError(e.file(), e.line(), e.column(), "--" + e.key(), e.reason());
    if (e.key() == "base/tip") throw RobotFileError(e.file(), e.line(), e.column(), "--base/--tip", e.reason());
    if (e.key() == "kinegen" && e.reason().rfind("name the chain", 0) == 0) {
      throw RobotFileError(e.file(), e.line(), e.column(), e.key(),
                           "name the chain: --base LINK --tip LINK (or a <kinegen "
                           "base=\"...\" tip=\"...\"/> element)");
    }
    throw;
  }
}

std::unique_ptr<Robot> load_calibration_urdf(const ChainModel& nominal, const std::string& calibration, const std::string& base,
                                             const std::string& tip) {
  try {
    return kinegen::load_robot(calibration, base, tip, nominal.urdf_loop);  // along the nominal's chain or loop
  } catch (const RobotFileError& e) {
    // The robot's chain links are not in that file: another arm's calibration (not a bad --base or --tip).
    if ((e.key() != "base" && e.key() != "tip") || (base.empty() && tip.empty())) throw;
    throw UsageError(
        fmt::format("{} is not a calibration of robot '{}': it has no link named '{}' ({}'s chain runs from '{}' "
                    "to '{}')",
                    calibration, nominal.name, e.key() == "tip" ? tip : base, nominal.name, nominal.urdf_base, nominal.urdf_tip));
  }
}

UsageError option_error(const std::exception& e, std::initializer_list<std::pair<const char*, const char*>> options) {
  const std::string what = e.what();
  for (const auto& [argument, option] : options) {
    const std::string prefix = std::string(argument) + ": ";
    if (what.rfind(prefix, 0) == 0) return UsageError(option + (": " + what.substr(prefix.size())));
  }
  return UsageError(what);
}

Eigen::VectorXd apply_calibration(std::unique_ptr<Robot>& robot, const std::string& calibration, ChainModel* model) {
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(error_parameter_count(robot->model().dof()));
  if (calibration.empty()) return eps;
  // A calibrated URDF holds the identified geometry itself (no error entries):
  // the robot becomes that file's chain, read along the robot's base and tip.
  const bool urdf = is_urdf_path(calibration);
  if (urdf) {
    auto calibrated = load_calibration_urdf(robot->model(), calibration, robot->model().urdf_base, robot->model().urdf_tip);
    check_same_robot(robot->model(), calibrated->model(), calibration);
    if (model) *model = calibrated->model();
    robot = std::move(calibrated);  // load_robot applied its joint terms
    return eps;
  }
  const ChainModel calibrated = load_robot_file(calibration);
  check_same_robot(robot->model(), calibrated, calibration);
  if (calibrated.errors.size() == eps.size()) eps = calibrated.errors;
  robot = with_joint_terms(std::move(robot), calibrated.joint_terms);
  if (model) *model = calibrated;
  return eps;
}

namespace {

// Bad input (a file, an option, an output path) is exit code 2; a well-formed
// request without an answer is 1. A user's bytes quoted in the message are
// printed as \xHH where they are not UTF-8 text.
int report(const std::exception& e, int code) {
  std::cerr << "error: " << printable_text(e.what()) << "\n";
  return code;
}

int run_guarded(const Command& command) {
  try {
    return command();
  } catch (const FileError& e) {
    return report(e, 2);
  } catch (const OutputError& e) {
    return report(e, 2);
  } catch (const UnknownRobot& e) {
    return report(e, 2);
  } catch (const UsageError& e) {
    return report(e, 2);
  } catch (const std::invalid_argument& e) {
    return report(e, 2);
  } catch (const std::exception& e) {
    return report(e, 1);
  }
}

}  // namespace

int cli_main(int argc, char** argv, std::initializer_list<Group> groups,
             const std::vector<std::pair<std::string, std::string>>& extra) {
  if (argc == 2 && std::string(argv[1]) == "--version") {
    std::cout << version_text();
    return 0;
  }
  install_interrupt_cleanup();  // an interrupted run leaves no temporary behind
  CLI::App app{"kinegen: generated, verified kinematics for serial arms"};
  app.require_subcommand(1);
  Command command;
  for (Group add : groups) add(app, command);
  for (const auto& [name, description] : extra) app.add_subcommand(name, description)->allow_extras();
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "error: unknown command '" << printable_text(argv[1]) << "' (commands: " << names << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::ostringstream errors;
    const int code = app.exit(e, std::cout, errors);
    std::cerr << printable_text(errors.str());
    return code == 0 ? 0 : 2;
  }
  if (!command) return 2;
  return run_guarded([&] {
    check_output_paths(app);
    return command();
  });
}

}  // namespace kinegen::cli
