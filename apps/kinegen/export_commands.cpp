// The arm out to other tools' formats: `kinegen export ROBOT [--calibration CAL]
// --format ur|opw|dh|mdh|urdf [--out FILE]`; `kinegen urdf` and `kinegen dh` are its
// urdf and dh cases under their earlier names.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>

#include "arguments.hpp"
#include "cli.hpp"
#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/identification/parameter_levels.hpp"
#include "kinegen/io/dh_extraction.hpp"
#include "kinegen/io/opw_parameters.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/ur_kinematics.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace kinegen::cli {

namespace {

enum class ExportFormat { Ur, Opw, Dh, Mdh, Urdf };
constexpr EnumWords<ExportFormat, 5> kExportFormats = {
    {{ExportFormat::Ur, "ur"}, {ExportFormat::Opw, "opw"}, {ExportFormat::Dh, "dh"}, {ExportFormat::Mdh, "mdh"}, {ExportFormat::Urdf, "urdf"}}};

const char* to_string(ExportFormat f) { return word_of(kExportFormats, f); }
std::optional<ExportFormat> export_format_from_string(const std::string& word) { return value_of(kExportFormats, word); }

struct ExportOptions {
  RobotArgument robot;
  std::string calibration, format, name, hash, ur_frame, out;
  bool drop_terms = false, drop_tool = false;
};

// Options that do nothing in a format are refused, not ignored; --name is
// checked as the format's reader will check it (before the arm is loaded, so
// that the message blames the option, not the robot file).
void check_format_options(const ExportOptions& o, ExportFormat format) {
  if (format != ExportFormat::Ur) {
    for (const auto& [given, option] : {std::pair{!o.hash.empty(), "--hash"}, {o.drop_tool, "--drop-tool"}, {!o.ur_frame.empty(), "--ur-frame"}}) {
      if (given) throw UsageError(fmt::format("{}: only with --format ur (the {} format has no such part)", option, to_string(format)));
    }
  }
  if (o.name.empty()) return;
  if (format == ExportFormat::Ur || format == ExportFormat::Opw) {
    throw UsageError(fmt::format("--name: the {} format holds no robot name (only with urdf, dh or mdh)", to_string(format)));
  }
  if ((format == ExportFormat::Dh || format == ExportFormat::Mdh) && !is_robot_name(o.name)) {
    throw UsageError(fmt::format("--name: '{}' is not a robot name for a DH robot file: a lower-case identifier ([a-z][a-z0-9_]*)",
                                 o.name));
  }
}

// The arm to export: the robot and a calibration's errors (zero without one).
// Joint terms have no place in these formats: refused unless dropped.
std::pair<ChainModel, Eigen::VectorXd> exported_arm(const ExportOptions& o) {
  auto robot = load_robot(o.robot);
  const Eigen::VectorXd eps = apply_calibration(robot, o.calibration);
  ChainModel model = robot->model();
  if (!model.joint_terms.empty()) {
    if (!o.drop_terms) {
      throw UsageError(fmt::format("{} has joint terms (compliance or harmonics), which the {} format cannot hold; give "
                                   "--drop-terms to export the geometric part alone", o.calibration.empty() ? o.robot.file : o.calibration,
                                   o.format));
    }
    std::cerr << "warning: the joint terms are dropped: the exported arm is the calibration's geometric part only\n";
    model.joint_terms = {};
  }
  if (!o.calibration.empty()) model.source_path = o.calibration;  // what the output's provenance names
  if (!o.name.empty()) model.name = o.name;
  return {model, eps};
}

// The calibration's joint zero offsets where a controller takes them: a
// `joint_offsets` list ending the YAML formats (joint_offset_parameters: the
// one error parameter that is each joint's offset; rad, or deg in a DH robot
// file, length unit for prismatic joints). Empty without a calibration, or
// when a joint's offset is no single parameter (a warning says so).
std::string joint_offsets_yaml(const ExportOptions& o, const ChainModel& calibrated, Eigen::VectorXd eps, bool degrees) {
  if (o.calibration.empty()) return "";
  const ChainModel nominal = load_robot(o.robot)->model();
  if (!eps.any()) eps = errors_between(nominal, calibrated);  // a calibrated URDF holds its geometry, not its errors
  const auto offsets = joint_offset_parameters(nominal);
  std::vector<int> known = registration_parameters(nominal, Measurement::Pose);
  std::vector<double> values;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (!offsets[i]) {
      std::cerr << "warning: no joint_offsets: joint " << nominal.joints[i].name << "'s zero offset is no single error parameter\n";
      return "";
    }
    known.push_back(offsets[i]->index);
    const bool angle = nominal.joints[i].type == JointType::Revolute;
    values.push_back(offsets[i]->sign * eps[offsets[i]->index] * (angle && degrees ? 180 / M_PI : 1.0));
  }
  for (int c = 0; c < eps.size(); ++c) {
    if (eps[c] != 0 && std::find(known.begin(), known.end(), c) == known.end()) {
      std::cerr << "warning: joint_offsets: the calibration also changes " << error_parameter_name(c) << " (and maybe more), "
                << "which a controller that takes joint offsets alone does not get (calibrate --parameters joint-offsets)\n";
      break;
    }
  }
  return fmt::format("# The calibration's joint zero offsets (kinegen calibrate --parameters joint-offsets), one per joint, {}: the arm's\n"
                     "# joint i is at q_i + joint_offsets[i] when the controller reads q_i (add them to the readings, or subtract\n"
                     "# them from the controller's zero). They are already in the kinematics above: for a controller that takes\n"
                     "# joint offsets alone.\njoint_offsets: [{}]\n",
                     degrees ? "deg" : "rad", fmt::join(values, ", "));
}

int run_export(const ExportOptions& o) {
  const auto format = export_format_from_string(o.format);
  if (!format) throw UsageError(fmt::format("--format: expected one of {}, given '{}'", words_list(kExportFormats), o.format));
  check_format_options(o, *format);
  if (!o.hash.empty() && !is_ur_hash(o.hash)) {
    throw UsageError(fmt::format("--hash: expected calib_<digits> (UR's calibration checksum), given '{}'", o.hash.substr(0, 40)));
  }
  const std::optional<UrWorldFrame> world = o.ur_frame.empty() ? std::nullopt : ur_world_frame_from_string(o.ur_frame);
  if (!o.ur_frame.empty() && !world) throw UsageError(fmt::format("--ur-frame: expected base or base_link, given '{}'", o.ur_frame));
  auto [model, eps] = exported_arm(o);
  std::string why;
  if (*format == ExportFormat::Ur) {  // E_6 is not folded in: ur_kinematics_text says it and leaves it out
    std::vector<std::string> notes;
    const auto text = ur_kinematics_text(model, eps, {o.hash, o.drop_tool, world}, &why, &notes);
    if (!text) throw UsageError(fmt::format("{} cannot be written as a UR calibration file: {}", model.name, why));
    for (const std::string& n : notes) std::cerr << "warning: " << n << "\n";
    print_or_write(*text + joint_offsets_yaml(o, model, eps, false), o.out);
    return 0;
  }
  const std::string offsets = *format == ExportFormat::Urdf ? "" : joint_offsets_yaml(o, model, eps, *format != ExportFormat::Opw);
  if (eps.any()) apply_errors(model, eps);
  std::optional<std::string> text;
  if (*format == ExportFormat::Urdf) {
    text = urdf_text(model);
  } else if (*format == ExportFormat::Opw) {
    const auto p = opw_parameters(model, &why);
    if (!p) throw UsageError(fmt::format("{} has no OPW parameters: {}", model.name, why));
    text = opw_yaml(*p, model);
  } else {
    text = dh_robot_text(model, &why, *format == ExportFormat::Mdh ? DhConvention::Modified : DhConvention::Standard);
    if (!text) throw UsageError(fmt::format("{}: not DH-representable: {}", model.name, why));
  }
  print_or_write(*text + offsets, o.out);
  return 0;
}

CLI::App* add_export_options(CLI::App& app, const char* name, const char* help, ExportOptions& o, bool with_format) {
  auto* cmd = app.add_subcommand(name, help);
  add_robot_options(cmd, o.robot);
  cmd->add_option("--calibration", o.calibration, "Calibrated robot file: export the calibrated arm");
  cmd->add_flag("--drop-terms", o.drop_terms, "Export a calibration with joint terms as its geometric part alone");
  if (with_format) cmd->add_option("--format", o.format, "Output format: " + words_list(kExportFormats))->required();
  if (o.format == "urdf" || with_format) cmd->add_option("--name", o.name, "Robot name in the output (default: the robot's)");
  if (with_format) {
    cmd->add_option("--hash", o.hash, "ur: kinematics.hash, the controller's calibration checksum (default: the source UR "
                    "file's, else calib_<kinegen's geometry hash>)");
    cmd->add_flag("--drop-tool", o.drop_tool, "ur: write the arm without a tip off joint 6's axis (UR's format has no tool transform)");
    cmd->add_option("--ur-frame", o.ur_frame, "ur: the robot file's world frame, base (the controller's: the default for a DH "
                    "table, as UR publishes it) or base_link (ROS's, pi about z from it: the default for a URDF or UR file)");
  }
  as_output(cmd->add_option("--out", o.out, "File to write (default: standard output)"));
  return cmd;
}

}  // namespace

void add_export_commands(CLI::App& app, Command& command) {
  auto any = std::make_shared<ExportOptions>();
  on_run(add_export_options(app, "export", "Write the (calibrated) arm for other tools: a UR calibration file (ROS drivers), "
                                           "OPW parameters (opw_kinematics, MoveIt), a standard or modified DH robot file, or a URDF", *any, true),
         command, any, run_export);
  auto urdf = std::make_shared<ExportOptions>();
  urdf->format = "urdf";
  on_run(add_export_options(app, "urdf", "Write a URDF of a robot (kinegen export --format urdf)", *urdf, false), command,
         urdf, run_export);
  auto dh = std::make_shared<ExportOptions>();
  dh->format = "dh";
  on_run(add_export_options(app, "dh", "The equivalent standard DH table, as a robot file, of a URDF chain or any robot "
                                       "(kinegen export --format dh)", *dh, false),
         command, dh, run_export);
}

}  // namespace kinegen::cli
