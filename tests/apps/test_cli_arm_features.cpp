// `kinegen calibrate --images --features`, run as a user runs it, on images
// rendered by the simulator: the seed's stereo rig on a TA-40 with hidden
// errors sees the subsea work site (no board) from 20 arm poses around a work
// pose; the camera file holds the calibrated cameras and the mount's design
// value. The calibrated robot file and the A_C written into the camera file
// are judged on held-out camera motions against the truth.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/sim/scene.hpp"
#include "calibration_schema.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::text_of;
using namespace kinegen;
constexpr double kDeg = M_PI / 180;

TEST(CliArmFeatures, RenderedViewsOfTheWorkSiteCalibrateTheArmWithoutABoard) {
  const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_arm_features";
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  const auto robot = load_robot("ta40");
  const ChainModel& model = robot->model();
  std::mt19937_64 rng(33);
  const Eigen::VectorXd truth = draw_errors(model, 1.0, 0.2 * kDeg, rng);
  const vision::StereoRig rig = sim::seed_rig(960);
  vision::StereoRig file = rig;  // what the user has: calibrated cameras, the mount's design value
  file.tool_from_left.translation() += Eigen::Vector3d(1.5, -1, 1);
  file.tool_from_left.linear() = file.tool_from_left.linear() * so3::exp(Eigen::Vector3d(0.003, 0.002, -0.002));
  vision::write_camera_file((dir / "cameras.yaml").string(), file);
  auto true_left = [&](const Eigen::VectorXd& q) { return robot->fk_errors(q, truth) * rig.tool_from_left; };
  Eigen::VectorXd q_work(6);
  q_work << 30 * kDeg, 70 * kDeg, -90 * kDeg, 0, 110 * kDeg, 90 * kDeg;
  const sim::Scene scene = sim::subsea_site(sim::site_ahead(true_left(q_work), 1000), 6);
  CameraViews design;
  design.cameras = pipelines::rig_cameras(file);
  design.tool_from_camera = file.tool_from_left;
  for (const sim::ScenePoint& p : scene.targets) design.target.push_back(p.world);
  const auto plan = plan_camera_poses(model, design, 20, 700, 1300, 8, 300, q_work, 0.3);
  write_configurations((dir / "poses.csv").string(), model, plan);
  sim::RenderOptions look;
  look.supersampling = 2;
  look.noise_sigma = 1.5;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    look.seed = k + 1;
    const Eigen::Isometry3d left = true_left(plan[k]);
    cv::imwrite((dir / "images" / fmt::format("left{:03}.png", k)).string(), sim::render(scene, rig.left, left, look).image);
    cv::imwrite((dir / "images" / fmt::format("right{:03}.png", k)).string(),
                sim::render(scene, rig.right, left * rig.right_from_left.inverse(), look).image);
  }
  const auto run = test_support::run_process(
      std::string(KINEGEN_CLI) + " calibrate ta40 --images '" + (dir / "images/left*.png").string() + "' --right-images '" +
      (dir / "images/right*.png").string() + "' --poses " + (dir / "poses.csv").string() + " --cameras " +
      (dir / "cameras.yaml").string() + " --features --out " + (dir / "cal.yaml").string() + " --report " +
      (dir / "report").string() + " --json 2>/dev/null");
  ASSERT_EQ(run.code, 0) << run.out;
  const auto full = nlohmann::json::parse(run.out);
  test_support::expect_calibration_schema(run.out, "calibrate --images --features");
  EXPECT_EQ(full["mode"], "cameras");
  EXPECT_EQ(full["mounts"].size(), 1u);  // the camera's: natural features have no board pose
  const auto& j = full["cameras"];
  EXPECT_EQ(j["target"], "natural features");
  EXPECT_GE(j["features"].get<int>(), 100);
  EXPECT_LT(j["reprojection_rms_after_px"].get<double>(), 0.5);
  EXPECT_GT(j["reprojection_rms_before_px"].get<double>(), 5 * j["reprojection_rms_after_px"].get<double>());
  const auto report = nlohmann::json::parse(text_of(dir / "report/report.json"));
  EXPECT_EQ(report["target"], "natural features");
  EXPECT_EQ(report["views"].size(), j["views"].get<std::size_t>());
  EXPECT_FALSE(report.contains("world_from_board"));
  EXPECT_NE(text_of(dir / "report/report.html").find("camera views of natural features"), std::string::npos);
  // The calibrated file and the A_C written into the camera file, on held-out camera motions near the work pose.
  const auto calibrated = load_robot((dir / "cal.yaml").string());
  const vision::StereoRig written = vision::read_camera_file((dir / "cameras.yaml").string());
  ASSERT_TRUE(written.has_tool_from_left);
  std::uniform_real_distribution<double> near(-0.4, 0.4);
  double nominal = 0, after = 0;
  for (int k = 0; k < 30; ++k) {
    Eigen::VectorXd a = q_work, b = q_work;
    for (int i = 0; i < 6; ++i) a[i] += near(rng), b[i] += near(rng);
    const Eigen::Vector3d real = (true_left(a).inverse() * true_left(b)).translation();
    // A vector, not the translation block of a temporary (which -O0 leaves dangling).
    auto motion = [&](const Robot& arm, const Eigen::Isometry3d& mount) -> Eigen::Vector3d {
      return ((arm.fk(a) * mount).inverse() * arm.fk(b) * mount).translation();
    };
    nominal += (motion(*robot, file.tool_from_left) - real).squaredNorm();
    after += (motion(*calibrated, written.tool_from_left) - real).squaredNorm();
  }
  nominal = std::sqrt(nominal / 30), after = std::sqrt(after / 30);
  std::printf("kinegen calibrate --features: %d features, %.3f -> %.3f px; held-out camera motion error %.3f -> %.4f mm\n",
              j["features"].get<int>(), j["reprojection_rms_before_px"].get<double>(),
              j["reprojection_rms_after_px"].get<double>(), nominal, after);
  EXPECT_LT(after, 0.1 * nominal);
  EXPECT_LT(after, 0.3);
}

}  // namespace

namespace {

// model --measure features: a board's analysis without touches (the features absorb E_0 as its pose does).
TEST(CliArmFeatures, ModelSaysWhatNaturalFeaturesCannotIdentify) {
  const auto r = test_support::run_process(std::string(KINEGEN_CLI) + " model ta40 --measure features --json 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["measurement"], "features");
  EXPECT_EQ(j["identifiable"], 18);  // the 21 of a board with touches, less the last frame's translations
  const auto text = test_support::run_process(std::string(KINEGEN_CLI) + " model ta40 --measure features 2>&1");
  EXPECT_NE(text.out.find("identifiable from camera views of natural features"), std::string::npos) << text.out;
}

}  // namespace
