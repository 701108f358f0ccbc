// Loops through a URDF tree: calibrate and validate from target poses.
#include "loop_commands.hpp"

#include <fmt/format.h>

#include <iostream>
#include <map>

#include "kinegen/calibration/loop.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/report/loop_result.hpp"

namespace kinegen::cli {

namespace {

struct LoopData {
  TreeModel tree;
  TreeChain loop;
  Measurements poses;
};

LoopData read_loop_data(const RobotArgument& robot, const LoopInputs& in) {
  if (robot.loop.empty()) throw UsageError("--target-poses: name the loop they close with --loop A:B (camera link A, target link B)");
  const auto [a, b] = loop_links(robot);
  LoopData d{load_urdf_tree(robot.file), {}, {}};
  d.loop = tree_chain(d.tree, a, b);
  d.poses = read_target_poses(in.target_poses, d.tree, d.loop, joint_values(in.joints));
  return d;
}

}  // namespace

std::map<std::string, double> joint_values(const std::vector<std::string>& options) {
  std::map<std::string, double> held;
  for (const std::string& text : options) {
    try {
      const auto [name, value] = parse_joint_value(text);
      if (!held.emplace(name, value).second) throw UsageError("--joint " + name + ": given twice");
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  return held;
}

int calibrate_through_loop(const RobotArgument& robot, const LoopInputs& in, const std::string& out, bool as_json) {
  const LoopData d = read_loop_data(robot, in);
  if (!out.empty() && !is_urdf_path(out)) throw UsageError("--out: a loop's calibration is the whole tree's URDF: name it *.urdf, not '" + out + "'");
  check_writable({out});
  CalibrationOptions options;
  options.prior = in.prior;
  options.pose_weights = in.pose_weights;
  const auto arm = numeric_robot(d.loop.chain);
  const LoopCalibration c = calibrate_loop(*arm, d.poses, options);
  report::LoopRun run{d.tree, d.loop, c, d.poses.size(), in.target_poses, out, c.chain.warnings};
  if (!c.chain.converged()) {
    throw std::runtime_error("the loop's Levenberg-Marquardt solve did not converge (" + c.chain.termination_message + "); nothing written");
  }
  if (!out.empty()) {
    const std::string comment = fmt::format("loop {} -> {} from {} target poses in {}, position RMS {:.4g} -> {:.4g} m",
                                            d.loop.chain.urdf_base, d.loop.chain.urdf_tip, d.poses.size(), in.target_poses,
                                            c.nominal.position_rms, c.calibrated.position_rms);
    write_file_atomically(out, calibrated_loop_urdf_text(d.loop.chain, c.chain.errors, {}, comment, c.registration));
  }
  if (as_json) {
    std::cout << report::loop_calibration_json(run).dump(2) << "\n";
  } else {
    for (const auto& w : run.warnings) std::cerr << "warning: " << w << "\n";
    std::cout << report::loop_calibration_text(run);
  }
  return 0;
}

int validate_through_loop(const RobotArgument& robot, const std::string& calibration, const LoopInputs& in, bool as_json) {
  const LoopData d = read_loop_data(robot, in);
  if (!is_urdf_path(calibration)) throw UsageError("--calibration: a loop's calibration is a URDF of the whole tree (*.urdf)");
  const ChainModel calibrated = load_urdf_loop(calibration, d.loop.chain.urdf_base, d.loop.chain.urdf_tip);
  check_same_robot(d.loop.chain, calibrated, calibration);
  const auto nominal = numeric_robot(d.loop.chain), calibrated_arm = numeric_robot(calibrated);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(d.loop.chain.dof()));
  const std::optional<Eigen::VectorXd> registration = loop_registration(calibrated);
  const LoopFit a = loop_fit(*nominal, zero, d.poses), c = loop_fit(*calibrated_arm, zero, d.poses);
  const std::optional<LoopFit> r = registration ? std::optional(loop_fit(*nominal, *registration, d.poses)) : std::nullopt;
  if (as_json) {
    json out{{"robot", d.tree.robot_name}, {"units", {{"length", "m"}, {"angle", "rad"}}},
             {"loop", {{"a", d.loop.chain.urdf_base}, {"b", d.loop.chain.urdf_tip}, {"way", describe_way(d.tree, d.loop)}}},
             {"poses", d.poses.size()}, {"nominal", report::loop_fit_json(a)}};
    out["registration"] = r ? report::loop_fit_json(*r) : json(nullptr);
    out["calibrated"] = report::loop_fit_json(c);
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{}: loop {}, target-pose error on {} poses\n  {:<13} {:>12} {:>12}\n", d.tree.robot_name,
                           describe_way(d.tree, d.loop), d.poses.size(), "", "position m", "rotation rad");
  std::cout << fmt::format("  {:<13} {:>12.4g} {:>12.4g}\n", "nominal", a.position_rms, a.rotation_rms);
  if (r) std::cout << fmt::format("  {:<13} {:>12.4g} {:>12.4g}\n", "registration", r->position_rms, r->rotation_rms);
  std::cout << fmt::format("  {:<13} {:>12.4g} {:>12.4g}\n", "calibrated", c.position_rms, c.rotation_rms);
  if (!r) std::cout << "(no registration: the calibrated file does not store one for this loop)\n";
  return 0;
}

}  // namespace kinegen::cli
