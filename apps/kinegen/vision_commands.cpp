// The vision commands: demo, calibrate-cameras, match, locate, reach and hand-eye; their workflows and
// answers are the library's (pipelines/vision_results.hpp).
#include <fmt/format.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "arguments.hpp"
#include "cli.hpp"
#include "helper_commands.hpp"
#include "kinegen/demo/demo.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/pipelines/vision_results.hpp"
#include "vision_inputs.hpp"

namespace kinegen::cli {

namespace kv = kinegen::vision;

namespace {

struct DemoCommandOptions {
  std::string robot, out = "out/demo", pixel, joint_calibration = "cameras";
  std::uint64_t seed = 1;
  bool quick = false, json = false;
};
struct CamerasOptions {
  std::string left, right, board = "9x6", unit = "mm", out;
  double square = 0;
  bool json = false;
};
struct MatchCommandOptions {
  std::string first, second, model = "fundamental", cameras, draw;
  bool json = false;
};
struct LocateOptions {
  RobotArgument robot;
  std::string left, right, q, cameras, calibration;
  bool json = false;
};
struct ReachCommandOptions : LocateOptions {
  std::string pixel;
};
struct HandEyeOptions {
  RobotArgument robot;
  std::string images, poses, cameras, board = "9x6", calibration, out;
  double square = 0;
  bool json = false;
};

}  // namespace

int run_demo(const DemoCommandOptions& o) {
  demo::DemoOptions options;
  options.robot = o.robot;
  options.out_dir = o.out;
  options.seed = o.seed;
  options.joint_calibration = o.joint_calibration;
  if (!o.pixel.empty()) {
    const auto v = parse_numbers(o.pixel, 2, "--pixel");
    options.pixel = Eigen::Vector2d(v[0], v[1]);
  }
  if (o.quick) demo::use_quick_size(options);
  const json report = demo::run_demo(options, [&](const std::string& line) {
    if (!o.json) std::cout << line << std::endl;
  });
  if (o.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << fmt::format("report: {}/report.html (figures in report.json)\n", o.out);
  }
  return 0;
}

int run_calibrate_cameras(const CamerasOptions& o) {
  const kv::Board board = parse_board(o.board, o.square);
  const std::vector<std::string> left_files = sorted_glob(o.left), right_files = sorted_glob(o.right);
  if (left_files.empty()) throw UsageError(fmt::format("--left: no file matches '{}'", o.left));
  if (left_files.size() != right_files.size()) {
    throw UsageError(fmt::format("--left matches {} files but --right matches {}: images must come in pairs", left_files.size(),
                                 right_files.size()));
  }
  const pipelines::StereoCalibrationRun run = pipelines::calibrate_cameras(board, left_files, right_files, o.unit);
  kv::write_camera_file(o.out, run.rig);
  std::cout << (o.json ? pipelines::stereo_calibration_json(run, o.out) : pipelines::stereo_calibration_text(run, o.out));
  return 0;
}

int run_match(const MatchCommandOptions& o) {
  kv::MatchOptions options;
  const std::optional<kv::MatchModel> model = kv::match_model_from_string(o.model);
  if (!model) throw UsageError("--model: expected epipolar, fundamental, homography or affine, given '" + o.model + "'");
  options.model = *model;
  if (!o.cameras.empty()) {
    const auto rig = kv::read_camera_file(o.cameras);
    options.first_camera = rig.left;
    options.second_camera = rig.right;
    options.second_from_first = rig.right_from_left;
  } else if (options.model == kv::MatchModel::Epipolar) {
    throw UsageError("--model epipolar needs --cameras (the calibrated rig)");
  }
  const cv::Mat a = read_image(o.first), b = read_image(o.second);
  const auto result = kv::match_images(a, b, options);
  if (!o.draw.empty() && !cv::imwrite(o.draw, kv::draw_matches(a, b, result.inliers))) {
    throw UsageError(fmt::format("--draw: cannot write {}", o.draw));
  }
  std::cout << (o.json ? pipelines::match_json(result) : pipelines::match_text(result));
  return 0;
}

namespace {

// The robot, its identified errors (zero without a calibration file) and the joint angles.
struct ArmState {
  std::unique_ptr<Robot> robot;
  Eigen::VectorXd eps, q;
};

ArmState arm_state(const RobotArgument& robot, const std::string& calibration, const std::string& q_text) {
  ArmState arm;
  arm.robot = load_robot(robot);
  arm.eps = apply_calibration(arm.robot, calibration);
  arm.q = parse_joints(q_text, arm.robot->model(), false);  // the range and limit checks of every --q
  return arm;
}

pipelines::LocatedPoints locate_points(const ArmState& arm, const kv::StereoRig& rig, const std::string& left_file,
                                       const std::string& right_file) {
  return pipelines::locate_points(*arm.robot, arm.q, arm.eps, rig, read_image(left_file, &rig.left),
                                  read_image(right_file, &rig.right));
}

}  // namespace

int run_locate(const LocateOptions& o) {
  const ArmState arm = arm_state(o.robot, o.calibration, o.q);
  const auto rig = read_rig(o.cameras, arm.robot->model());
  if (!rig.has_tool_from_left)
    throw UsageError(o.cameras + ": no tool_from_left (the camera mount): run hand-eye calibration first");
  const pipelines::LocatedPoints located = locate_points(arm, rig, o.left, o.right);
  const std::string unit = to_string(arm.robot->model().length_unit);
  std::cout << (o.json ? pipelines::located_points_json(located, unit) : pipelines::located_points_text(located, unit));
  return 0;
}

int run_reach(const ReachCommandOptions& o) {
  const auto pick_values = parse_numbers(o.pixel, 2, "--pixel");
  const Eigen::Vector2d pick(pick_values[0], pick_values[1]);
  const ArmState arm = arm_state(o.robot, o.calibration, o.q);
  const auto rig = read_rig(o.cameras, arm.robot->model());
  if (!rig.has_tool_from_left)
    throw UsageError(o.cameras + ": no tool_from_left (the camera mount): run hand-eye calibration first");
  if (pick.x() < 0 || pick.y() < 0 || pick.x() > rig.left.size.width - 1 || pick.y() > rig.left.size.height - 1) {
    throw UsageError(fmt::format("--pixel: ({}, {}) is outside the {}x{} left image", pick.x(), pick.y(), rig.left.size.width,
                                 rig.left.size.height));
  }
  const pipelines::LocatedPoints located = locate_points(arm, rig, o.left, o.right);
  std::vector<Eigen::Vector3d> points;
  for (const auto& t : located.points) points.push_back(t.point);
  const std::string unit = to_string(arm.robot->model().length_unit);
  const pipelines::ReachResult reach =
      pipelines::reach_pixel(*arm.robot, arm.eps, arm.q, located.pixels, points, pick, located.views[0]);
  std::cout << (o.json ? pipelines::reach_json(reach, unit) : pipelines::reach_text(reach, unit));
  return reach.reached() ? 0 : 1;
}

int run_hand_eye(const HandEyeOptions& o) {
  const kv::Board board = parse_board(o.board, o.square);
  auto robot = load_robot(o.robot);
  const Eigen::VectorXd eps = apply_calibration(robot, o.calibration);
  const kv::StereoRig rig = read_rig(o.cameras, robot->model());  // --square and the arm's poses are in the robot's unit
  const std::vector<Eigen::VectorXd> qs = read_configurations(o.poses, robot->model());
  std::vector<std::string> files, no_right;
  match_images(o.images, "", o.poses, qs.size(), files, no_right);
  const pipelines::HandEyeRun run =
      usage_errors([&] { return pipelines::calibrate_hand_eye_from_images(*robot, eps, qs, files, rig.left, board); }, "", "",
                   {{"square", "--square"}});
  const std::string target = o.out.empty() ? o.cameras : o.out;
  write_camera_mount(rig, run.result.tool_from_camera, o.cameras, target);
  std::cout << (o.json ? pipelines::hand_eye_json(run, rig.length_unit, target)
                       : pipelines::hand_eye_text(run, rig.length_unit, target));
  return 0;
}

namespace {

// The options locate and reach share.
void add_arm_camera_options(CLI::App* cmd, LocateOptions& o) {
  add_robot_options(cmd, o.robot);
  cmd->add_option("--left", o.left, "Left image")->required();
  cmd->add_option("--right", o.right, "Right image")->required();
  cmd->add_option("--q", o.q, "Joint values at capture (rad)")->required();
  cmd->add_option("--cameras", o.cameras, "Camera file with tool_from_left")->required();
  cmd->add_option("--calibration", o.calibration, "Calibrated robot file (identified errors)");
  cmd->add_flag("--json", o.json, "Print one JSON object");
}

// locate, reach and hand-eye: the arm and its cameras.
void add_arm_camera_commands(CLI::App& app, Command& command) {
  auto locate = std::make_shared<LocateOptions>();
  auto* locate_cmd = app.add_subcommand("locate", helper_description("locate"));
  add_arm_camera_options(locate_cmd, *locate);
  on_vision_run(locate_cmd, command, locate, run_locate);
  auto reach = std::make_shared<ReachCommandOptions>();
  auto* reach_cmd = app.add_subcommand("reach", helper_description("reach"));
  add_arm_camera_options(reach_cmd, *reach);
  reach_cmd->add_option("--pixel", reach->pixel, "Picked pixel u,v in the left image")->required();
  on_vision_run(reach_cmd, command, reach, run_reach);
  auto he = std::make_shared<HandEyeOptions>();
  auto* he_cmd = app.add_subcommand("hand-eye", helper_description("hand-eye"));
  add_robot_options(he_cmd, he->robot);
  as_glob_input(he_cmd->add_option("--images", he->images, "Left-camera images of a fixed board (glob; sorted order)"))->required();
  he_cmd->add_option("--poses", he->poses, "CSV of the joint values (q1..qn, rad) of each image, same order")->required();
  he_cmd->add_option("--cameras", he->cameras, "Camera file (intrinsics); the camera mount is written into it")->required();
  he_cmd->add_option("--board", he->board, "Inner corners COLSxROWS");
  he_cmd->add_option("--square", he->square, "Square size (length unit)")->required()->check(finite_in(1e-6, 1e6));
  he_cmd->add_option("--calibration", he->calibration, "Calibrated robot file (tool poses from the identified arm)");
  as_output(he_cmd->add_option("--out", he->out, "Camera file to write (default: update --cameras)"));
  he_cmd->add_flag("--json", he->json, "Print one JSON object");
  on_vision_run(he_cmd, command, he, run_hand_eye);
}

}  // namespace

void add_vision_commands(CLI::App& app, Command& command) {
  auto demo = std::make_shared<DemoCommandOptions>();
  auto* demo_cmd = app.add_subcommand("demo", helper_description("demo"));
  demo_cmd->add_option("ROBOT", demo->robot, "Robot (the scene is built for the TA-40)")->required();
  as_output(demo_cmd->add_option("--out", demo->out, "Report directory (default out/demo)"));
  demo_cmd->add_option("--seed", demo->seed, "Seed of the hidden errors, the scene and the noise");
  demo_cmd->add_option("--pixel", demo->pixel, "Operator's pick u,v in the left image (default: valve V-102's hub)");
  demo_cmd
      ->add_option("--joint-calibration", demo->joint_calibration,
                   "cameras (the arm's own stereo rig and a board on the site, default) or tracker (a laser tracker)")
      ->check(CLI::IsMember({"cameras", "tracker"}));
  demo_cmd->add_flag("--quick", demo->quick, "Smaller run (fewer views, 2x2 anti-aliasing), as in the test suite");
  demo_cmd->add_flag("--json", demo->json, "Print one JSON object");
  on_vision_run(demo_cmd, command, demo, run_demo);

  auto cams = std::make_shared<CamerasOptions>();
  auto* cams_cmd = app.add_subcommand("calibrate-cameras", helper_description("calibrate-cameras"));
  as_glob_input(cams_cmd->add_option("--left", cams->left, "Left images (glob, e.g. 'left*.jpg')"))->required();
  as_glob_input(cams_cmd->add_option("--right", cams->right, "Right images (glob), paired with the left ones in sorted order"))
      ->required();
  cams_cmd->add_option("--board", cams->board, "Inner corners COLSxROWS");
  cams_cmd->add_option("--square", cams->square, "Square size (length unit)")->required()->check(finite_in(1e-6, 1e6));
  cams_cmd->add_option("--unit", cams->unit, "Length unit of --square: mm or m")->check(CLI::IsMember({"mm", "m"}));
  as_output(cams_cmd->add_option("--out", cams->out, "Camera file to write"))->required();
  cams_cmd->add_flag("--json", cams->json, "Print one JSON object");
  on_vision_run(cams_cmd, command, cams, run_calibrate_cameras);

  auto match = std::make_shared<MatchCommandOptions>();
  auto* match_cmd = app.add_subcommand("match", helper_description("match"));
  match_cmd->add_option("IMG1", match->first, "First image")->required();
  match_cmd->add_option("IMG2", match->second, "Second image")->required();
  match_cmd->add_option("--model", match->model, "epipolar, fundamental, homography or affine")
      ->check(CLI::IsMember({"epipolar", "fundamental", "homography", "affine"}));
  match_cmd->add_option("--cameras", match->cameras, "Camera file (required for epipolar; undistorts for the others)");
  as_output(match_cmd->add_option("--draw", match->draw, "Write the numbered match lines to this image"));
  match_cmd->add_flag("--json", match->json, "Print one JSON object");
  on_vision_run(match_cmd, command, match, run_match);
  add_arm_camera_commands(app, command);
  add_arm_camera_calibration(app, command);
}

}  // namespace kinegen::cli
