// Stages 1 and 2: joint calibration from simulated laser-tracker poses, then
// camera, stereo and hand-eye calibration.
#include <fmt/format.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "stages.hpp"

namespace kinegen::demo {

namespace {

json parameter_table(const World& world, const JointCalibration& c) {
  json parameters = json::array();
  for (int i = 0; i < c.eps_hat.size(); ++i) {
    const bool rotation = is_rotation_parameter(i);
    const double scale = rotation ? 1 / kDeg : 1;
    parameters.push_back({{"name", error_parameter_name(i)},
                          {"unit", rotation ? "deg" : "mm"},
                          {"true", world.eps_true(i) * scale},
                          {"identified", c.eps_hat(i) * scale},
                          {"stddev", c.identified.stddev(i) * scale},
                          {"estimated", c.identified.stddev(i) > 0}});
  }
  return parameters;
}

}  // namespace

JointCalibration calibrate_joints(Run& run, const World& world) {
  const DemoOptions& o = run.options;
  const Robot& robot = *world.robot;
  Stopwatch watch;
  // Pose measurements (a laser tracker with a 6-DOF probe): the cameras ride
  // on the tool, so the tool's orientation must be right too, and position
  // measurements leave it unidentified.
  const auto planned = plan_poses(world.model(), Measurement::Pose, o.calibration_poses, ObservabilityIndex::O1, o.seed, 1000);
  std::vector<Eigen::VectorXd> held_out;
  for (int i = 0; i < 30; ++i) held_out.push_back(random_configuration(world.model(), run.rng));
  SimulationOptions sim;
  sim.kind = Measurement::Pose;
  sim.noise = 0.02;            // laser tracker, mm (orientation: 0.02 mm over the reach)
  sim.terms = world.sag_true;  // the arm sags; the tracker sees it
  const Measurements campaign = simulate_measurements(robot, world.eps_true, planned, sim, run.rng);
  const Measurements validation = simulate_measurements(robot, world.eps_true, held_out, sim, run.rng);
  JointCalibration c;
  // Sag is no geometric error: the joint terms are kept where cross-validation says they help.
  CalibrationOptions options;
  options.terms = JointTermSet::Auto;
  c.identified = calibrate(robot, campaign, options);
  c.eps_hat = c.identified.errors;
  c.arm = with_joint_terms(load_robot(o.robot), c.identified.joint_terms);
  c.poses = campaign.size();
  c.held_out = validation.size();
  c.noise = sim.noise;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.eps_hat.size());
  c.nominal = position_errors(robot, zero, validation);
  c.calibrated = position_errors(*c.arm, c.eps_hat, validation);
  run.finish("joint calibration", "joint calibration", watch,
             fmt::format("held-out tool error {:.2f} mm -> {:.3f} mm RMS", c.nominal.rms, c.calibrated.rms));
  {
    std::ofstream data(run.out / "calibration_errors.dat");
    data << "# pose nominal_mm calibrated_mm\n";
    for (std::size_t i = 0; i < validation.size(); ++i) {
      const double a = (robot.fk_errors(validation.q[i], zero).translation() - validation.position[i]).norm();
      const double b = (c.arm->fk_errors(validation.q[i], c.eps_hat).translation() - validation.position[i]).norm();
      data << i + 1 << " " << a << " " << b << "\n";
    }
  }
  // The identified arm as a robot file, for `kinegen reach` on the demo's images.
  std::ofstream(run.out / "calibrated.yaml") << calibrated_robot_text(
      world.model(), c.eps_hat, c.identified.joint_terms, fmt::format("identified by kinegen demo (seed {})", o.seed));
  c.parameters = parameter_table(world, c);
  run.report["joint_calibration"] = {
      {"instrument", "tracker"},
      {"poses", c.poses},
      {"measurement_noise_mm", c.noise},
      {"held_out_poses", c.held_out},
      {"nominal_rms_mm", c.nominal.rms},
      {"nominal_max_mm", c.nominal.max},
      {"calibrated_rms_mm", c.calibrated.rms},
      {"calibrated_max_mm", c.calibrated.max},
      {"estimated_parameters", c.identified.identifiability.kept.size()},
      {"parameters", c.parameters},
      {"joint_terms", report::joint_terms_json(c.identified)},
      {"true_compliance", std::vector<double>(world.sag_true.compliance.data(), world.sag_true.compliance.data() + 6)}};
  return c;
}

// Before the mission: the rig in front of a board at several attitudes.
vision::StereoCalibration lab_calibration(Run& run, const World& world) {
  const DemoOptions& o = run.options;
  std::vector<std::optional<std::vector<Eigen::Vector2d>>> left_views, right_views;
  sim::Scene lab;
  lab.planes.push_back(sim::chessboard(kBoard.inner_cols, kBoard.inner_rows, kBoard.square, Eigen::Isometry3d::Identity()));
  lab.background = {200, 200, 200};
  sim::RenderOptions lab_look;
  lab_look.supersampling = o.supersampling;
  lab_look.noise_sigma = 1.5;
  int k = 0;
  for (const auto& pose : sim::board_viewpoints(Eigen::Isometry3d::Identity(), kBoard.inner_cols, kBoard.inner_rows,
                                                kBoard.square, o.board_views, o.seed + 7)) {
    lab_look.seed = ++k;
    const auto left = sim::render(lab, world.rig_true.left, pose, lab_look);
    const auto right = sim::render(lab, world.rig_true.right, pose * world.rig_true.right_from_left.inverse(), lab_look);
    if (k == 1) cv::imwrite((run.out / "board_left.png").string(), left.image);
    left_views.push_back(vision::find_board(left.image, kBoard));
    right_views.push_back(vision::find_board(right.image, kBoard));
  }
  return vision::calibrate_stereo(kBoard, left_views, right_views, world.rig_true.left.size, world.rig_true.right.size);
}

namespace {

// At the site: a board fixed in front of the arm, seen from several arm poses;
// the tool poses come from the calibrated kinematics. The camera orbits the
// board (up to 15 degrees off the work pose's line of sight, rolled by up to
// 10): rotations about several axes, the board in view.
vision::HandEyeResult site_hand_eye(Run& run, const World& world, const JointCalibration& joints,
                                    const vision::Camera& left_camera) {
  const Eigen::Isometry3d& camera_work = world.camera_work;
  Eigen::Isometry3d base_from_board = camera_work;
  base_from_board.translation() = camera_work * Eigen::Vector3d(-80, -50, 900);
  sim::Scene board_scene;
  board_scene.planes.push_back(sim::chessboard(kBoard.inner_cols, kBoard.inner_rows, kBoard.square, base_from_board));
  std::vector<Eigen::Isometry3d> tool_poses;
  std::vector<std::vector<Eigen::Vector2d>> corners;
  const Eigen::Vector3d board_centre = base_from_board * Eigen::Vector3d(80, 50, 0);
  std::uniform_real_distribution<double> orbit(-15 * kDeg, 15 * kDeg), roll(-10 * kDeg, 10 * kDeg);
  const int views = run.options.hand_eye_views;
  for (int i = 0; i < 3 * views && static_cast<int>(corners.size()) < views; ++i) {
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(orbit(run.rng), camera_work.linear().col(0)) *
                                  Eigen::AngleAxisd(orbit(run.rng), camera_work.linear().col(1)))
                                     .toRotationMatrix();
    Eigen::Isometry3d wanted = Eigen::Isometry3d::Identity();
    wanted.linear() = turn * camera_work.linear() * Eigen::AngleAxisd(roll(run.rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    wanted.translation() = board_centre - wanted.linear().col(2) * 900;
    const auto q = world.joints_for_camera(wanted);
    if (!q) continue;
    sim::RenderOptions look = world.look;
    look.seed = 100 + i;
    const auto found =
        vision::find_board(sim::render(board_scene, world.rig_true.left, world.true_left_pose(*q), look).image, kBoard);
    if (!found) continue;
    tool_poses.push_back(joints.arm->fk_errors(*q, joints.eps_hat));
    corners.push_back(*found);
  }
  return vision::calibrate_hand_eye(left_camera, kBoard, tool_poses, corners);
}

}  // namespace

json camera_json(const vision::Camera& est, const vision::Camera& truth, const vision::CameraCalibration& c) {
  return json{{"focal_px", {est.fx, est.fy}},
              {"true_focal_px", {truth.fx, truth.fy}},
              {"principal_point_px", {est.cx, est.cy}},
              {"true_principal_point_px", {truth.cx, truth.cy}},
              {"principal_point_sigma_px", {c.intrinsics_sigma(2), c.intrinsics_sigma(3)}},
              {"rms_px", c.rms_px},
              {"views", c.view_rms_px.size()}};
}

void report_cameras(Run& run, const World& world, const CameraCalibration& c) {
  json methods;
  for (const auto& [name, pose] : c.hand_eye.by_method) {
    methods[name] = {{"position_error_mm", (world.rig_true.tool_from_left.inverse() * pose).translation().norm()},
                     {"rotation_error_deg", pose_angle_deg(world.rig_true.tool_from_left, pose)}};
  }
  run.report["camera_calibration"] = {
      {"board", {{"inner_corners", {kBoard.inner_cols, kBoard.inner_rows}}, {"square_mm", kBoard.square}}},
      {"left", camera_json(c.rig_hat.left, world.rig_true.left, c.cameras.left)},
      {"right", camera_json(c.rig_hat.right, world.rig_true.right, c.cameras.right)},
      {"stereo_rms_px", c.cameras.stereo_rms_px},
      {"baseline_mm", c.rig_hat.baseline()},
      {"true_baseline_mm", world.rig_true.baseline()}};
  run.report["hand_eye"] = {{"views", c.hand_eye.views},
                            {"rms_px", c.hand_eye.rms_px},
                            {"position_error_mm", c.mount_error_mm},
                            {"rotation_error_deg", c.mount_error_deg},
                            {"design_value_error_mm", c.design_error_mm},
                            {"design_value_error_deg", c.design_error_deg},
                            {"opencv_methods", methods}};
}

CameraCalibration calibrate_cameras(Run& run, const World& world, const JointCalibration& joints) {
  Stopwatch watch;
  CameraCalibration c;
  c.cameras = lab_calibration(run, world);
  c.rig_hat = c.cameras.rig;
  c.hand_eye = site_hand_eye(run, world, joints, c.rig_hat.left);
  c.rig_hat.has_tool_from_left = true;
  c.rig_hat.tool_from_left = c.hand_eye.tool_from_camera;
  vision::write_camera_file((run.out / "cameras.yaml").string(), c.rig_hat);
  const Eigen::Isometry3d& truth = world.rig_true.tool_from_left;
  c.mount_error_mm = (truth.inverse() * c.rig_hat.tool_from_left).translation().norm();
  c.mount_error_deg = pose_angle_deg(truth, c.rig_hat.tool_from_left);
  c.design_error_mm = (truth.inverse() * world.rig_design.tool_from_left).translation().norm();
  c.design_error_deg = pose_angle_deg(truth, world.rig_design.tool_from_left);
  run.finish("camera + hand-eye calibration", "cameras and hand-eye", watch,
             fmt::format("RMS {:.3f}/{:.3f} px, baseline {:.3f} mm, camera mount error {:.2f} mm / {:.3f} deg",
                         c.cameras.left.rms_px, c.cameras.right.rms_px, c.rig_hat.baseline(), c.mount_error_mm, c.mount_error_deg));
  report_cameras(run, world, c);
  return c;
}

}  // namespace kinegen::demo
