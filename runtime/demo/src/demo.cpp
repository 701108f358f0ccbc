// The main job as a sequence of stage calls (stages.hpp) and the report writer.
#include "kinegen/demo/demo.hpp"

#include <fmt/format.h>

#include "kinegen/core/atomic_file.hpp"
#include "stages.hpp"

namespace kinegen::demo {

void use_quick_size(DemoOptions& options) {
  const bool cameras = options.joint_calibration == "cameras";
  options.calibration_poses = cameras ? 40 : 30;
  options.board_views = cameras ? 10 : 8;  // the intrinsics carry into the arm's calibration
  options.hand_eye_views = 8;
  options.extra_poses = 4;
  options.supersampling = 2;
}

const std::vector<std::string>& output_files() {
  static const std::vector<std::string> files = {"report.json",
                                                 "report.html",
                                                 "view.html",
                                                 "calibrated.yaml",
                                                 "cameras.yaml",
                                                 "left.png",
                                                 "right.png",
                                                 "keypoints_left.png",
                                                 "keypoints_right.png",
                                                 "matches.png",
                                                 "target.png",
                                                 "board_left.png",
                                                 "site_board_left.png",
                                                 "calibration_errors.png",
                                                 "calibration_errors.dat",
                                                 "calibration_errors.gp",
                                                 "points.png",
                                                 "points.dat",
                                                 "points.gp"};
  return files;
}

json run_demo(const DemoOptions& o, const std::function<void(const std::string&)>& progress) {
  Run run{o, o.out_dir, std::mt19937_64(o.seed), json(), {}, progress, Stopwatch()};
  run.report["units"] = {{"length", "mm"}, {"angle", "deg"}, {"pixels", "px"}};
  run.report["seed"] = o.seed;
  const World world = make_world(o, run.rng);
  const int image_height = o.image_width * 2 / 3;
  if (o.pixel && (o.pixel->x() < 0 || o.pixel->y() < 0 || o.pixel->x() > o.image_width - 1 || o.pixel->y() > image_height - 1)) {
    throw std::invalid_argument(fmt::format("--pixel: ({}, {}) is outside the {}x{} left image", o.pixel->x(), o.pixel->y(),
                                            o.image_width, image_height));
  }
  if (o.joint_calibration != "cameras" && o.joint_calibration != "tracker") {
    throw std::invalid_argument("--joint-calibration: expected cameras or tracker, got '" + o.joint_calibration + "'");
  }
  // Every file goes into a hidden stage of the output directory and moves in at
  // the end: a run that fails or is interrupted leaves no partial report.
  StagedDirectory staged(o.out_dir, output_files());
  run.out = staged.path();
  run.report["robot"] = {{"name", world.model().name}, {"backend", world.robot->backend()}};

  // 1 and 2: the arm's own cameras calibrate the joints and the mount together, or a tracker the joints, then hand-eye.
  SelfCalibration calibrated;
  if (o.joint_calibration == "cameras") {
    calibrated = calibrate_from_own_cameras(run, world);
  } else {
    calibrated.joints = calibrate_joints(run, world);
    calibrated.cameras = calibrate_cameras(run, world, calibrated.joints);
  }
  const JointCalibration& joints = calibrated.joints;
  const CameraCalibration& cameras = calibrated.cameras;
  const StereoPair pair = match_stereo_pair(run, world, cameras);                              // 3
  const BaseFramePoints points = locate_base_frame_points(run, world, joints, cameras, pair);  // 4
  const TargetAndIk target = reach_target(run, world, joints, pair, points);                   // 5
  const Execution execution = execute(run, world, pair, target);                               // 6
  write_report(run, world, {joints, cameras, pair, points, target, execution});
  staged.commit();
  return run.report;
}

}  // namespace kinegen::demo
