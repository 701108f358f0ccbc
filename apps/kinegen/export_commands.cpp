// The arm out to other tools' formats: `kinegen export ROBOT [--calibration CAL]
// --format ur|opw|dh|mdh|urdf [--out FILE]`; `kinegen urdf` and `kinegen dh` are its
// urdf and dh cases under their earlier names.
#include <fmt/format.h>

#include <iostream>

#include "arguments.hpp"
#include "cli.hpp"
#include "kinegen/identification/joint_offsets.hpp"
#include "kinegen/io/export_formats.hpp"
#include "kinegen/io/robot_file.hpp"

namespace kinegen::cli {

namespace {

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
    for (const auto& [given, option] :
         {std::pair{!o.hash.empty(), "--hash"}, {o.drop_tool, "--drop-tool"}, {!o.ur_frame.empty(), "--ur-frame"}}) {
      if (given)
        throw UsageError(fmt::format("{}: only with --format ur (the {} format has no such part)", option, to_string(format)));
    }
  }
  if (o.name.empty()) return;
  if (format == ExportFormat::Ur || format == ExportFormat::Opw) {
    throw UsageError(fmt::format("--name: the {} format holds no robot name (only with urdf, dh or mdh)", to_string(format)));
  }
  if ((format == ExportFormat::Dh || format == ExportFormat::Mdh) && !is_robot_name(o.name)) {
    throw UsageError(
        fmt::format("--name: '{}' is not a robot name for a DH robot file: a lower-case identifier ([a-z][a-z0-9_]*)", o.name));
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
      throw UsageError(
          fmt::format("{} has joint terms (compliance or harmonics), which the {} format cannot hold; give "
                      "--drop-terms to export the geometric part alone",
                      o.calibration.empty() ? o.robot.file : o.calibration, o.format));
    }
    std::cerr << "warning: the joint terms are dropped: the exported arm is the calibration's geometric part only\n";
    model.joint_terms = {};
  }
  if (!o.calibration.empty()) model.source_path = o.calibration;  // what the output's provenance names
  if (!o.name.empty()) model.name = o.name;
  return {model, eps};
}

// The calibration's joint zero offsets (identification/joint_offsets.hpp), empty without a calibration.
std::string joint_offsets(const ExportOptions& o, const ChainModel& calibrated, const Eigen::VectorXd& eps, ExportFormat format) {
  if (o.calibration.empty() || format == ExportFormat::Urdf) return "";
  std::vector<std::string> warnings;
  const std::string text = joint_offsets_yaml(load_robot(o.robot)->model(), calibrated, eps, export_in_degrees(format), &warnings);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  return text;
}

int run_export(const ExportOptions& o) {
  const auto format = export_format_from_string(o.format);
  if (!format)
    throw UsageError(fmt::format("--format: expected one of {}, given '{}'", words_list(kExportFormatWords), o.format));
  check_format_options(o, *format);
  if (!o.hash.empty() && !is_ur_hash(o.hash)) {
    throw UsageError(fmt::format("--hash: expected calib_<digits> (UR's calibration checksum), given '{}'", o.hash.substr(0, 40)));
  }
  const std::optional<UrWorldFrame> world = o.ur_frame.empty() ? std::nullopt : ur_world_frame_from_string(o.ur_frame);
  if (!o.ur_frame.empty() && !world)
    throw UsageError(fmt::format("--ur-frame: expected base or base_link, given '{}'", o.ur_frame));
  const std::pair<ChainModel, Eigen::VectorXd> arm = exported_arm(o);
  const ChainModel& model = arm.first;
  const Eigen::VectorXd& eps = arm.second;
  const bool ur = *format == ExportFormat::Ur;  // its offsets' warnings after its notes, the others' before a refusal
  const std::string offsets = ur ? "" : joint_offsets(o, model, eps, *format);
  std::vector<std::string> notes;
  const std::string text = usage_errors(
      [&] {
        return export_text(model, eps, *format, {o.hash, o.drop_tool, world}, &notes);
      },
      "");
  for (const std::string& n : notes) std::cerr << "warning: " << n << "\n";
  print_or_write(text + (ur ? joint_offsets(o, model, eps, *format) : offsets), o.out);
  return 0;
}

CLI::App* add_export_options(CLI::App& app, const char* name, const char* help, ExportOptions& o, bool with_format) {
  auto* cmd = app.add_subcommand(name, help);
  add_robot_options(cmd, o.robot);
  cmd->add_option("--calibration", o.calibration, "Calibrated robot file: export the calibrated arm");
  cmd->add_flag("--drop-terms", o.drop_terms, "Export a calibration with joint terms as its geometric part alone");
  if (with_format) cmd->add_option("--format", o.format, "Output format: " + words_list(kExportFormatWords))->required();
  if (o.format == "urdf" || with_format) cmd->add_option("--name", o.name, "Robot name in the output (default: the robot's)");
  if (with_format) {
    cmd->add_option("--hash", o.hash,
                    "ur: kinematics.hash, the controller's calibration checksum (default: the source UR "
                    "file's, else calib_<kinegen's geometry hash>)");
    cmd->add_flag("--drop-tool", o.drop_tool,
                  "ur: write the arm without a tip off joint 6's axis (UR's format has no tool transform)");
    cmd->add_option("--ur-frame", o.ur_frame,
                    "ur: the robot file's world frame, base (the controller's: the default for a DH "
                    "table, as UR publishes it) or base_link (ROS's, pi about z from it: the default for a URDF or UR file)");
  }
  as_output(cmd->add_option("--out", o.out, "File to write (default: standard output)"));
  return cmd;
}

}  // namespace

void add_export_commands(CLI::App& app, Command& command) {
  auto any = std::make_shared<ExportOptions>();
  on_run(add_export_options(app, "export",
                            "Write the (calibrated) arm for other tools: a UR calibration file (ROS drivers), "
                            "OPW parameters (opw_kinematics, MoveIt), a standard or modified DH robot file, or a URDF",
                            *any, true),
         command, any, run_export);
  auto urdf = std::make_shared<ExportOptions>();
  urdf->format = "urdf";
  on_run(add_export_options(app, "urdf", "Write a URDF of a robot (kinegen export --format urdf)", *urdf, false), command, urdf,
         run_export);
  auto dh = std::make_shared<ExportOptions>();
  dh->format = "dh";
  on_run(add_export_options(app, "dh",
                            "The equivalent standard DH table, as a robot file, of a URDF chain or any robot "
                            "(kinegen export --format dh)",
                            *dh, false),
         command, dh, run_export);
}

}  // namespace kinegen::cli
