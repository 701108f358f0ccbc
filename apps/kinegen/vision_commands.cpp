#include "arguments.hpp"
#include "cli.hpp"
#include "helper_commands.hpp"
#include "vision_inputs.hpp"

#include <fmt/format.h>

#include <fmt/ranges.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/demo/demo.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/camera_calibration.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/vision/triangulation.hpp"
#include "kinegen/pipelines/stereo_arm.hpp"

namespace kinegen::cli {

namespace kv = kinegen::vision;
using json = nlohmann::ordered_json;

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
  if (o.quick) {
    options.calibration_poses = o.joint_calibration == "cameras" ? 40 : 30;
    options.board_views = o.joint_calibration == "cameras" ? 10 : 8;  // the intrinsics carry into the arm's calibration
    options.hand_eye_views = 8;
    options.extra_poses = 4;
    options.supersampling = 2;
  }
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
  {
    const kv::Board board = parse_board(o.board, o.square);
    const std::vector<std::string> left_files = sorted_glob(o.left), right_files = sorted_glob(o.right);
    if (left_files.empty()) throw UsageError(fmt::format("--left: no file matches '{}'", o.left));
    if (left_files.size() != right_files.size()) {
      throw UsageError(fmt::format("--left matches {} files but --right matches {}: images must come in pairs",
                                   left_files.size(), right_files.size()));
    }
    const kv::StereoBoardViews found = kv::find_board_pairs(board, left_files, right_files);
    json views = json::array();
    for (std::size_t i = 0; i < left_files.size(); ++i) {
      views.push_back({{"left", left_files[i]}, {"right", right_files[i]}, {"left_board", found.left[i].has_value()},
                       {"right_board", found.right[i].has_value()}});
    }
    const auto result = kv::calibrate_stereo(board, found.left, found.right, found.left_size, found.right_size);
    kv::StereoRig rig = result.rig;
    rig.length_unit = o.unit;
    kv::write_camera_file(o.out, rig);
    auto cam = [](const kv::CameraCalibration& c) {
      return json{{"focal_px", {c.camera.fx, c.camera.fy}}, {"principal_point_px", {c.camera.cx, c.camera.cy}},
                  {"distortion", {c.camera.distortion(0), c.camera.distortion(1), c.camera.distortion(2), c.camera.distortion(3), c.camera.distortion(4)}},
                  {"rms_px", c.rms_px}, {"views", c.view_rms_px.size()}};
    };
    if (o.json) {
      std::cout << json{{"units", {{"length", o.unit}, {"pixels", "px"}}}, {"left", cam(result.left)}, {"right", cam(result.right)},
                        {"stereo_rms_px", result.stereo_rms_px}, {"pairs", result.pairs}, {"baseline", rig.baseline()},
                        {"out", o.out}, {"images", views}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << fmt::format("left:  {} views, RMS {:.3f} px, focal ({:.2f}, {:.2f}) px, principal point ({:.2f}, {:.2f}) px\n",
                               result.left.view_rms_px.size(), result.left.rms_px, rig.left.fx, rig.left.fy, rig.left.cx, rig.left.cy);
      std::cout << fmt::format("right: {} views, RMS {:.3f} px, focal ({:.2f}, {:.2f}) px, principal point ({:.2f}, {:.2f}) px\n",
                               result.right.view_rms_px.size(), result.right.rms_px, rig.right.fx, rig.right.fy, rig.right.cx,
                               rig.right.cy);
      std::cout << fmt::format("stereo: {} pairs, RMS {:.3f} px, baseline {:.4f} {}\nwrote {}\n", result.pairs, result.stereo_rms_px,
                               rig.baseline(), o.unit, o.out);
    }
    return 0;
  }
}

int run_match(const MatchCommandOptions& o) {
  {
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
    if (o.json) {
      json inliers = json::array();
      for (const auto& m : result.inliers) inliers.push_back({{"first", {m.first_px.x(), m.first_px.y()}}, {"second", {m.second_px.x(), m.second_px.y()}}});
      json matrix = json::array();
      for (int i = 0; i < 3; ++i) matrix.push_back({result.matrix(i, 0), result.matrix(i, 1), result.matrix(i, 2)});
      std::cout << json{{"units", {{"pixels", "px"}}}, {"model", kv::to_string(result.model)},
                        {"keypoints", {result.keypoints_first, result.keypoints_second}}, {"tentative", result.tentative},
                        {"hough_clusters", result.clusters}, {"clustered", result.clustered}, {"inliers", result.inliers.size()},
                        {"rms_error_px", result.rms_error_px}, {"matrix", matrix}, {"matches", inliers}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << fmt::format("keypoints {} / {}, tentative {}, in Hough clusters {} ({} clusters), {} inliers ({} model, RMS {:.3f} px)\n",
                               result.keypoints_first, result.keypoints_second, result.tentative, result.clustered, result.clusters,
                               result.inliers.size(), kv::to_string(result.model), result.rms_error_px);
      for (int i = 0; i < 3; ++i) std::cout << fmt::format("  {:14.8g} {:14.8g} {:14.8g}\n", result.matrix(i, 0), result.matrix(i, 1), result.matrix(i, 2));
    }
    return 0;
  }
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
  return pipelines::locate_points(*arm.robot, arm.q, arm.eps, rig, read_image(left_file, &rig.left), read_image(right_file, &rig.right));
}

}  // namespace

int run_locate(const LocateOptions& o) {
  {
    const ArmState arm = arm_state(o.robot, o.calibration, o.q);
    const auto rig = read_rig(o.cameras, arm.robot->model());
    if (!rig.has_tool_from_left) throw UsageError(o.cameras + ": no tool_from_left (the camera mount): run hand-eye calibration first");
    const pipelines::LocatedPoints located = locate_points(arm, rig, o.left, o.right);
    const std::string unit = to_string(arm.robot->model().length_unit);
    json points = json::array();
    for (std::size_t i = 0; i < located.points.size(); ++i) {
      const auto& t = located.points[i];
      const Eigen::Vector3d sigma = t.covariance.diagonal().cwiseSqrt();
      points.push_back({{"pixel", {located.pixels[i].x(), located.pixels[i].y()}}, {"point", {t.point.x(), t.point.y(), t.point.z()}},
                        {"sigma", {sigma.x(), sigma.y(), sigma.z()}}});
      if (!o.json) {
        std::cout << fmt::format("({:7.1f}, {:7.1f}) px -> ({:10.6g}, {:10.6g}, {:10.6g}) +- ({:.3g}, {:.3g}, {:.3g})\n",
                                 located.pixels[i].x(), located.pixels[i].y(), t.point.x(), t.point.y(), t.point.z(), sigma.x(),
                                 sigma.y(), sigma.z());
      }
    }
    if (o.json) {
      std::cout << json{{"units", {{"length", unit}, {"pixels", "px"}}}, {"frame", "robot base"},
                        {"pixel_sigma_px", located.sigma}, {"points", points}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << fmt::format("{} points in the base frame ({}), 1-sigma from {:.2f} px pixel noise (camera mount "
                               "uncertainty not included)\n",
                               located.points.size(), unit, located.sigma);
    }
    return 0;
  }
}

int run_reach(const ReachCommandOptions& o) {
  {
    const auto pick_values = parse_numbers(o.pixel, 2, "--pixel");
    const Eigen::Vector2d pick(pick_values[0], pick_values[1]);
    const ArmState arm = arm_state(o.robot, o.calibration, o.q);
    const auto rig = read_rig(o.cameras, arm.robot->model());
    if (!rig.has_tool_from_left) throw UsageError(o.cameras + ": no tool_from_left (the camera mount): run hand-eye calibration first");
    if (pick.x() < 0 || pick.y() < 0 || pick.x() > rig.left.size.width - 1 || pick.y() > rig.left.size.height - 1) {
      throw UsageError(fmt::format("--pixel: ({}, {}) is outside the {}x{} left image", pick.x(), pick.y(),
                                   rig.left.size.width, rig.left.size.height));
    }
    const pipelines::LocatedPoints located = locate_points(arm, rig, o.left, o.right);
    std::vector<Eigen::Vector3d> points;
    for (const auto& t : located.points) points.push_back(t.point);
    const std::string unit = to_string(arm.robot->model().length_unit);
    auto refuse = [&](const std::string& reason) {
      if (o.json) {
        std::cout << json{{"units", {{"length", unit}, {"angle", "rad"}}}, {"reachable", false}, {"reason", reason}}.dump(2) << "\n";
      } else {
        std::cout << "cannot reach: " << reason << "\n";
      }
      return 1;
    };
    const pipelines::ReachResult reach =
        pipelines::reach_pixel(*arm.robot, arm.eps, arm.q, located.pixels, points, pick, located.views[0]);
    if (!reach.reached()) return refuse(reach.refusal);
    const auto& surface = reach.surface;
    const Eigen::Vector3d& approach = reach.approach;
    const IkResult& refined = reach.ik;
    const int chosen = reach.chosen;
    const auto& s = refined.solutions[chosen];
    if (o.json) {
      std::cout << json{{"units", {{"length", unit}, {"angle", "rad"}}},
                        {"reachable", true},
                        {"point", {surface->point.x(), surface->point.y(), surface->point.z()}},
                        {"approach", {approach.x(), approach.y(), approach.z()}},
                        {"surface_normal", {surface->normal.x(), surface->normal.y(), surface->normal.z()}},
                        {"surface_points", surface->support},
                        {"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())},
                        {"position_residual", s.position_residual},
                        {"solutions", refined.solutions.size()}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << fmt::format("point ({:.3f}, {:.3f}, {:.3f}) {} from {} surface points; q = [{:.6f}] rad ({} of {} IK "
                               "solutions, residual {:.2g} {})\n",
                               surface->point.x(), surface->point.y(), surface->point.z(), unit, surface->support,
                               fmt::join(std::vector<double>(s.q.data(), s.q.data() + s.q.size()), ", "), chosen + 1,
                               refined.solutions.size(), s.position_residual, unit);
    }
    return 0;
  }
}

int run_hand_eye(const HandEyeOptions& o) {
  {
    const kv::Board board = parse_board(o.board, o.square);
    auto robot = load_robot(o.robot);
    const Eigen::VectorXd eps = apply_calibration(robot, o.calibration);
    const std::string file_unit = kv::read_camera_file(o.cameras).length_unit;
    kv::StereoRig rig = read_rig(o.cameras, robot->model());  // --square and the arm's poses are in the robot's unit
    const std::vector<Eigen::VectorXd> qs = read_configurations(o.poses, robot->model());
    std::vector<std::string> files, no_right;
    match_images(o.images, "", o.poses, qs.size(), files, no_right);
    const pipelines::HandEyeViews seen = pipelines::hand_eye_views(*robot, eps, qs, files, rig.left, board);
    json views = json::array();
    for (std::size_t i = 0; i < files.size(); ++i) views.push_back({{"image", files[i]}, {"board", static_cast<bool>(seen.found[i])}});
    if (const std::string problem = pipelines::board_scale_problem(robot->model(), rig.left, board, seen.corners); !problem.empty()) {
      throw option_error(std::invalid_argument(problem), {{"square", "--square"}});
    }
    const kv::HandEyeResult result = kv::calibrate_hand_eye(rig.left, board, seen.tools, seen.corners);
    rig.has_tool_from_left = true;
    rig.tool_from_left = result.tool_from_camera;
    const std::string target = o.out.empty() ? o.cameras : o.out;
    kv::write_camera_file(target, kv::in_length_unit(rig, file_unit));  // the file keeps its unit
    const Eigen::Vector3d t = result.tool_from_camera.translation();
    const Eigen::Matrix<double, 6, 6>& c = result.tool_from_camera_covariance;
    if (o.json) {
      json methods;
      for (const auto& [name, pose] : result.by_method) {
        methods[name] = {{"translation", {pose.translation().x(), pose.translation().y(), pose.translation().z()}}};
      }
      std::cout << json{{"units", {{"length", rig.length_unit}, {"pixels", "px"}}},
                        {"views", result.views},
                        {"rms_px", result.rms_px},
                        {"tool_from_left_translation", {t.x(), t.y(), t.z()}},
                        {"translation_sigma", {std::sqrt(c(3, 3)), std::sqrt(c(4, 4)), std::sqrt(c(5, 5))}},
                        {"rotation_sigma_rad", {std::sqrt(c(0, 0)), std::sqrt(c(1, 1)), std::sqrt(c(2, 2))}},
                        {"opencv_methods", methods},
                        {"images", views},
                        {"out", target}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << fmt::format("hand-eye from {} of {} images: RMS {:.3f} px; A_C translation ({:.3f}, {:.3f}, {:.3f}) +- ({:.3f}, "
                               "{:.3f}, {:.3f}) {}\nwrote {}\n",
                               result.views, files.size(), result.rms_px, t.x(), t.y(), t.z(), std::sqrt(c(3, 3)),
                               std::sqrt(c(4, 4)), std::sqrt(c(5, 5)), rig.length_unit, target);
    }
    return 0;
  }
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
  auto* demo_cmd =
      app.add_subcommand("demo", helper_description("demo"));
  demo_cmd->add_option("ROBOT", demo->robot, "Robot (the scene is built for the TA-40)")->required();
  as_output(demo_cmd->add_option("--out", demo->out, "Report directory (default out/demo)"));
  demo_cmd->add_option("--seed", demo->seed, "Seed of the hidden errors, the scene and the noise");
  demo_cmd->add_option("--pixel", demo->pixel, "Operator's pick u,v in the left image (default: valve V-102's hub)");
  demo_cmd->add_option("--joint-calibration", demo->joint_calibration,
                       "cameras (the arm's own stereo rig and a board on the site, default) or tracker (a laser tracker)")
      ->check(CLI::IsMember({"cameras", "tracker"}));
  demo_cmd->add_flag("--quick", demo->quick, "Smaller run (fewer views, 2x2 anti-aliasing), as in the test suite");
  demo_cmd->add_flag("--json", demo->json, "Print one JSON object");
  on_vision_run(demo_cmd, command, demo, run_demo);

  auto cams = std::make_shared<CamerasOptions>();
  auto* cams_cmd = app.add_subcommand("calibrate-cameras", helper_description("calibrate-cameras"));
  as_glob_input(cams_cmd->add_option("--left", cams->left, "Left images (glob, e.g. 'left*.jpg')"))->required();
  as_glob_input(cams_cmd->add_option("--right", cams->right, "Right images (glob), paired with the left ones in sorted order"))->required();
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
