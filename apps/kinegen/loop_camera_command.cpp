// A tree's loop calibrated from its own camera's images of a board
// (pipelines: calibrate_loop_from_cameras): the board found in every image,
// the loop B:A fitted to the pixels, the loop A:B's errors written into the
// tree's URDF (the camera link's origin among them) and the camera's mount on
// its link into the camera file.
#include "loop_camera_command.hpp"

#include <fmt/format.h>

#include <iostream>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/report/loop_result.hpp"
#include "vision_inputs.hpp"

namespace kinegen::cli {

namespace kv = kinegen::vision;

int calibrate_loop_from_images(const LoopCameraOptions& o) {
  if (o.square == 0) throw UsageError("--square: the board's square size is needed (metres, the URDF's unit)");
  const auto [a, b] = loop_links(o.robot);
  const TreeModel tree = load_urdf_tree(o.robot.file);
  const TreeChain loop = tree_chain(tree, a, b);
  const kv::Board board = parse_board(o.board.empty() ? "9x6" : o.board, o.square);
  const std::string file_unit = kv::read_camera_file(o.cameras).length_unit;
  const kv::StereoRig rig = read_rig(o.cameras, loop.chain);  // in metres, as the URDF
  const std::string cameras_file = o.cameras_out.empty() ? o.cameras : o.cameras_out;
  report::check_loop_outputs(o.out, "");
  check_writable({cameras_file});
  const std::vector<Eigen::VectorXd> qs = read_loop_postures(o.poses, tree, loop, held_joints(o.joints));
  std::vector<std::string> images, right, missing;
  match_images(o.images, o.right_images, o.poses, qs.size(), images, right);
  const std::vector<pipelines::ArmCameraPose> poses = board_poses(qs, images, right, rig, board);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!poses[k].left) missing.push_back(images[k]);
  }
  if (missing.size() == poses.size()) {
    throw UsageError(fmt::format("the {} board (inner corners) was found in none of the {} images: is --board right?", o.board, poses.size()));
  }
  const pipelines::LoopCameraResult r =
      usage_errors([&] { return pipelines::calibrate_loop_from_cameras(tree, loop, rig, board, poses, CalibrationOptions{}); }, "",
                   missing.empty() ? "" : fmt::format(" (no board in {} images)", missing.size()));
  const CameraArmCalibration& c = r.loop.cameras;
  if (!c.arm.converged()) throw std::runtime_error("the loop's solve did not converge (" + c.arm.termination_message + "); nothing written");
  const report::LoopCameraRun run{tree, loop, r.reversed, r.loop, r.views, missing, o.images,
                                  fmt::format("{} inner corners, squares of {} m", o.board.empty() ? "9x6" : o.board, o.square),
                                  o.out, cameras_file};
  if (!o.out.empty()) {
    const std::string comment = fmt::format("loop {} -> {} from {} camera views ({}), reprojection RMS {:.4g} -> {:.4g} px", a, b,
                                            r.views, o.images, c.rms_before_px, c.rms_after_px);
    write_file_atomically(o.out, calibrated_loop_urdf_text(loop.chain, r.loop.errors, {}, comment, r.loop.registration));
  }
  kv::StereoRig written = rig;
  written.has_tool_from_left = true;
  written.tool_from_left = r.loop.camera_on_carrier;  // the camera on the link that carries it, as the URDF now has it
  kv::write_camera_file(cameras_file, kv::in_length_unit(written, file_unit));
  if (o.json) {
    std::cout << report::loop_camera_json(run).dump(2) << "\n";
  } else {
    for (const auto& w : c.arm.warnings) std::cerr << "warning: " << w << "\n";
    std::cout << report::loop_camera_text(run);
  }
  return 0;
}

}  // namespace kinegen::cli
