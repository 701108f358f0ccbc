#include "kinegen/demo/demo.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/solver.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/camera_calibration.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/sim/scene.hpp"
#include "kinegen/vision/triangulation.hpp"
#include "kinegen/pipelines/stereo_arm.hpp"

namespace kinegen::demo {

namespace kv = kinegen::vision;
namespace ksim = kinegen::sim;
using json = nlohmann::ordered_json;

namespace {

constexpr double kDeg = M_PI / 180;

class Stopwatch {
 public:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// The rig as designed (what an uncalibrated pipeline assumes): ideal lenses,
// exact 20 mm baseline, the bracket's drawing dimensions.
kv::StereoRig design_rig(int width) {
  kv::StereoRig rig = ksim::seed_rig(width);
  for (kv::Camera* c : {&rig.left, &rig.right}) {
    c->fx = c->fy = 100.0 / 36.0 * width;
    c->cx = (c->size.width - 1) / 2.0;
    c->cy = (c->size.height - 1) / 2.0;
    c->distortion.setZero();
  }
  rig.right_from_left = Eigen::Isometry3d::Identity();
  rig.right_from_left.translation() = Eigen::Vector3d(-20, 0, 0);
  // The bracket as drawn: square to the tool, and a few millimetres from where
  // it was actually mounted.
  rig.tool_from_left.linear().setIdentity();
  rig.tool_from_left.translation() += Eigen::Vector3d(3, -2, 4);
  return rig;
}

json pose_json(const Eigen::Isometry3d& p) {
  json r = json::array(), t = json::array();
  for (int i = 0; i < 3; ++i) {
    json row = json::array();
    for (int j = 0; j < 3; ++j) row.push_back(p.linear()(i, j));
    r.push_back(row);
    t.push_back(p.translation()(i));
  }
  return {{"rotation", r}, {"translation", t}};
}

json vec_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

double pose_angle_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() / kDeg;
}

// Runs gnuplot on a script; false when gnuplot is missing or fails.
bool gnuplot(const std::filesystem::path& dir, const std::string& name, const std::string& script) {
  const auto path = dir / (name + ".gp");
  std::ofstream(path) << "set terminal pngcairo size 900,520 font 'Sans,11'\nset output '" << (dir / (name + ".png")).string()
                      << "'\n"
                      << script;
  const std::string command = fmt::format("gnuplot '{}' > /dev/null 2>&1", path.string());
  if (std::system(command.c_str()) == 0) return true;
  // Debian's gnuplot-nox has no cairo terminal; the GD one draws the same plot.
  std::ofstream(path) << "set terminal png size 900,520\nset output '" << (dir / (name + ".png")).string() << "'\n" << script;
  return std::system(command.c_str()) == 0;
}

struct Stage {
  std::string name;
  double seconds;
  std::string figure;
};

}  // namespace

json run_demo(const DemoOptions& o, const std::function<void(const std::string&)>& progress) {
  namespace fs = std::filesystem;
  const fs::path out(o.out_dir);
  Stopwatch total;
  std::vector<Stage> stages;
  json report;
  report["units"] = {{"length", "mm"}, {"angle", "deg"}, {"pixels", "px"}};
  report["seed"] = o.seed;
  auto robot = load_robot(o.robot);
  const ChainModel& model = robot->model();
  if (model.dof() != 6 || to_string(model.length_unit) != std::string("mm")) {
    throw std::invalid_argument(fmt::format("the demo's scene is built for a 6-joint arm in millimetres (the TA-40); '{}' is not",
                                            model.name));
  }
  const int image_height = o.image_width * 2 / 3;
  if (o.pixel && (o.pixel->x() < 0 || o.pixel->y() < 0 || o.pixel->x() > o.image_width - 1 || o.pixel->y() > image_height - 1)) {
    throw std::invalid_argument(fmt::format("--pixel: ({}, {}) is outside the {}x{} left image", o.pixel->x(), o.pixel->y(),
                                            o.image_width, image_height));
  }
  fs::create_directories(out);
  report["robot"] = {{"name", model.name}, {"backend", robot->backend()}};
  std::mt19937_64 rng(o.seed);

  // ---- The hidden truth -------------------------------------------------
  const Eigen::VectorXd eps_true = draw_errors(model, 1.0, 0.25 * kDeg, rng);  // machining and assembly errors
  const kv::StereoRig rig_true = ksim::seed_rig(o.image_width);
  const kv::StereoRig rig_design = design_rig(o.image_width);
  Eigen::VectorXd q_work(6);
  q_work << 30 * kDeg, 70 * kDeg, -90 * kDeg, 0, 110 * kDeg, 90 * kDeg;
  auto true_left_pose = [&](const Eigen::VectorXd& q) { return robot->fk_errors(q, eps_true) * rig_true.tool_from_left; };
  // Joint angles that put the left camera at a wanted pose (as far as the
  // designed mount tells): the operator drives the arm by camera poses.
  auto joints_for_camera = [&](const Eigen::Isometry3d& camera) -> std::optional<Eigen::VectorXd> {
    IkOptions ik;
    ik.current = q_work;
    const IkResult r = solve_ik(*robot, camera * rig_design.tool_from_left.inverse(), ik);
    if (!r.reachable) return std::nullopt;
    const int k = choose_solution(model, r, q_work);
    if (k < 0 || !r.solutions[k].within_limits) return std::nullopt;
    return r.solutions[k].q;
  };
  // The work site: the panel 1 m ahead of the (true) left camera at the work pose, upright.
  const Eigen::Isometry3d camera_work = true_left_pose(q_work);
  Eigen::Vector3d ahead = camera_work.linear().col(2);
  ahead.z() = 0;
  ahead.normalize();
  Eigen::Isometry3d world_from_site = Eigen::Isometry3d::Identity();
  world_from_site.linear().col(0) = ahead;
  world_from_site.linear().col(2) = Eigen::Vector3d::UnitZ();
  world_from_site.linear().col(1) = Eigen::Vector3d::UnitZ().cross(ahead);
  world_from_site.translation() = camera_work.translation() + 1000 * ahead;
  const ksim::Scene site = ksim::subsea_site(world_from_site, o.seed);
  ksim::RenderOptions look;
  look.supersampling = o.supersampling;
  look.noise_sigma = 1.5;
  look.haze_per_unit = 2.5e-4;
  look.light = 0.9;

  // ---- 1. Joint calibration ------------------------------------------------
  Stopwatch watch;
  // Pose measurements (a laser tracker with a 6-DOF probe): the cameras ride
  // on the tool, so the tool's orientation must be right too, and position
  // measurements leave it unidentified.
  const auto planned = plan_poses(model, Measurement::Pose, o.calibration_poses, ObservabilityIndex::O1, o.seed, 1000);
  std::vector<Eigen::VectorXd> held_out;
  for (int i = 0; i < 30; ++i) held_out.push_back(random_configuration(model, rng));
  SimulationOptions sim;
  sim.kind = Measurement::Pose;
  sim.noise = 0.02;  // laser tracker, mm (orientation: 0.02 mm over the reach)
  const Measurements campaign = simulate_measurements(*robot, eps_true, planned, sim, rng);
  const Measurements validation = simulate_measurements(*robot, eps_true, held_out, sim, rng);
  const CalibrationResult identified = calibrate(*robot, campaign, {});
  const Eigen::VectorXd eps_hat = identified.errors;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(eps_hat.size());
  const ErrorStatistics nominal_stats = position_errors(*robot, zero, validation);
  const ErrorStatistics calibrated_stats = position_errors(*robot, eps_hat, validation);
  stages.push_back({"joint calibration", watch.seconds(),
                    fmt::format("held-out tool error {:.2f} mm -> {:.3f} mm RMS", nominal_stats.rms, calibrated_stats.rms)});
  progress(fmt::format("[1/6] joint calibration     {:5.1f} s  {}", stages.back().seconds, stages.back().figure));
  {
    std::ofstream data(out / "calibration_errors.dat");
    data << "# pose nominal_mm calibrated_mm\n";
    for (std::size_t i = 0; i < validation.size(); ++i) {
      const double a = (robot->fk_errors(validation.q[i], zero).translation() - validation.position[i]).norm();
      const double b = (robot->fk_errors(validation.q[i], eps_hat).translation() - validation.position[i]).norm();
      data << i + 1 << " " << a << " " << b << "\n";
    }
  }
  {
    // The identified arm as a robot file, for `kinegen reach` on the demo's images.
    std::ofstream file(out / "calibrated.yaml");
    file << calibrated_robot_text(model, eps_hat, fmt::format("identified by kinegen demo (seed {})", o.seed));
  }
  json parameters = json::array();
  for (int i = 0; i < eps_hat.size(); ++i) {
    const bool rotation = (i % 6) >= 3;
    const double scale = rotation ? 1 / kDeg : 1;
    parameters.push_back({{"name", error_parameter_name(i)}, {"unit", rotation ? "deg" : "mm"}, {"true", eps_true(i) * scale},
                          {"identified", eps_hat(i) * scale}, {"stddev", identified.stddev(i) * scale},
                          {"estimated", identified.stddev(i) > 0}});
  }
  report["joint_calibration"] = {
      {"poses", campaign.size()},     {"measurement_noise_mm", sim.noise},
      {"held_out_poses", validation.size()},
      {"nominal_rms_mm", nominal_stats.rms},   {"nominal_max_mm", nominal_stats.max},
      {"calibrated_rms_mm", calibrated_stats.rms}, {"calibrated_max_mm", calibrated_stats.max},
      {"estimated_parameters", identified.identifiability.kept.size()}, {"parameters", parameters}};

  // ---- 2. Camera and hand-eye calibration ----------------------------------
  watch.restart();
  const kv::Board board{9, 6, 20.0};
  // Before the mission: the rig in front of a board at several attitudes.
  std::vector<std::optional<std::vector<Eigen::Vector2d>>> left_views, right_views;
  {
    ksim::Scene lab;
    lab.planes.push_back(ksim::chessboard(board.inner_cols, board.inner_rows, board.square, Eigen::Isometry3d::Identity()));
    lab.background = {200, 200, 200};
    ksim::RenderOptions lab_look;
    lab_look.supersampling = o.supersampling;
    lab_look.noise_sigma = 1.5;
    int k = 0;
    for (const auto& pose :
         ksim::board_viewpoints(Eigen::Isometry3d::Identity(), board.inner_cols, board.inner_rows, board.square, o.board_views, o.seed + 7)) {
      lab_look.seed = ++k;
      const auto left = ksim::render(lab, rig_true.left, pose, lab_look);
      const auto right = ksim::render(lab, rig_true.right, pose * rig_true.right_from_left.inverse(), lab_look);
      if (k == 1) {
        cv::imwrite((out / "board_left.png").string(), left.image);
      }
      left_views.push_back(kv::find_board(left.image, board));
      right_views.push_back(kv::find_board(right.image, board));
    }
  }
  const kv::StereoCalibration cameras = kv::calibrate_stereo(board, left_views, right_views, rig_true.left.size, rig_true.right.size);
  kv::StereoRig rig_hat = cameras.rig;
  // At the site: a board fixed in front of the arm, seen from several arm poses;
  // the tool poses come from the calibrated kinematics.
  Eigen::Isometry3d base_from_board = camera_work;
  base_from_board.translation() = camera_work * Eigen::Vector3d(-80, -50, 900);
  ksim::Scene board_scene;
  board_scene.planes.push_back(ksim::chessboard(board.inner_cols, board.inner_rows, board.square, base_from_board));
  std::vector<Eigen::Isometry3d> tool_poses;
  std::vector<std::vector<Eigen::Vector2d>> hand_eye_corners;
  // The camera orbits the board (up to 15 degrees off the work pose's line
  // of sight, rolled by up to 10): rotations about several axes, the board in view.
  const Eigen::Vector3d board_centre = base_from_board * Eigen::Vector3d(80, 50, 0);
  std::uniform_real_distribution<double> orbit(-15 * kDeg, 15 * kDeg), roll(-10 * kDeg, 10 * kDeg);
  for (int i = 0; i < 3 * o.hand_eye_views && static_cast<int>(hand_eye_corners.size()) < o.hand_eye_views; ++i) {
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(orbit(rng), camera_work.linear().col(0)) *
                                  Eigen::AngleAxisd(orbit(rng), camera_work.linear().col(1)))
                                     .toRotationMatrix();
    Eigen::Isometry3d wanted = Eigen::Isometry3d::Identity();
    wanted.linear() = turn * camera_work.linear() * Eigen::AngleAxisd(roll(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    wanted.translation() = board_centre - wanted.linear().col(2) * 900;
    const auto q = joints_for_camera(wanted);
    if (!q) continue;
    ksim::RenderOptions board_look = look;
    board_look.seed = 100 + i;
    const auto found = kv::find_board(ksim::render(board_scene, rig_true.left, true_left_pose(*q), board_look).image, board);
    if (!found) continue;
    tool_poses.push_back(robot->fk_errors(*q, eps_hat));
    hand_eye_corners.push_back(*found);
  }
  const kv::HandEyeResult hand_eye = kv::calibrate_hand_eye(rig_hat.left, board, tool_poses, hand_eye_corners);
  rig_hat.has_tool_from_left = true;
  rig_hat.tool_from_left = hand_eye.tool_from_camera;
  kv::write_camera_file((out / "cameras.yaml").string(), rig_hat);
  const Eigen::Isometry3d mount_error = rig_true.tool_from_left.inverse() * rig_hat.tool_from_left;
  const Eigen::Isometry3d design_mount_error = rig_true.tool_from_left.inverse() * rig_design.tool_from_left;
  stages.push_back({"camera + hand-eye calibration", watch.seconds(),
                    fmt::format("RMS {:.3f}/{:.3f} px, baseline {:.3f} mm, A_C error {:.2f} mm / {:.3f} deg",
                                cameras.left.rms_px, cameras.right.rms_px, rig_hat.baseline(),
                                mount_error.translation().norm(), pose_angle_deg(rig_true.tool_from_left, rig_hat.tool_from_left))});
  progress(fmt::format("[2/6] cameras and hand-eye  {:5.1f} s  {}", stages.back().seconds, stages.back().figure));
  json methods;
  for (const auto& [name, pose] : hand_eye.by_method) {
    methods[name] = {{"position_error_mm", (rig_true.tool_from_left.inverse() * pose).translation().norm()},
                     {"rotation_error_deg", pose_angle_deg(rig_true.tool_from_left, pose)}};
  }
  auto camera_json = [](const kv::Camera& est, const kv::Camera& truth, const kv::CameraCalibration& c) {
    return json{{"focal_px", {est.fx, est.fy}}, {"true_focal_px", {truth.fx, truth.fy}},
                {"principal_point_px", {est.cx, est.cy}}, {"true_principal_point_px", {truth.cx, truth.cy}},
                {"principal_point_sigma_px", {c.intrinsics_sigma(2), c.intrinsics_sigma(3)}}, {"rms_px", c.rms_px},
                {"views", c.view_rms_px.size()}};
  };
  report["camera_calibration"] = {
      {"board", {{"inner_corners", {board.inner_cols, board.inner_rows}}, {"square_mm", board.square}}},
      {"left", camera_json(rig_hat.left, rig_true.left, cameras.left)},
      {"right", camera_json(rig_hat.right, rig_true.right, cameras.right)},
      {"stereo_rms_px", cameras.stereo_rms_px},
      {"baseline_mm", rig_hat.baseline()},
      {"true_baseline_mm", rig_true.baseline()}};
  report["hand_eye"] = {{"views", hand_eye.views},
                        {"rms_px", hand_eye.rms_px},
                        {"position_error_mm", mount_error.translation().norm()},
                        {"rotation_error_deg", pose_angle_deg(rig_true.tool_from_left, rig_hat.tool_from_left)},
                        {"design_value_error_mm", design_mount_error.translation().norm()},
                        {"design_value_error_deg", pose_angle_deg(rig_true.tool_from_left, rig_design.tool_from_left)},
                        {"opencv_methods", methods}};

  // ---- 3. The stereo pair at the work pose ----------------------------------
  watch.restart();
  const Eigen::Isometry3d true_left = true_left_pose(q_work);
  const Eigen::Isometry3d true_right = true_left * rig_true.right_from_left.inverse();
  ksim::RenderOptions pair_look = look;
  pair_look.seed = 11;
  const auto left = ksim::render(site, rig_true.left, true_left, pair_look);
  pair_look.seed = 12;
  const auto right = ksim::render(site, rig_true.right, true_right, pair_look);
  cv::imwrite((out / "left.png").string(), left.image);
  cv::imwrite((out / "right.png").string(), right.image);
  const kv::Features left_features = kv::detect_sift(left.image), right_features = kv::detect_sift(right.image);
  cv::imwrite((out / "keypoints_left.png").string(), kv::draw_keypoints(left.image, left_features.keypoints));
  cv::imwrite((out / "keypoints_right.png").string(), kv::draw_keypoints(right.image, right_features.keypoints));
  kv::MatchOptions match;
  match.model = kv::MatchModel::Epipolar;
  match.first_camera = rig_hat.left;
  match.second_camera = rig_hat.right;
  match.second_from_first = rig_hat.right_from_left;
  const kv::MatchResult stereo = kv::match_features(left_features, right_features, left.image.size(), match);
  cv::imwrite((out / "matches.png").string(), kv::draw_matches(left.image, right.image, stereo.inliers, 60));
  const double pixel_sigma = std::max(0.1, stereo.rms_error_px);
  stages.push_back({"stereo correspondence", watch.seconds(),
                    fmt::format("{} + {} SIFT keypoints, {} tentative, {} in Hough clusters, {} epipolar inliers",
                                stereo.keypoints_first, stereo.keypoints_second, stereo.tentative, stereo.clustered,
                                stereo.inliers.size())});
  progress(fmt::format("[3/6] stereo correspondence {:5.1f} s  {}", stages.back().seconds, stages.back().figure));
  report["correspondence"] = {{"keypoints_left", stereo.keypoints_first}, {"keypoints_right", stereo.keypoints_second},
                              {"tentative", stereo.tentative},           {"hough_clusters", stereo.clusters},
                              {"clustered", stereo.clustered},           {"inliers", stereo.inliers.size()},
                              {"epipolar_rms_px", stereo.rms_error_px}};

  // ---- 4. Points in the base frame: stereo, then several arm poses -----------
  watch.restart();
  const std::vector<kv::View> pair_views = kinegen::pipelines::rig_views(*robot, q_work, eps_hat, rig_hat);
  std::vector<Eigen::Vector2d> stereo_pixels;
  std::vector<Eigen::Vector3d> stereo_points, truths;
  std::vector<kv::TriangulatedPoint> stereo_tri;
  // Each point's observations (view index -> pixel); views 0 and 1 are the pair.
  std::vector<std::map<int, Eigen::Vector2d>> observed;
  std::map<int, int> inlier_of_point;  // left keypoint index -> point index
  for (const auto& m : stereo.inliers) {
    const auto t = kv::triangulate(pair_views, {m.first_px, m.second_px}, pixel_sigma);
    const auto gt = ksim::ray_hit(site, rig_true.left, true_left, m.first_px);
    if (!t.valid || !gt) continue;
    inlier_of_point[m.first] = static_cast<int>(stereo_points.size());
    stereo_pixels.push_back(m.first_px);
    stereo_points.push_back(t.point);
    stereo_tri.push_back(t);
    truths.push_back(*gt);
    observed.push_back({{0, m.first_px}, {1, m.second_px}});
  }
  std::vector<kv::View> views = pair_views;
  // The camera moved 150 mm sideways or 100 mm up and down, still aimed at the panel centre.
  const double offsets[][2] = {{150, 0}, {-150, 0}, {0, 100}, {0, -100}, {150, 100}, {-150, -100}};
  int used_poses = 0;
  for (int k = 0; k < std::min(o.extra_poses, 6); ++k) {
    const Eigen::Vector3d eye = camera_work * Eigen::Vector3d(offsets[k][0], offsets[k][1], 0);
    const auto maybe_q = joints_for_camera(ksim::look_at(eye, world_from_site.translation(), Eigen::Vector3d::UnitZ()));
    if (!maybe_q) continue;
    const Eigen::VectorXd q = *maybe_q;
    const Eigen::Isometry3d tl = true_left_pose(q);
    ksim::RenderOptions extra_look = look;
    extra_look.seed = 200 + 2 * k;
    const auto l = ksim::render(site, rig_true.left, tl, extra_look);
    extra_look.seed = 201 + 2 * k;
    const auto r = ksim::render(site, rig_true.right, tl * rig_true.right_from_left.inverse(), extra_look);
    const auto extra = kinegen::pipelines::rig_views(*robot, q, eps_hat, rig_hat);
    const int base_index = static_cast<int>(views.size());
    views.push_back(extra[0]);
    views.push_back(extra[1]);
    for (int side = 0; side < 2; ++side) {
      const kv::Features f = kv::detect_sift(side == 0 ? l.image : r.image);
      kv::MatchOptions track = match;
      track.second_camera = side == 0 ? rig_hat.left : rig_hat.right;
      track.second_from_first = extra[side].world_from_camera.inverse() * pair_views[0].world_from_camera;
      try {
        const auto matched = kv::match_features(left_features, f, left.image.size(), track);
        for (const auto& m : matched.inliers) {
          auto it = inlier_of_point.find(m.first);
          if (it != inlier_of_point.end()) observed[it->second][base_index + side] = m.second_px;
        }
      } catch (const kv::VisionError&) {
        // This pose sees too little of the panel; the others still count.
      }
    }
    ++used_poses;
  }
  std::vector<kv::Track> tracks(observed.size());
  for (std::size_t p = 0; p < observed.size(); ++p) {
    for (const auto& [v, px] : observed[p]) {
      tracks[p].views.push_back(v);
      tracks[p].pixels.push_back(px);
    }
  }
  double residual_sigma = pixel_sigma;
  auto multi = kv::bundle_adjust_points(views, tracks, pixel_sigma, &residual_sigma);
  // The camera poses (kinematics + A_C) are not exact: the residuals say how
  // much noise the observations really carry; scale the covariances to it.
  const double variance_factor = std::max(1.0, std::pow(residual_sigma / pixel_sigma, 2));
  for (auto& m : multi) m.covariance *= variance_factor;
  // The mount's uncertainty is common to every view: it does not show in the
  // residuals and must be added.
  // So is the principal point's: a shift of it turns every ray by
  // shift / focal, like a rotation of the camera about its x and y axes.
  Eigen::Matrix<double, 6, 6> mount = hand_eye.tool_from_camera_covariance;
  const Eigen::Vector4d& s_in = cameras.left.intrinsics_sigma;
  const Eigen::Matrix3d pp_rotation =
      Eigen::Vector3d(std::pow(s_in(3) / rig_hat.left.fy, 2), std::pow(s_in(2) / rig_hat.left.fx, 2), 0).asDiagonal();
  mount.topLeftCorner<3, 3>() += rig_hat.tool_from_left.linear() * pp_rotation * rig_hat.tool_from_left.linear().transpose();
  const Eigen::Isometry3d tool_at_work = robot->fk_errors(q_work, eps_hat);
  for (auto& m : multi) {
    if (m.valid) m.covariance += kv::mount_covariance(tool_at_work, rig_hat.tool_from_left, mount, m.point);
  }
  for (std::size_t p = 0; p < stereo_tri.size(); ++p) {
    stereo_tri[p].covariance += kv::mount_covariance(tool_at_work, rig_hat.tool_from_left, mount, stereo_tri[p].point);
  }
  // Accuracy against the hidden ground truth.
  double stereo_sq = 0, multi_sq = 0, stereo_depth_sigma = 0;
  int n_points = 0, stereo_within = 0, multi_within = 0, multi_views_sum = 0, rejected = 0;
  std::vector<double> stereo_abs, multi_abs;
  auto within3 = [](const Eigen::Vector3d& e, const Eigen::Matrix3d& c) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
    return (eig.eigenvectors().transpose() * e).cwiseQuotient(eig.eigenvalues().cwiseSqrt()).cwiseAbs().maxCoeff() <= 3;
  };
  {
    std::ofstream data(out / "points.dat");
    data << "# index depth_mm stereo_error_mm stereo_3sigma_mm multiview_error_mm multiview_3sigma_mm\n";
    for (std::size_t p = 0; p < stereo_points.size(); ++p) {
      // Tracks the views disagree on (a match on an occluding edge, or a
      // wrong match along the epipolar line) are rejected.
      if (!multi[p].valid || tracks[p].views.size() < 3 || multi[p].rms_reprojection_px > 3 * pixel_sigma) {
        ++rejected;
        continue;
      }
      const Eigen::Vector3d es = stereo_points[p] - truths[p], em = multi[p].point - truths[p];
      stereo_sq += es.squaredNorm();
      stereo_abs.push_back(es.norm());
      multi_abs.push_back(em.norm());
      multi_sq += em.squaredNorm();
      stereo_within += within3(es, stereo_tri[p].covariance);
      multi_within += within3(em, multi[p].covariance);
      const double s3 = 3 * std::sqrt(stereo_tri[p].covariance.eigenvalues().real().maxCoeff());
      const double m3 = 3 * std::sqrt(multi[p].covariance.eigenvalues().real().maxCoeff());
      stereo_depth_sigma += s3 / 3;
      multi_views_sum += static_cast<int>(tracks[p].views.size());
      const double depth = (pair_views[0].world_from_camera.inverse() * truths[p]).z();
      data << n_points + 1 << " " << depth << " " << es.norm() << " " << s3 << " " << em.norm() << " " << m3 << "\n";
      ++n_points;
    }
  }
  if (n_points == 0) throw std::runtime_error("no point could be triangulated at the work pose");
  const double stereo_rms = std::sqrt(stereo_sq / n_points), multi_rms = std::sqrt(multi_sq / n_points);
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double stereo_median = median(stereo_abs), multi_median = median(multi_abs);
  stages.push_back({"base-frame points", watch.seconds(),
                    fmt::format("{} points: stereo {:.1f} mm RMS, {} poses {:.2f} mm RMS ({} inconsistent tracks rejected)",
                                n_points, stereo_rms, used_poses + 1, multi_rms, rejected)});
  progress(fmt::format("[4/6] base-frame points     {:5.1f} s  {}", stages.back().seconds, stages.back().figure));
  report["points"] = {{"count", n_points},
                      {"pixel_sigma_px", pixel_sigma},
                      {"rejected_tracks", rejected},
                      {"stereo_rms_error_mm", stereo_rms},
                      {"stereo_median_error_mm", stereo_median},
                      {"multiview_median_error_mm", multi_median},
                      {"stereo_within_3_sigma", static_cast<double>(stereo_within) / n_points},
                      {"stereo_mean_largest_sigma_mm", stereo_depth_sigma / n_points},
                      {"multiview_residual_sigma_px", residual_sigma},
                      {"multiview_poses", used_poses + 1},
                      {"multiview_mean_views_per_point", static_cast<double>(multi_views_sum) / n_points},
                      {"multiview_rms_error_mm", multi_rms},
                      {"multiview_within_3_sigma", static_cast<double>(multi_within) / n_points},
                      {"camera_pose_at_work", pose_json(pair_views[0].world_from_camera)}};

  // ---- 5. The operator's target and IK on the calibrated arm ----------------
  watch.restart();
  Eigen::Vector2d pick;
  std::string target_name = "operator's pixel";
  if (o.pixel) {
    pick = *o.pixel;
  } else {
    const auto& hub = site.targets[1];  // valve V-102
    pick = kv::project(rig_true.left, Eigen::Vector3d(true_left.inverse() * hub.world)).array().round();
    target_name = hub.name;
  }
  if (pick.x() < 0 || pick.y() < 0 || pick.x() > o.image_width - 1 || pick.y() > left.image.rows - 1) {
    throw std::invalid_argument(fmt::format("--pixel: ({}, {}) is outside the {}x{} left image", pick.x(), pick.y(), o.image_width,
                                            left.image.rows));
  }
  const auto truth_point = ksim::ray_hit(site, rig_true.left, true_left, pick);
  if (!truth_point) throw std::invalid_argument("--pixel: the picked pixel shows open water: there is nothing to reach");
  std::vector<Eigen::Vector3d> multi_points;
  std::vector<Eigen::Vector2d> multi_pixels;
  // Each point's best estimate: multi-view where its track is consistent,
  // the stereo pair's where it was seen from the work pose only.
  for (std::size_t p = 0; p < multi.size(); ++p) {
    const bool consistent = multi[p].valid && tracks[p].views.size() >= 3 && multi[p].rms_reprojection_px <= 3 * pixel_sigma;
    if (!consistent && tracks[p].views.size() >= 3) continue;  // the views disagree: a bad match
    multi_points.push_back(consistent ? multi[p].point : stereo_points[p]);
    multi_pixels.push_back(stereo_pixels[p]);
  }
  std::string why;
  const auto surface = kv::surface_point_at_pixel(multi_pixels, multi_points, pick, pair_views[0], 30, &why);
  if (!surface) throw std::runtime_error(why);
  const std::optional<Eigen::Vector3d> target_point = surface->point;
  // Approach along the viewing direction, horizontal: the tool pushes into the panel.
  const Eigen::Vector3d approach = world_from_site.linear().col(0);
  const Eigen::Isometry3d target = target_from_point(*target_point, approach, 0);
  IkOptions ik;
  ik.current = q_work;
  const IkResult nominal_ik = solve_ik(*robot, target, ik);
  if (!nominal_ik.reachable) {
    throw std::runtime_error(fmt::format("the target is unreachable ({:.1f} mm outside the workspace)", nominal_ik.distance_outside));
  }
  const IkResult calibrated_ik = refine_for_errors(*robot, eps_hat, target, nominal_ik, ik);
  const int chosen = choose_solution(model, calibrated_ik, q_work);
  if (chosen < 0) throw std::runtime_error("no IK solution of the target lies within the joint limits");
  const Eigen::VectorXd q_command = calibrated_ik.solutions[chosen].q;
  stages.push_back({"target and IK", watch.seconds(),
                    fmt::format("{} at pixel ({:.0f}, {:.0f}): {} IK solutions, chosen #{}", target_name, pick.x(), pick.y(),
                                calibrated_ik.solutions.size(), chosen + 1)});
  progress(fmt::format("[5/6] target and IK         {:5.1f} s  {}", stages.back().seconds, stages.back().figure));

  // ---- 6. Execution on the true arm, and the nominal pipeline ----------------
  watch.restart();
  const Eigen::Vector3d reached = robot->fk_errors(q_command, eps_true).translation();
  const double calibrated_miss = (reached - *truth_point).norm();
  // Nominal: no joint calibration, the designed cameras and mount, stereo only.
  std::string nominal_status = "ok";
  double nominal_miss = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d nominal_point = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  {
    kv::MatchOptions nominal_match = match;
    nominal_match.first_camera = rig_design.left;
    nominal_match.second_camera = rig_design.right;
    nominal_match.second_from_first = rig_design.right_from_left;
    nominal_match.threshold_px = 3.0;  // the design model is off by a pixel or two
    const auto nominal_views = kinegen::pipelines::rig_views(*robot, q_work, zero, rig_design);
    std::vector<Eigen::Vector2d> px;
    std::vector<Eigen::Vector3d> pts;
    try {
      const auto nominal_pairs = kv::match_features(left_features, right_features, left.image.size(), nominal_match);
      for (const auto& m : nominal_pairs.inliers) {
        const auto t = kv::triangulate(nominal_views, {m.first_px, m.second_px}, 0.5);
        if (!t.valid) continue;
        px.push_back(m.first_px);
        pts.push_back(t.point);
      }
      std::string nominal_why;
      const auto p = kv::surface_point_at_pixel(px, pts, pick, nominal_views[0], 30, &nominal_why);
      if (!p) throw std::runtime_error(nominal_why);
      nominal_point = p->point;
      const IkResult n_ik = solve_ik(*robot, target_from_point(p->point, approach, 0), ik);
      const int n_chosen = n_ik.reachable ? choose_solution(model, n_ik, q_work) : -1;
      if (n_chosen < 0) throw std::runtime_error("unreachable");
      nominal_miss = (robot->fk_errors(n_ik.solutions[n_chosen].q, eps_true).translation() - *truth_point).norm();
    } catch (const std::exception& e) {
      nominal_status = e.what();
    }
  }
  stages.push_back({"execution on the true arm", watch.seconds(),
                    fmt::format("tool lands {:.2f} mm from the target (nominal pipeline: {:.1f} mm)", calibrated_miss, nominal_miss)});
  progress(fmt::format("[6/6] execution             {:5.1f} s  {}", stages.back().seconds, stages.back().figure));
  {
    cv::Mat marked = left.image.clone();
    cv::drawMarker(marked, cv::Point2d(pick.x(), pick.y()), cv::Scalar(0, 255, 0), cv::MARKER_CROSS, 40, 2, cv::LINE_AA);
    const Eigen::Vector3d reached_cam = true_left.inverse() * reached;
    const Eigen::Vector2d reached_px = kv::project(rig_true.left, reached_cam);
    cv::drawMarker(marked, cv::Point2d(reached_px.x(), reached_px.y()), cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS, 24, 2,
                   cv::LINE_AA);
    cv::putText(marked, "target (green) / true tool (red)", {20, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(255, 255, 255), 2,
                cv::LINE_AA);
    cv::imwrite((out / "target.png").string(), marked);
  }
  report["work_pose_rad"] = vec_json(q_work);
  report["reach"] = {{"target", target_name},
                     {"pixel", {pick.x(), pick.y()}},
                     {"true_point_mm", vec_json(*truth_point)},
                     {"estimated_point_mm", vec_json(*target_point)},
                     {"estimate_error_mm", (*target_point - *truth_point).norm()},
                     {"ik_method", calibrated_ik.method},
                     {"ik_solutions", calibrated_ik.solutions.size()},
                     {"commanded_joints_deg", vec_json(q_command / kDeg)},
                     {"true_tool_position_mm", vec_json(reached)},
                     {"calibrated_miss_mm", calibrated_miss},
                     {"nominal_pipeline", {{"status", nominal_status}, {"estimated_point_mm", vec_json(nominal_point)},
                                           {"miss_mm", nominal_miss}}},
                     {"improvement", nominal_miss / calibrated_miss}};

  // ---- Plots (gnuplot) ------------------------------------------------------
  const bool plotted_calibration = gnuplot(out, "calibration_errors",
                                           "set title 'Tool position error on held-out poses (true arm vs model)'\n"
                                           "set xlabel 'pose'\nset ylabel 'error (mm)'\nset logscale y\nset grid\n"
                                           "set style fill solid 0.6\nset boxwidth 0.4\n"
                                           "plot '" + (out / "calibration_errors.dat").string() +
                                               "' using ($1-0.2):2 with boxes title 'nominal model', '' using ($1+0.2):3 with boxes "
                                               "title 'calibrated model'\n");
  const bool plotted_points = gnuplot(out, "points",
                                      "set title 'Triangulated panel points against ground truth'\n"
                                      "set xlabel 'depth from the left camera (mm)'\nset ylabel 'error (mm)'\nset logscale y\n"
                                      "set grid\nplot '" + (out / "points.dat").string() +
                                          "' using 2:3 with points pt 7 ps 0.5 title 'stereo pair: error', "
                                          "'' using 2:4 with points pt 1 ps 0.5 title 'stereo pair: 3 sigma (largest axis)', "
                                          "'' using 2:5 with points pt 7 ps 0.5 title 'multi-view: error', "
                                          "'' using 2:6 with points pt 1 ps 0.5 title 'multi-view: 3 sigma'\n");
  json stage_list = json::array();
  for (const auto& s : stages) stage_list.push_back({{"stage", s.name}, {"seconds", s.seconds}, {"figure", s.figure}});
  report["stages"] = stage_list;
  report["total_seconds"] = total.seconds();
  report["images"] = {"left.png", "right.png", "keypoints_left.png", "keypoints_right.png", "matches.png", "target.png",
                      "board_left.png"};
  if (plotted_calibration) report["images"].push_back("calibration_errors.png");
  if (plotted_points) report["images"].push_back("points.png");
  {
    std::ofstream file(out / "report.json.tmp");
    file << report.dump(2) << "\n";
  }
  fs::rename(out / "report.json.tmp", out / "report.json");

  // ---- HTML -------------------------------------------------------------------
  std::string html = R"(<!doctype html><html><head><meta charset="utf-8"><title>kinegen: TA-40 calibrated vision pipeline</title>
<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}img{max-width:100%;border:1px solid #ccc}
table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}
th{background:#eee}.pair img{width:49%}h2{border-bottom:2px solid #468;margin-top:1.6em}.big{font-size:130%}</style></head><body>
)";
  html += fmt::format("<h1>TA-40: from an image point to the tool on the target</h1><p>Simulated subsea work site, seed {}; the "
                      "arm's kinematic errors, the cameras and their mount are hidden from every estimation step. Lengths in mm. "
                      "Total run time {:.1f} s.</p>",
                      o.seed, total.seconds());
  html += fmt::format("<p class='big'>The true tool lands <b>{:.2f} mm</b> from the operator's target; the nominal pipeline "
                      "(no calibration, stereo only) misses by <b>{:.1f} mm</b> ({:.0f}x worse).</p>",
                      calibrated_miss, nominal_miss, nominal_miss / calibrated_miss);
  html += "<table><tr><th>stage</th><th>time (s)</th><th style='text-align:left'>result</th></tr>";
  for (const auto& s : stages) html += fmt::format("<tr><td style='text-align:left'>{}</td><td>{:.1f}</td><td style='text-align:left'>{}</td></tr>", s.name, s.seconds, s.figure);
  html += "</table>";
  html += fmt::format("<h2>1. Joint calibration (seed 4.4)</h2><p>{} planned poses (observability O1), tool poses measured "
                      "(laser tracker with a 6-DOF probe, {:.2f} mm noise); {} of {} error parameters identifiable and estimated. On {} held-out poses the tool "
                      "position error drops from {:.2f} mm to {:.3f} mm RMS (max {:.2f} -> {:.3f}).</p>",
                      campaign.size(), sim.noise, identified.identifiability.kept.size(), eps_hat.size(), validation.size(),
                      nominal_stats.rms, calibrated_stats.rms, nominal_stats.max, calibrated_stats.max);
  if (plotted_calibration) html += "<img src='calibration_errors.png' alt='calibration errors'>";
  html += "<details><summary>Identified parameters against the hidden truth</summary><table><tr><th>parameter</th><th>unit</th>"
          "<th>true</th><th>identified</th><th>std. dev.</th></tr>";
  for (const auto& p : parameters) {
    if (!p["estimated"].get<bool>()) continue;
    html += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.4f}</td><td>{:.4f}</td><td>{:.4f}</td></tr>", p["name"].get<std::string>(),
                        p["unit"].get<std::string>(), p["true"].get<double>(), p["identified"].get<double>(), p["stddev"].get<double>());
  }
  html += "</table><p>Parameters not listed are not identifiable from pose measurements; their effect is absorbed by "
          "the listed ones (see <code>kinegen model ta40 --measure pose</code>), so an identified value differs from its "
          "true one by what it absorbs, well beyond its standard deviation: the figure that matters is the held-out "
          "tool error above.</p></details>";
  html += fmt::format("<h2>2. Cameras and hand-eye (seed 4.7)</h2><p>Zhang's method on {} board views per camera: left RMS "
                      "{:.3f} px, right {:.3f} px; focal {:.1f} px (true {:.1f}); baseline {:.3f} mm (true {:.3f}). Hand-eye from "
                      "{} arm poses (poses from the calibrated kinematics): A_C within {:.3f} mm and {:.4f} deg of the truth; "
                      "the bracket's drawing value is off by {:.2f} mm and {:.2f} deg.</p><img src='board_left.png' style='width:45%'>",
                      cameras.left.view_rms_px.size(), cameras.left.rms_px, cameras.right.rms_px, rig_hat.left.fx, rig_true.left.fx,
                      rig_hat.baseline(), rig_true.baseline(), hand_eye.views, mount_error.translation().norm(),
                      pose_angle_deg(rig_true.tool_from_left, rig_hat.tool_from_left), design_mount_error.translation().norm(),
                      pose_angle_deg(rig_true.tool_from_left, rig_design.tool_from_left));
  html += "<h2>3. The stereo pair at the work site (seed 4.8)</h2><div class='pair'><img src='left.png'> <img src='right.png'></div>";
  html += fmt::format("<p>SIFT: {} and {} keypoints (Figure 33):</p><div class='pair'><img src='keypoints_left.png'> "
                      "<img src='keypoints_right.png'></div><p>{} tentative matches (ratio test), {} in Hough clusters, {} "
                      "consistent with the calibrated epipolar geometry (RMS {:.2f} px); numbered lines as in Figure 34:</p>"
                      "<img src='matches.png'>",
                      stereo.keypoints_first, stereo.keypoints_second, stereo.tentative, stereo.clustered, stereo.inliers.size(),
                      stereo.rms_error_px);
  html += fmt::format("<h2>4. Points in the base frame (Eq. 4.6.2) and the multi-view refinement</h2><p>{} points. With the "
                      "stereo pair alone (20 mm baseline) the error is {:.1f} mm RMS; with {} arm poses ({:.1f} views per point on "
                      "average, camera poses from the calibrated kinematics, Ceres bundle adjustment of the points) it is {:.2f} "
                      "mm. Within their predicted 3-sigma bounds: stereo {:.1f} %, multi-view {:.1f} %.</p>",
                      n_points, stereo_rms, used_poses + 1, static_cast<double>(multi_views_sum) / n_points, multi_rms,
                      100.0 * stereo_within / n_points, 100.0 * multi_within / n_points);
  if (plotted_points) html += "<img src='points.png' alt='point errors'>";
  html += fmt::format("<h2>5-6. The operator's target, IK and execution</h2><p>Target: {} at pixel ({:.0f}, {:.0f}); estimated "
                      "point {:.2f} mm from the true surface point. IK ({}): {} solutions on the calibrated arm, the chosen one "
                      "(elbow up, joint 1 in [-10, 90] deg, nearest to the work pose) commands q = [{:.3f}] deg.</p>"
                      "<p class='big'>On the true arm the tool lands {:.2f} mm from the target; nominal pipeline: {:.1f} mm "
                      "({}).</p><img src='target.png'>",
                      target_name, pick.x(), pick.y(), (*target_point - *truth_point).norm(), calibrated_ik.method,
                      calibrated_ik.solutions.size(), fmt::join(std::vector<double>(q_command.data(), q_command.data() + 6), ", "),
                      calibrated_miss, nominal_miss, nominal_status);
  html += "<h2>From the demo to a real arm</h2><p>Provide the robot file (DH table), a measurement campaign "
          "(<code>kinegen calibrate</code>), board images for <code>kinegen calibrate-cameras</code>, and use "
          "<code>kinegen reach</code> with a real stereo pair.</p></body></html>\n";
  {
    std::ofstream file(out / "report.html.tmp");
    file << html;
  }
  fs::rename(out / "report.html.tmp", out / "report.html");
  return report;
}

}  // namespace kinegen::demo
