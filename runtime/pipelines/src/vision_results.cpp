#include "kinegen/pipelines/vision_results.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace kinegen::pipelines {

namespace kv = kinegen::vision;
using json = nlohmann::ordered_json;

namespace {

json camera_json(const kv::CameraCalibration& c) {
  const auto& d = c.camera.distortion;
  return {{"focal_px", {c.camera.fx, c.camera.fy}},
          {"principal_point_px", {c.camera.cx, c.camera.cy}},
          {"distortion", {d(0), d(1), d(2), d(3), d(4)}},
          {"rms_px", c.rms_px},
          {"views", c.view_rms_px.size()}};
}

std::string camera_line(const char* name, const kv::CameraCalibration& c, const kv::Camera& camera) {
  return fmt::format("{} {} views, RMS {:.3f} px, focal ({:.2f}, {:.2f}) px, principal point ({:.2f}, {:.2f}) px\n", name,
                     c.view_rms_px.size(), c.rms_px, camera.fx, camera.fy, camera.cx, camera.cy);
}

json xyz(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::vector<double> values(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

StereoCalibrationRun calibrate_cameras(const kv::Board& board, const std::vector<std::string>& left_files,
                                       const std::vector<std::string>& right_files, const std::string& length_unit) {
  if (left_files.empty() || left_files.size() != right_files.size()) {
    throw std::invalid_argument(
        fmt::format("images: {} left and {} right files: they must come in pairs", left_files.size(), right_files.size()));
  }
  StereoCalibrationRun run{left_files, right_files, kv::find_board_pairs(board, left_files, right_files), {}, {}};
  run.result = kv::calibrate_stereo(board, run.found.left, run.found.right, run.found.left_size, run.found.right_size);
  run.rig = run.result.rig;
  run.rig.length_unit = length_unit;
  return run;
}

std::string stereo_calibration_json(const StereoCalibrationRun& run, const std::string& out) {
  json views = json::array();
  for (std::size_t i = 0; i < run.left_files.size(); ++i) {
    views.push_back({{"left", run.left_files[i]},
                     {"right", run.right_files[i]},
                     {"left_board", run.found.left[i].has_value()},
                     {"right_board", run.found.right[i].has_value()}});
  }
  const kv::StereoCalibration& r = run.result;
  return json{{"units", {{"length", run.rig.length_unit}, {"pixels", "px"}}},
              {"left", camera_json(r.left)},
              {"right", camera_json(r.right)},
              {"stereo_rms_px", r.stereo_rms_px},
              {"pairs", r.pairs},
              {"baseline", run.rig.baseline()},
              {"out", out},
              {"images", views}}
             .dump(2) +
         "\n";
}

std::string stereo_calibration_text(const StereoCalibrationRun& run, const std::string& out) {
  const kv::StereoCalibration& r = run.result;
  return camera_line("left: ", r.left, run.rig.left) + camera_line("right:", r.right, run.rig.right) +
         fmt::format("stereo: {} pairs, RMS {:.3f} px, baseline {:.4f} {}\nwrote {}\n", r.pairs, r.stereo_rms_px,
                     run.rig.baseline(), run.rig.length_unit, out);
}

std::string match_json(const kv::MatchResult& result) {
  json inliers = json::array();
  for (const auto& m : result.inliers) {
    inliers.push_back({{"first", {m.first_px.x(), m.first_px.y()}}, {"second", {m.second_px.x(), m.second_px.y()}}});
  }
  json matrix = json::array();
  for (int i = 0; i < 3; ++i) matrix.push_back({result.matrix(i, 0), result.matrix(i, 1), result.matrix(i, 2)});
  return json{{"units", {{"pixels", "px"}}},
              {"model", kv::to_string(result.model)},
              {"keypoints", {result.keypoints_first, result.keypoints_second}},
              {"tentative", result.tentative},
              {"hough_clusters", result.clusters},
              {"clustered", result.clustered},
              {"inliers", result.inliers.size()},
              {"rms_error_px", result.rms_error_px},
              {"matrix", matrix},
              {"matches", inliers}}
             .dump(2) +
         "\n";
}

std::string match_text(const kv::MatchResult& r) {
  std::string text = fmt::format(
      "keypoints {} / {}, tentative {}, in Hough clusters {} ({} clusters), {} inliers ({} model, RMS "
      "{:.3f} px)\n",
      r.keypoints_first, r.keypoints_second, r.tentative, r.clustered, r.clusters, r.inliers.size(), kv::to_string(r.model),
      r.rms_error_px);
  for (int i = 0; i < 3; ++i)
    text += fmt::format("  {:14.8g} {:14.8g} {:14.8g}\n", r.matrix(i, 0), r.matrix(i, 1), r.matrix(i, 2));
  return text;
}

std::string located_points_json(const LocatedPoints& located, const std::string& length_unit) {
  json points = json::array();
  for (std::size_t i = 0; i < located.points.size(); ++i) {
    const auto& t = located.points[i];
    points.push_back({{"pixel", {located.pixels[i].x(), located.pixels[i].y()}},
                      {"point", xyz(t.point)},
                      {"sigma", xyz(t.covariance.diagonal().cwiseSqrt())}});
  }
  return json{{"units", {{"length", length_unit}, {"pixels", "px"}}},
              {"frame", "robot base"},
              {"pixel_sigma_px", located.sigma},
              {"points", points}}
             .dump(2) +
         "\n";
}

std::string located_points_text(const LocatedPoints& located, const std::string& length_unit) {
  std::string text;
  for (std::size_t i = 0; i < located.points.size(); ++i) {
    const auto& t = located.points[i];
    const Eigen::Vector3d sigma = t.covariance.diagonal().cwiseSqrt();
    text += fmt::format("({:7.1f}, {:7.1f}) px -> ({:10.6g}, {:10.6g}, {:10.6g}) +- ({:.3g}, {:.3g}, {:.3g})\n",
                        located.pixels[i].x(), located.pixels[i].y(), t.point.x(), t.point.y(), t.point.z(), sigma.x(), sigma.y(),
                        sigma.z());
  }
  return text + fmt::format(
                    "{} points in the base frame ({}), 1-sigma from {:.2f} px pixel noise (camera mount uncertainty not "
                    "included)\n",
                    located.points.size(), length_unit, located.sigma);
}

std::string reach_json(const ReachResult& reach, const std::string& length_unit) {
  const json units = {{"length", length_unit}, {"angle", "rad"}};
  if (!reach.reached()) return json{{"units", units}, {"reachable", false}, {"reason", reach.refusal}}.dump(2) + "\n";
  const auto& surface = *reach.surface;
  const IkSolution& s = reach.ik.solutions[reach.chosen];
  return json{{"units", units},
              {"reachable", true},
              {"point", xyz(surface.point)},
              {"approach", xyz(reach.approach)},
              {"surface_normal", xyz(surface.normal)},
              {"surface_points", surface.support},
              {"q", values(s.q)},
              {"position_residual", s.position_residual},
              {"solutions", reach.ik.solutions.size()}}
             .dump(2) +
         "\n";
}

std::string reach_text(const ReachResult& reach, const std::string& length_unit) {
  if (!reach.reached()) return "cannot reach: " + reach.refusal + "\n";
  const auto& surface = *reach.surface;
  const IkSolution& s = reach.ik.solutions[reach.chosen];
  return fmt::format(
      "point ({:.3f}, {:.3f}, {:.3f}) {} from {} surface points; q = [{:.6f}] rad ({} of {} IK solutions, residual "
      "{:.2g} {})\n",
      surface.point.x(), surface.point.y(), surface.point.z(), length_unit, surface.support, fmt::join(values(s.q), ", "),
      reach.chosen + 1, reach.ik.solutions.size(), s.position_residual, length_unit);
}

HandEyeRun calibrate_hand_eye_from_images(const Robot& robot, const Eigen::VectorXd& eps, const std::vector<Eigen::VectorXd>& qs,
                                          const std::vector<std::string>& images, const kv::Camera& camera, const kv::Board& board) {
  HandEyeRun run{images, hand_eye_views(robot, eps, qs, images, camera, board), {}};
  if (const std::string problem = board_scale_problem(robot.model(), camera, board, run.seen.corners); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  run.result = kv::calibrate_hand_eye(camera, board, run.seen.tools, run.seen.corners);
  return run;
}

std::string hand_eye_json(const HandEyeRun& run, const std::string& length_unit, const std::string& out) {
  const kv::HandEyeResult& r = run.result;
  const Eigen::Matrix<double, 6, 6>& c = r.tool_from_camera_covariance;
  json views = json::array();
  for (std::size_t i = 0; i < run.images.size(); ++i)
    views.push_back({{"image", run.images[i]}, {"board", static_cast<bool>(run.seen.found[i])}});
  json methods;
  for (const auto& [name, pose] : r.by_method) methods[name] = {{"translation", xyz(pose.translation())}};
  return json{{"units", {{"length", length_unit}, {"pixels", "px"}}},
              {"views", r.views},
              {"rms_px", r.rms_px},
              {"tool_from_left_translation", xyz(r.tool_from_camera.translation())},
              {"translation_sigma", {std::sqrt(c(3, 3)), std::sqrt(c(4, 4)), std::sqrt(c(5, 5))}},
              {"rotation_sigma_rad", {std::sqrt(c(0, 0)), std::sqrt(c(1, 1)), std::sqrt(c(2, 2))}},
              {"opencv_methods", methods},
              {"images", views},
              {"out", out}}
             .dump(2) +
         "\n";
}

std::string hand_eye_text(const HandEyeRun& run, const std::string& length_unit, const std::string& out) {
  const kv::HandEyeResult& r = run.result;
  const Eigen::Vector3d t = r.tool_from_camera.translation();
  const Eigen::Matrix<double, 6, 6>& c = r.tool_from_camera_covariance;
  return fmt::format(
      "hand-eye from {} of {} images: RMS {:.3f} px; camera mount (A_C) translation ({:.3f}, {:.3f}, {:.3f}) +- ({:.3f}, {:.3f}, "
      "{:.3f}) {}\nwrote {}\n",
      r.views, run.images.size(), r.rms_px, t.x(), t.y(), t.z(), std::sqrt(c(3, 3)), std::sqrt(c(4, 4)), std::sqrt(c(5, 5)),
      length_unit, out);
}

CameraViews board_view_design(const kv::StereoRig& rig, const kv::Board& board, const Eigen::Isometry3d& tool_from_camera,
                              const Eigen::Isometry3d& world_from_board) {
  CameraViews design;
  design.cameras = rig_cameras(rig);
  design.target = board.corners();
  design.tool_from_camera = tool_from_camera;
  design.world_from_target = world_from_board;
  return design;
}

}  // namespace kinegen::pipelines
