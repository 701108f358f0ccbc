// Stages 1 and 2 with the arm's own cameras (the default): no laser tracker on
// the sea floor. The rig is calibrated in the lab; at the site a board stands
// in front of the arm, both cameras see it from planned arm poses and the tool
// point touches three of its corners; the arm's errors and sag, the mount A_C
// and the board's pose are identified together from the pixels.
#include <fmt/format.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/pipelines/vision_results.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "stages.hpp"

namespace kinegen::demo {

namespace {

// The board on the site, as placed (the truth) and as the operator guesses it
// from the nominal arm and the designed mount (to plan the poses).
struct SiteBoard {
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity(), guess = Eigen::Isometry3d::Identity();
};
SiteBoard site_board(const World& world) {
  Eigen::Isometry3d ahead = Eigen::Isometry3d::Identity();
  ahead.translation() = Eigen::Vector3d(-80, -50, 900);
  return {world.camera_work * ahead, world.robot->fk(world.q_work) * world.rig_design.tool_from_left * ahead};
}

// The tool point pushed onto board corners 0, 8 and 45, twice each from other
// starts, each time within 0.05 mm (RMS) of the corner.
std::vector<TargetTouch> touch_corners(Run& run, const World& world, const Eigen::Isometry3d& board) {
  const ChainModel& model = world.model();
  const std::vector<Eigen::Vector3d> corners = kBoard.corners();
  std::normal_distribution<double> play(0, 0.05 / std::sqrt(3.0));
  std::vector<TargetTouch> out;
  for (int corner : {0, 8, 45}) {
    for (int found = 0, tries = 0; found < 2 && tries < 4000; ++tries) {
      const Eigen::Vector3d goal = board * corners[corner] + Eigen::Vector3d(play(run.rng), play(run.rng), play(run.rng));
      Eigen::VectorXd q = random_configuration(model, run.rng);
      for (int i = 0; i < 60; ++i) {
        q += linalg::min_norm_solve(numeric::jacobian(model, q).topRows(3), goal - world.true_tool(q).translation());
      }
      bool ok = (goal - world.true_tool(q).translation()).norm() < 1e-6;
      for (int j = 0; j < model.dof(); ++j) ok = ok && q[j] >= model.joints[j].lower && q[j] <= model.joints[j].upper;
      if (ok) out.push_back({q, corner}), ++found;
    }
  }
  return out;
}

// Both cameras' views of the board from poses planned on the nominal arm.
std::vector<pipelines::ArmCameraPose> board_views(Run& run, const World& world, const vision::StereoRig& rig,
                                                  const SiteBoard& board) {
  const CameraViews design = pipelines::board_view_design(rig, kBoard, world.rig_design.tool_from_left, board.guess);
  const auto plan = plan_camera_poses(world.model(), design, run.options.calibration_poses, 700, 1150, run.options.seed, 300,
                                      world.q_work, 0.5);  // up to 0.5 rad from the work pose per joint
  sim::Scene scene;
  scene.planes.push_back(sim::chessboard(kBoard.inner_cols, kBoard.inner_rows, kBoard.square, board.truth));
  std::vector<pipelines::ArmCameraPose> poses;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    sim::RenderOptions look = world.look;
    look.seed = 300 + k;
    look.supersampling = std::min(look.supersampling, 2);  // a board's corners need no finer anti-aliasing: 80 images
    const Eigen::Isometry3d left = world.true_left_pose(plan[k]);
    const auto image = sim::render(scene, world.rig_true.left, left, look).image;
    if (k == 0) cv::imwrite((run.out / "site_board_left.png").string(), image);
    poses.push_back(
        {plan[k], vision::find_board(image, kBoard),
         vision::find_board(sim::render(scene, world.rig_true.right, left * world.rig_true.right_from_left.inverse(), look).image,
                            kBoard)});
  }
  return poses;
}

// The held-out tool error against the hidden true arm, in the model's frame, and the mount's error as
// what it is for: the mount that would put the calibrated camera where the true one is.
void judge(Run& run, const World& world, SelfCalibration& s) {
  JointCalibration& j = s.joints;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(j.eps_hat.size());
  Measurements in_world, in_model;  // the true tool at held-out configurations, in either frame
  double mount_mm = 0, mount_deg = 0;
  std::ofstream data(run.out / "calibration_errors.dat");
  data << "# pose nominal_mm calibrated_mm\n";
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXd q = random_configuration(world.model(), run.rng);
    const Eigen::Isometry3d real = world.true_tool(q), model = j.arm->fk_errors(q, j.eps_hat);
    in_world.q.push_back(q), in_world.position.push_back(real.translation());
    in_model.q.push_back(q), in_model.position.push_back(j.model_from_world * real.translation());
    data << k + 1 << " " << (world.robot->fk(q).translation() - real.translation()).norm() << " "
         << (model.translation() - in_model.position.back()).norm() << "\n";
    const Eigen::Isometry3d e =
        s.cameras.rig_hat.tool_from_left.inverse() * model.inverse() * j.model_from_world * real * world.rig_true.tool_from_left;
    mount_mm += e.translation().squaredNorm() / 30;
    mount_deg += std::pow(so3::log(e.linear()).norm() / kDeg, 2) / 30;
  }
  j.nominal = position_errors(*world.robot, zero, in_world);
  j.calibrated = position_errors(*j.arm, j.eps_hat, in_model);  // j.arm applies the identified joint terms
  j.held_out = in_world.size();
  s.cameras.mount_error_mm = std::sqrt(mount_mm);
  s.cameras.mount_error_deg = std::sqrt(mount_deg);
}

}  // namespace

SelfCalibration calibrate_from_own_cameras(Run& run, const World& world) {
  Stopwatch lab_watch;
  SelfCalibration s;
  CameraCalibration& c = s.cameras;
  c.cameras = lab_calibration(run, world);
  c.rig_hat = c.cameras.rig;
  run.finish("camera calibration (lab)", "cameras (lab)", lab_watch,
             fmt::format("RMS {:.3f}/{:.3f} px, baseline {:.3f} mm", c.cameras.left.rms_px, c.cameras.right.rms_px,
                         c.rig_hat.baseline()));
  Stopwatch watch;
  const SiteBoard board = site_board(world);
  const std::vector<pipelines::ArmCameraPose> poses = board_views(run, world, c.rig_hat, board);
  const std::vector<TargetTouch> touches = touch_corners(run, world, board.truth);
  CalibrationOptions options;
  options.terms = JointTermSet::Compliance;  // a hydraulic arm sags: its compliance is identified with the geometry
  const pipelines::ArmCameraResult r =
      pipelines::calibrate_arm_from_cameras(*world.robot, c.rig_hat, kBoard, poses, touches, options);
  JointCalibration& j = s.joints;
  j.instrument = "cameras";
  j.identified = r.calibration.arm;
  j.eps_hat = j.identified.errors;
  j.arm = with_joint_terms(load_robot(run.options.robot), j.identified.joint_terms);
  j.poses = poses.size() - r.board_missing.size();
  j.views = r.views;
  j.touches = touches.size();
  j.reprojection_before_px = r.calibration.rms_before_px;
  j.reprojection_after_px = r.calibration.rms_after_px;
  j.model_from_world = r.calibration.world_from_target * board.truth.inverse();
  c.rig_hat.has_tool_from_left = true;
  c.rig_hat.tool_from_left = r.calibration.tool_from_camera;
  c.hand_eye.tool_from_camera = r.calibration.tool_from_camera;
  c.hand_eye.views = static_cast<int>(j.poses);
  c.hand_eye.rms_px = r.calibration.rms_after_px;
  vision::write_camera_file((run.out / "cameras.yaml").string(), c.rig_hat);
  judge(run, world, s);
  const Eigen::Isometry3d& truth = world.rig_true.tool_from_left;
  c.design_error_mm = (truth.inverse() * world.rig_design.tool_from_left).translation().norm();
  c.design_error_deg = pose_angle_deg(truth, world.rig_design.tool_from_left);
  std::ofstream(run.out / "calibrated.yaml")
      << calibrated_robot_text(world.model(), j.eps_hat, j.identified.joint_terms,
                               fmt::format("identified by kinegen demo from its own cameras (seed {})", run.options.seed));
  run.finish(
      "joint calibration (own cameras)", "joints from own cameras", watch,
      fmt::format(
          "{} stereo poses: {:.2f} -> {:.3f} px, held-out tool error {:.2f} -> {:.3f} mm, camera mount {:.2f} mm / {:.3f} deg",
          j.poses, j.reprojection_before_px, j.reprojection_after_px, j.nominal.rms, j.calibrated.rms, c.mount_error_mm,
          c.mount_error_deg));
  json not_identifiable = json::array();
  for (const ErrorParameter& p : j.identified.identifiability.parameters) {
    if (!p.kept) not_identifiable.push_back({{"name", p.name}, {"rule", p.rule}, {"explanation", p.explanation}});
  }
  run.report["joint_calibration"] = {
      {"instrument", "cameras"},
      {"poses", j.poses},
      {"views", j.views},
      {"touches", j.touches},
      {"board_not_found", r.board_missing.size()},
      {"reprojection_rms_before_px", j.reprojection_before_px},
      {"reprojection_rms_after_px", j.reprojection_after_px},
      {"touch_rms_mm", r.calibration.touch_rms},
      {"held_out_poses", j.held_out},
      {"nominal_rms_mm", j.nominal.rms},
      {"nominal_max_mm", j.nominal.max},
      {"calibrated_rms_mm", j.calibrated.rms},
      {"calibrated_max_mm", j.calibrated.max},
      {"estimated_parameters", j.identified.identifiability.kept.size()},
      {"not_identifiable", not_identifiable},
      {"joint_terms", report::joint_terms_json(j.identified)},
      {"true_compliance", std::vector<double>(world.sag_true.compliance.data(), world.sag_true.compliance.data() + 6)}};
  report_cameras(run, world, c);
  return s;
}

}  // namespace kinegen::demo
