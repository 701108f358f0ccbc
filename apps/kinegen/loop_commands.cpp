// Loops through a URDF tree: calibrate and validate from target poses.
#include "loop_commands.hpp"

#include <iostream>

#include "kinegen/calibration/loop.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/report/calibration_runs.hpp"
#include "kinegen/report/loop_result.hpp"

namespace kinegen::cli {

namespace {

struct LoopData {
  TreeModel tree;
  TreeChain loop;
  Measurements poses;
};

LoopData read_loop_data(const RobotArgument& robot, const LoopInputs& in) {
  if (robot.loop.empty())
    throw UsageError("--target-poses: name the loop they close with --loop A:B (camera link A, target link B)");
  const auto [a, b] = loop_links(robot);
  LoopData d{load_urdf_tree(robot.file), {}, {}};
  d.loop = tree_chain(d.tree, a, b);
  d.poses = read_target_poses(in.target_poses, d.tree, d.loop, held_joints(in.joints));
  return d;
}

}  // namespace

int calibrate_through_loop(const RobotArgument& robot, const LoopInputs& in, const std::string& out, const std::string& report,
                           bool as_json) {
  const LoopData d = read_loop_data(robot, in);
  CalibrationOptions options = parameter_options(in.parameters);
  options.prior = in.prior;
  options.pose_weights = in.pose_weights;
  options.terms = in.terms;
  const report::LoopCalibrationRun run{d.tree, d.loop, d.poses, in.target_poses, options, out, report};
  return print_run(calibrate_errors([&] { return report::calibrate_loop_poses(run); }), as_json);
}

int validate_through_loop(const RobotArgument& robot, const std::string& calibration, const LoopInputs& in, bool as_json) {
  const LoopData d = read_loop_data(robot, in);
  const ChainModel calibrated = load_calibrated_loop(calibration, d.loop.chain);
  check_same_robot(d.loop.chain, calibrated, calibration);
  const LoopValidation v = validate_loop(d.loop.chain, calibrated, d.poses);
  if (as_json) {
    std::cout << report::loop_validation_json(d.tree, d.loop, v).dump(2) << "\n";
  } else {
    std::cout << report::loop_validation_text(d.tree, d.loop, v);
  }
  return 0;
}

}  // namespace kinegen::cli
