// The arm calibrated from its own cameras' images of natural features, with a
// known truth: the TA-40 with hidden errors and the seed's stereo rig sees the
// rendered subsea work site (a textured panel, valve plates, a rock wall; no
// board) from 30 arm poses planned around the work pose. SIFT features are
// matched to the first image and identified with the arm's errors and the
// mount. Judged on held-out arm motions (the camera's motion between two
// configurations: what no choice of world frame changes).
#include <gtest/gtest.h>

#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/sim/scene.hpp"

namespace {

using namespace kinegen;
constexpr double kDeg = M_PI / 180;

TEST(ArmFeatures, RenderedViewsOfTheWorkSiteCalibrateTheArmWithoutABoard) {
  const auto robot = load_robot("ta40");
  const ChainModel& model = robot->model();
  std::mt19937_64 rng(21);
  const Eigen::VectorXd truth = draw_errors(model, 1.0, 0.25 * kDeg, rng), zero = Eigen::VectorXd::Zero(truth.size());
  const vision::StereoRig rig_true = sim::seed_rig(960);
  vision::StereoRig rig = rig_true;  // the lab's intrinsics; the mount as designed, 1.5 mm and 0.3 degrees off
  rig.tool_from_left.translation() += Eigen::Vector3d(1.0, -1.0, 0.5);
  rig.tool_from_left.linear() = rig.tool_from_left.linear() * so3::exp(Eigen::Vector3d(0.003, -0.003, 0.002));
  auto true_left = [&](const Eigen::VectorXd& q) { return robot->fk_errors(q, truth) * rig_true.tool_from_left; };
  Eigen::VectorXd q_work(6);
  q_work << 30 * kDeg, 70 * kDeg, -90 * kDeg, 0, 110 * kDeg, 90 * kDeg;
  // The site 1 m ahead of the left camera at the work pose, upright (as in the demo).
  const sim::Scene scene = sim::subsea_site(sim::site_ahead(true_left(q_work), 1000), 4);
  // Poses that keep the valve hubs in view of both cameras and in focus (planned on the nominal arm).
  CameraViews design;
  design.cameras = pipelines::rig_cameras(rig);
  design.tool_from_camera = rig.tool_from_left;
  for (const sim::ScenePoint& p : scene.targets) design.target.push_back(p.world);
  const auto plan = plan_camera_poses(model, design, 30, 700, 1300, 3, 300, q_work, 0.3);
  sim::RenderOptions look;
  look.supersampling = 2;
  look.noise_sigma = 1.5;
  look.haze_per_unit = 2.5e-4;
  std::vector<pipelines::ArmImages> poses;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    look.seed = 100 + k;
    const Eigen::Isometry3d left = true_left(plan[k]);
    poses.push_back({plan[k], sim::render(scene, rig_true.left, left, look).image,
                     sim::render(scene, rig_true.right, left * rig_true.right_from_left.inverse(), look).image});
  }
  const pipelines::ArmFeatureResult r = pipelines::calibrate_arm_from_features(*robot, rig, poses, {});
  const CameraArmCalibration& c = r.calibration;
  ASSERT_TRUE(c.arm.converged()) << c.arm.warnings.front();
  // Held out: the left camera's motion between two random configurations near the work pose.
  std::uniform_real_distribution<double> near(-0.4, 0.4);
  double nominal = 0, calibrated = 0;
  for (int k = 0; k < 30; ++k) {
    Eigen::VectorXd a = q_work, b = q_work;
    for (int j = 0; j < 6; ++j) a[j] += near(rng), b[j] += near(rng);
    const Eigen::Isometry3d real = true_left(a).inverse() * true_left(b);
    const Eigen::Isometry3d before = (robot->fk(a) * rig.tool_from_left).inverse() * robot->fk(b) * rig.tool_from_left;
    const Eigen::Isometry3d after = (robot->fk_errors(a, c.arm.errors) * c.tool_from_camera).inverse() *
                                    robot->fk_errors(b, c.arm.errors) * c.tool_from_camera;
    nominal += (before.translation() - real.translation()).squaredNorm();
    calibrated += (after.translation() - real.translation()).squaredNorm();
  }
  nominal = std::sqrt(nominal / 30), calibrated = std::sqrt(calibrated / 30);
  std::printf("%zu poses, %zu views, %zu features, %zu observations (%zu left out), %zu images unmatched; reprojection %.3f -> "
              "%.3f px; held-out camera motion error %.3f -> %.4f mm\n",
              poses.size(), r.views, r.features, c.observations, c.rejected, r.unmatched.size(), c.rms_before_px, c.rms_after_px,
              nominal, calibrated);
  EXPECT_GE(r.features, 100u);
  EXPECT_LT(c.rms_after_px, 0.5);
  EXPECT_LT(calibrated, 0.1 * nominal);
  EXPECT_LT(calibrated, 0.3);
}

TEST(ArmFeatures, RefusesWhatCannotBeSolved) {
  const auto robot = load_robot("ta40");
  vision::StereoRig rig = sim::seed_rig(960);
  const cv::Mat grey(640, 960, CV_8UC3, cv::Scalar(90, 90, 90)), darker(640, 960, CV_8UC3, cv::Scalar(60, 60, 60));
  std::vector<pipelines::ArmImages> poses(12, {Eigen::VectorXd::Zero(6), grey, grey});
  try {  // the same image for both cameras (whatever it shows)
    pipelines::calibrate_arm_from_features(*robot, rig, poses, {});
    ADD_FAILURE() << "identical left and right images accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the right images look identical to the left ones: at 12 of 12 poses"), std::string::npos)
        << e.what();
  }
  for (auto& p : poses) p.right = darker;
  try {
    pipelines::calibrate_arm_from_features(*robot, rig, poses, {});
    ADD_FAILURE() << "a blank scene accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the first pose's left image has 0 SIFT keypoints"), std::string::npos) << e.what();
  }
  poses[3].right = cv::Mat();
  EXPECT_THROW(pipelines::calibrate_arm_from_features(*robot, rig, poses, {}), std::invalid_argument);
  poses[3].right = darker;
  rig.right_from_left.translation() *= 1e3;  // a camera file in mm that says m
  try {
    pipelines::calibrate_arm_from_features(*robot, rig, poses, {});
    ADD_FAILURE() << "a baseline longer than the arm's reach accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("look 1000 times too large for the unit it states"), std::string::npos) << e.what();
  }
  rig.has_tool_from_left = false;
  EXPECT_THROW(pipelines::calibrate_arm_from_features(*robot, rig, poses, {}), std::invalid_argument);
}

}  // namespace
