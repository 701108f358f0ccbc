// kinegen calibrate ROBOT --images ... : the arm (or with --loop A:B, a tree's
// loop) calibrated from its own cameras (pipelines/arm_cameras.hpp). `kinegen` runs it in kinegen-vision
// when the calibrate command line has --images.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/pipelines/vision_results.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/camera_report.hpp"
#include "kinegen/report/loop_result.hpp"
#include "arguments.hpp"
#include "parameter_options.hpp"
#include "vision_inputs.hpp"

namespace kinegen::cli {

namespace {

namespace kv = kinegen::vision;

struct ArmCameraOptions {
  RobotArgument robot;
  std::string images, right_images, poses, cameras, cameras_out, board, touches, out, report, terms = "none";
  double square = 0, pixel_noise = 0.2, touch_play = 0;
  std::vector<std::string> joints;  // --joint with --loop
  ParameterOptions parameters;      // --parameters, --fix
  bool features = false, json = false;
  pipelines::CameraNoise noise() const { return {pixel_noise, touch_play}; }
};

// Each pose's joints (--poses), and the left and right (when given) image files in sorted order, one per pose.
std::vector<Eigen::VectorXd> image_files(const ArmCameraOptions& o, const ChainModel& model, std::vector<std::string>& left_files,
                                         std::vector<std::string>& right_files) {
  const std::vector<Eigen::VectorXd> qs = read_configurations(o.poses, model);
  match_images(o.images, o.right_images, o.poses, qs.size(), left_files, right_files);
  return qs;
}

JointTermSet terms_named(const std::string& name) {
  const auto t = joint_term_set_from_string(name);
  if (t && *t != JointTermSet::Auto) return *t;  // too few views, too much alike, for a cross-validation
  throw UsageError("--terms: expected none, compliance, harmonics or all with --images, got '" + name + "'");
}

// The answer (report/calibration_result.hpp: the one schema) with where the results went, as JSON or text.
void print(const ChainModel& model, const CameraArmCalibration& c, const report::CameraViewsSeen& seen, const ArmCameraOptions& o,
           const std::string& cameras_file) {
  report::CalibrationSummary s = report::camera_summary(model, c, seen);
  report::set_output(s, "calibrated_robot", o.out);
  report::set_output(s, "report", o.report);
  report::set_output(s, "cameras", cameras_file);
  if (o.json) {
    std::cout << report::calibration_json(s).dump(2) << "\n";
    return;
  }
  for (const auto& w : c.arm.warnings) std::cerr << "warning: " << w << "\n";
  std::cout << report::calibration_text(s);
}

// --report DIR: the camera calibration's report (report/camera_report.hpp), each view named by its image.
void write_report(const Robot& robot, const CameraArmCalibration& c, report::CameraReport info, const std::string& dir) {
  info.notes = c.arm.warnings;
  for (const std::string& note : report::write_camera_calibration_report(dir, robot, c, info)) {
    std::cerr << "warning: report: " << note << "\n";
  }
}

// What a board's and the features' calibrations start from, all checked before any image is read: the
// robot, the rig in the robot's length unit (and the file's own unit, which the written file keeps), the
// options, and where A_C goes.
struct CameraInputs {
  std::unique_ptr<Robot> robot;
  kv::StereoRig rig;
  std::string cameras_file;
  CalibrationOptions options;
};

CameraInputs camera_inputs(const ArmCameraOptions& o) {
  CameraInputs in;
  in.robot = load_robot(o.robot);
  check_output_kind(in.robot->model(), o.out, "--out");
  in.rig = read_rig(o.cameras, in.robot->model());  // --square, the touches and the arm are in the robot's unit
  in.options.terms = terms_named(o.terms);
  use_parameters(o.parameters, in.robot->model(), CalibrationKind::Cameras, Measurement::Pose, in.options);
  in.cameras_file = o.cameras_out.empty() ? o.cameras : o.cameras_out;
  check_writable({o.out, in.cameras_file});
  if (!o.report.empty()) check_output_directory(o.report);  // before the images are read and the arm solved
  return in;
}

// The calibrated robot file (`source` says what it came from), checked to reproduce the fit at the
// configurations `rows` before anything is written (calibrated_output.hpp); empty without --out.
std::string calibrated_text(const CameraInputs& in, const ArmCameraOptions& o, const CameraArmCalibration& c,
                            const std::vector<Eigen::VectorXd>& rows, const std::string& source) {
  if (o.out.empty()) return "";
  return calibrated_file_text(*in.robot, c.arm, rows, o.out,
                              fmt::format("{}, reprojection RMS {:.4g} -> {:.4g} px", source, c.rms_before_px, c.rms_after_px));
}

// The calibrated robot (its checked `text`) and the camera file with the identified A_C, after the
// report (written whole or not at all, before the files checked writable above).
void write_outputs(CameraInputs& in, const ArmCameraOptions& o, const CameraArmCalibration& c, const std::string& text) {
  if (!o.out.empty()) write_file_atomically(o.out, text);
  write_camera_mount(in.rig, c.tool_from_camera, o.cameras, in.cameras_file);
}

int run_features(const ArmCameraOptions& o);

// --loop A:B with --images: a tree's loop from its own camera's images of a board (docs/trees.md, "Pixels"),
// the camera on link A, the board on link B (pipelines: calibrate_loop_from_cameras): the loop B:A fitted to
// the pixels, the loop A:B's errors written into the tree's URDF and the camera's mount on its link into the
// camera file.
int run_loop(const ArmCameraOptions& o) {
  if (o.square == 0) throw UsageError("--square: the board's square size is needed (metres, the URDF's unit)");
  const auto [a, b] = loop_links(o.robot);
  const TreeModel tree = load_urdf_tree(o.robot.file);
  const TreeChain loop = tree_chain(tree, a, b);
  const kv::Board board = parse_board(o.board.empty() ? "9x6" : o.board, o.square);
  const kv::StereoRig rig = read_rig(o.cameras, loop.chain);  // in metres, as the URDF
  const std::string cameras_file = o.cameras_out.empty() ? o.cameras : o.cameras_out;
  report::check_loop_outputs(o.out, "");
  check_writable({cameras_file});
  const std::vector<Eigen::VectorXd> qs = read_loop_postures(o.poses, tree, loop, held_joints(o.joints));
  std::vector<std::string> images, right;
  match_images(o.images, o.right_images, o.poses, qs.size(), images, right);
  const std::vector<pipelines::ArmCameraPose> poses = board_poses(qs, images, right, rig, board);
  const std::vector<std::string> missing = boards_missing(poses, images, o.board);
  const pipelines::LoopCameraResult r =
      usage_errors([&] { return pipelines::calibrate_loop_from_cameras(tree, loop, rig, board, poses, CalibrationOptions{}); },
                   "", missing.empty() ? "" : fmt::format(" (no board in {} images)", missing.size()));
  const CameraArmCalibration& c = r.loop.cameras;
  if (!c.arm.converged())
    throw std::runtime_error("the loop's solve did not converge (" + c.arm.termination_message + "); nothing written");
  const report::LoopCameraRun run{
      tree,       loop,
      r.reversed, r.loop,
      r.views,    missing,
      o.images,   fmt::format("{} inner corners, squares of {} m", o.board.empty() ? "9x6" : o.board, o.square),
      o.out,      cameras_file};
  if (!o.out.empty()) {
    const std::string comment = fmt::format("loop {} -> {} from {} camera views ({}), reprojection RMS {:.4g} -> {:.4g} px", a, b,
                                            r.views, o.images, c.rms_before_px, c.rms_after_px);
    write_file_atomically(o.out, calibrated_loop_urdf_text(loop.chain, r.loop.errors, {}, comment, r.loop.registration));
  }
  write_camera_mount(rig, r.loop.camera_on_carrier, o.cameras,
                     cameras_file);  // the camera on the link that carries it, as the URDF now has it
  if (o.json) {
    std::cout << report::loop_camera_json(run).dump(2) << "\n";
  } else {
    for (const auto& w : c.arm.warnings) std::cerr << "warning: " << w << "\n";
    std::cout << report::loop_camera_text(run);
  }
  return 0;
}

int run(const ArmCameraOptions& given) {
  if (!given.robot.loop.empty()) {  // a tree's loop: the camera on link A, the board on link B (run_loop)
    if (given.features || !given.touches.empty() || !given.report.empty() || given.terms != "none" ||
        !given.parameters.parameters.empty() || !given.parameters.fix.empty()) {
      throw UsageError(
          "--loop with --images: only --right-images, --poses, --cameras, --cameras-out, --board, --square, --joint, "
          "--out and --json (no natural features, touches, report, joint terms, --parameters or --fix yet)");
    }
    return run_loop(given);
  }
  if (!given.joints.empty()) throw UsageError("--joint: only with --loop");
  if (given.features) return run_features(given);
  if (given.square == 0) throw UsageError("--square: the board's square size is needed (or --features: natural features)");
  ArmCameraOptions o = given;
  if (o.board.empty()) o.board = "9x6";
  const kv::Board board = parse_board(o.board, o.square);
  CameraInputs in = camera_inputs(o);
  const ChainModel& model = in.robot->model();
  const std::vector<TargetTouch> touches = pipelines::read_board_touches(o.touches, model, board);
  std::vector<std::string> left_files, right_files;
  const std::vector<pipelines::ArmCameraPose> poses =
      board_poses(image_files(o, model, left_files, right_files), left_files, right_files, in.rig, board);
  const std::vector<std::string> missing = boards_missing(poses, left_files, o.board);
  const pipelines::ArmCameraResult r = usage_errors(
      [&] { return pipelines::calibrate_arm_from_cameras(*in.robot, in.rig, board, poses, touches, in.options, 10, o.noise()); },
      "", missing.empty() ? "" : fmt::format(" (no board in: {})", fmt::join(missing, ", ")), {{"square", "--square"}});
  std::vector<Eigen::VectorXd> rows;
  for (const auto& p : poses) rows.push_back(p.q);
  for (const TargetTouch& t : touches) rows.push_back(t.q);
  const std::string text = calibrated_text(in, o, r.calibration, rows, fmt::format("{} camera views ({})", r.views, o.images));
  const std::string board_text = fmt::format("{} inner corners, squares of {} {}", o.board, o.square, to_string(model.length_unit));
  if (!o.report.empty()) {
    report::CameraReport info{
        o.images + (o.right_images.empty() ? "" : " and " + o.right_images), board_text, {}, missing, touches.size(), {}, false};
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (poses[k].left) info.views.push_back(left_files[k]);
      if (poses[k].left && poses[k].right) info.views.push_back(right_files[k]);
    }
    write_report(*in.robot, r.calibration, info, o.report);
  }
  write_outputs(in, o, r.calibration, text);
  print(model, r.calibration, {false, o.images, board_text, r.views, missing, 0, !touches.empty()}, o, in.cameras_file);
  return 0;
}

int run_features(const ArmCameraOptions& o) {
  if (!o.board.empty() || o.square != 0 || !o.touches.empty()) {
    throw UsageError("--features: natural features take no --board, --square or --touches");
  }
  CameraInputs in = camera_inputs(o);
  const ChainModel& model = in.robot->model();
  if (!in.rig.has_tool_from_left) {
    throw UsageError(o.cameras +
                     ": no tool_from_left (the camera mount) to start from: give the mount's design value or run hand-eye");
  }
  std::vector<std::string> left_files, right_files, unmatched;
  if (o.right_images.empty()) throw UsageError("--features: needs --right-images (the stereo pair gives the scale)");
  const std::vector<pipelines::ArmImages> poses =  // both cameras: natural features need the pair
      pipelines::read_arm_images(image_files(o, model, left_files, right_files), left_files, right_files, in.rig);
  const pipelines::ArmFeatureResult r =
      usage_errors([&] { return pipelines::calibrate_arm_from_features(*in.robot, in.rig, poses, in.options, 4, 10, o.noise()); },
                   "--features: ");
  std::vector<Eigen::VectorXd> rows;
  for (const auto& p : poses) rows.push_back(p.q);
  const std::string text = calibrated_text(
      in, o, r.calibration, rows, fmt::format("{} camera views of {} natural features ({})", r.views, r.features, o.images));
  auto name = [&](std::size_t i) { return i % 2 == 0 ? left_files[i / 2] : right_files[i / 2]; };
  for (std::size_t i : r.unmatched) unmatched.push_back(name(i));
  if (!o.report.empty()) {
    report::CameraReport info{o.images + " and " + o.right_images,
                              fmt::format("{} features matched in 4 images or more, {} observations, {} left out as mismatches",
                                          r.features, r.calibration.observations, r.calibration.rejected),
                              {},
                              unmatched,
                              0,
                              {},
                              true};
    for (std::size_t i : r.view_images) info.views.push_back(name(i));
    write_report(*in.robot, r.calibration, info, o.report);
  }
  write_outputs(in, o, r.calibration, text);
  print(model, r.calibration, {true, o.images + " and " + o.right_images, "", r.views, unmatched, r.features}, o, in.cameras_file);
  return 0;
}

struct CameraPlanOptions {
  RobotArgument robot;
  std::string cameras, board = "9x6", board_pose, around, out;
  double square = 0, near = 0, far = 0, spread = 0.5;
  int count = 40;
  std::uint64_t seed = 1;
  bool json = false;
};

// plan-poses --cameras: arm poses that keep the board in view of both cameras and in focus.
int run_plan(const CameraPlanOptions& o) {
  const kv::Board board = parse_board(o.board, o.square);
  const auto robot = load_robot(o.robot);
  const ChainModel& model = robot->model();
  const kv::StereoRig rig = read_rig(o.cameras, model);
  if (!rig.has_tool_from_left)
    throw UsageError(o.cameras + ": no tool_from_left (the camera mount): give the mount's design value or run hand-eye");
  const std::vector<double> b = parse_numbers(o.board_pose, 6, "--board-pose");
  if (!(o.near > 0 && o.far > o.near))
    throw UsageError(fmt::format("--near {} and --far {}: expected 0 < near < far", o.near, o.far));
  const CameraViews design = pipelines::board_view_design(
      rig, board, rig.tool_from_left, xyz_rpy(Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5])));
  const Eigen::VectorXd around = o.around.empty() ? Eigen::VectorXd() : parse_joints(o.around, model, false, "--around");
  check_writable({o.out});
  const std::vector<Eigen::VectorXd> plan =
      usage_errors([&] { return plan_camera_poses(model, design, o.count, o.near, o.far, o.seed, 400, around, o.spread); }, "",
                   " (is --board-pose right? try --around a configuration that sees the board)");
  write_configurations(o.out, model, plan);
  if (o.json) {
    std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"poses", plan.size()}, {"out", o.out}}.dump(2) << "\n";
  } else {
    std::cout << fmt::format("{}: {} arm poses with the whole {} board in view of both cameras between {} and {} {} -> {}\n",
                             model.name, plan.size(), o.board, o.near, o.far, to_string(model.length_unit), o.out);
  }
  return 0;
}

}  // namespace

void add_arm_camera_calibration(CLI::App& app, Command& command) {
  auto p = std::make_shared<CameraPlanOptions>();
  auto* plan = app.add_subcommand("plan-poses",
                                  "Arm poses for calibrate --images: the board in view of both cameras and in focus "
                                  "(without --cameras: kinegen-calibration)");
  add_robot_options(plan, p->robot);
  plan->add_option("--cameras", p->cameras, "Camera file (intrinsics, stereo extrinsics, the mount's design value)")->required();
  plan->add_option("--board", p->board, "Inner corners COLSxROWS");
  plan->add_option("--square", p->square, "Square size (length unit)")->required()->check(finite_in(1e-6, 1e6));
  plan->add_option("--board-pose", p->board_pose,
                   "Where the board stands, about: x,y,z,roll,pitch,yaw in the base frame "
                   "(length unit, rad; the board's frame at its first inner corner)")
      ->required();
  plan->add_option("--near", p->near, "Nearest depth in focus (length unit)")->required()->check(finite_in(0, 1e7));
  plan->add_option("--far", p->far, "Farthest depth in focus (length unit)")->required()->check(finite_in(0, 1e7));
  plan->add_option("--around", p->around, "Search near this configuration (q1,...,qn rad; default: anywhere in the limits)");
  plan->add_option("--spread", p->spread, "With --around: up to this far from it per joint (rad)")->check(finite_in(1e-3, 10));
  plan->add_option("--count", p->count, "Number of poses")->check(CLI::Range(1, 10000));
  plan->add_option("--seed", p->seed, "Random seed");
  as_output(plan->add_option("--out", p->out, "Configuration CSV (the --poses file of calibrate --images)"))->required();
  plan->add_flag("--json", p->json, "Print one JSON object");
  on_vision_run(plan, command, p, run_plan);

  auto o = std::make_shared<ArmCameraOptions>();
  auto* cmd = app.add_subcommand("calibrate",
                                 "Identify the arm's errors from its own cameras' images of a fixed board or of "
                                 "natural features (with --measurements or --points: kinegen-calibration)");
  add_robot_options(cmd, o->robot);
  as_glob_input(cmd->add_option("--images", o->images, "Left-camera images of a fixed board or scene (glob; sorted order)"))
      ->required();
  as_glob_input(
      cmd->add_option("--right-images", o->right_images, "Right-camera images, paired with the left ones in sorted order"));
  cmd->add_option("--poses", o->poses,
                  "CSV of the joint values (q1..qn, rad) of each image, same order; with --loop, a header of URDF joint names")
      ->required();
  cmd->add_option("--cameras", o->cameras, "Camera file (intrinsics, stereo extrinsics); the camera mount is written into it")
      ->required();
  as_output(cmd->add_option("--cameras-out", o->cameras_out, "Write the camera file with the camera mount here instead"));
  cmd->add_option("--board", o->board, "Inner corners COLSxROWS (default 9x6)");
  cmd->add_option("--square", o->square, "Square size (length unit); needed with a board")->check(finite_in(1e-6, 1e6));
  cmd->add_flag("--features", o->features,
                "No board: natural features (SIFT) of whatever the cameras see, their positions "
                "identified with the arm; needs --right-images and the mount's design value in --cameras");
  cmd->add_option("--touches", o->touches,
                  "CSV q1..qn,corner: the tool point held on a board corner (row-major index), "
                  "which ties the tool to the cameras");
  cmd->add_option("--terms", o->terms, "Joint terms: none, compliance, harmonics or all");
  cmd->add_option("--pixel-noise", o->pixel_noise,
                  "The detector's noise (px, default 0.2): a fit whose reprojection RMS is "
                  "more than 5 times it is refused")
      ->check(finite_in(1e-3, 100));
  cmd->add_option("--touch-play", o->touch_play,
                  "The touches' play (RMS, length unit; default 0.05 mm): touches more than 5 "
                  "times it from their corners are refused")
      ->check(finite_in(1e-9, 1e6));
  cmd->add_option("--joint", o->joints, "With --loop: NAME=VALUE for a joint of the loop the --poses file has no column for");
  as_output(cmd->add_option("--out", o->out, "Write the calibrated robot file"));
  add_parameter_options(cmd, o->parameters);
  as_output(cmd->add_option("--report", o->report,
                            "Write report.html and report.json (reprojection per view, parameters, "
                            "what the cameras cannot identify, the camera mount, the arm in 3D) here"));
  cmd->add_flag("--json", o->json, "Print one JSON object");
  on_vision_run(cmd, command, o, run);
}

}  // namespace kinegen::cli
