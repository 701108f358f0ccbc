// `kinegen calibrate --images`, run as a user runs it, on images rendered by
// the simulator: the seed's stereo rig on a TA-40 with hidden errors sees a
// fixed 9x6 board at 40 arm poses planned by `kinegen plan-poses --cameras`;
// the tool point touches three corners. The calibrated robot file and A_C are judged against the truth.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/sim/scene.hpp"
#include "arm_camera_campaign.hpp"
#include "calibration_schema.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::text_of;
using namespace kinegen;

// calibrate --images --report: report.json says what the command said, each view names its image, and
// report.html shows the figures, the unidentifiable parameters with their reasons and every image it links.
void expect_report(const std::string& dir, const nlohmann::json& command) {
  const auto report = nlohmann::json::parse(text_of(dir + "/report.json"));
  EXPECT_EQ(report["instrument"], "cameras");
  EXPECT_EQ(report["units"]["pixels"], "px");
  ASSERT_EQ(report["views"].size(), command["cameras"]["views"].get<std::size_t>());
  EXPECT_NE(report["views"][0]["image"].get<std::string>().find("left"), std::string::npos);
  EXPECT_NE(report["views"][1]["image"].get<std::string>().find("right"), std::string::npos);
  for (const auto& v : report["views"]) EXPECT_LT(v["rms_px"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(report["reprojection_rms_after_px"].get<double>(),
                   command["cameras"]["reprojection_rms_after_px"].get<double>());
  EXPECT_EQ(report["parameters"]["identified"].size(), command["identifiable"].get<std::size_t>());
  EXPECT_EQ(report["parameters"]["eliminated"].size(), command["eliminated"].size());
  const std::string html = text_of(dir + "/report.html");
  EXPECT_NE(html.find("from its own cameras"), std::string::npos);
  EXPECT_NE(html.find("camera-target"), std::string::npos);  // the rule of what the board absorbs
  EXPECT_NE(html.find(fmt::format("{:.4g}", report["reprojection_rms_after_px"].get<double>())), std::string::npos);
  for (const char* image : {"views.png", "correlation.png"}) {
    EXPECT_NE(html.find(image), std::string::npos) << image;
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + image)) << image;
  }
}

TEST(CliArmCameras, RenderedStereoViewsCalibrateTheArmAndTheMount) {
  const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_arm_cameras";
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  test_support::ArmCameraCampaign campaign;
  const auto& robot = campaign.robot;
  const ChainModel& model = robot->model();
  std::mt19937_64& rng = campaign.rng;
  const Eigen::VectorXd& truth = campaign.truth;
  const Eigen::Isometry3d mount_true = campaign.rig.tool_from_left, board_true = campaign.board_true;
  vision::write_camera_file((dir / "cameras.yaml").string(), campaign.file);
  // The poses as a user plans them: the board's pose as guessed from the nominal arm and the design mount.
  const Eigen::Isometry3d& guess = campaign.design.world_from_target;
  const Eigen::Vector3d bt = guess.translation(), br = rpy_of(guess.linear());
  std::string around;
  for (int i = 0; i < 6; ++i) around += (i ? "," : "") + number_text(campaign.q0[i]);
  const auto planned = test_support::run_process(
      std::string(KINEGEN_CLI) + " plan-poses ta40 --cameras " + (dir / "cameras.yaml").string() + " --board 9x6 --square 20" +
      " --board-pose " + number_text(bt.x()) + "," + number_text(bt.y()) + "," + number_text(bt.z()) + "," + number_text(br.x()) +
      "," + number_text(br.y()) + "," + number_text(br.z()) + " --near 700 --far 1150 --around " + around +
      " --spread 0.35 --count 40 --seed 4 --out " + (dir / "poses.csv").string() + " 2>&1");
  ASSERT_EQ(planned.code, 0) << planned.out;
  const std::vector<Eigen::VectorXd> plan = read_configurations((dir / "poses.csv").string(), model);
  ASSERT_EQ(plan.size(), 40u);
  campaign.render(dir, plan);
  campaign.write_touches(dir / "touches.csv");
  const std::string d = dir.string();
  const auto r = test_support::run_process(std::string(KINEGEN_CLI) + " calibrate ta40 --images '" + d +
                                           "/images/left*.png' --right-images '" + d + "/images/right*.png' --poses " + d +
                                           "/poses.csv --cameras " + d + "/cameras.yaml --board 9x6 --square 20 --touches " + d +
                                           "/touches.csv --out " + d + "/cal.yaml --report " + d + "/report --json 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mode"], "cameras");
  test_support::expect_calibration_schema(r.out, "calibrate --images (a board)");
  const auto& seen = j["cameras"];
  EXPECT_EQ(seen["board_not_found"].size(), 0u) << seen["board_not_found"].dump();
  EXPECT_LT(seen["reprojection_rms_after_px"].get<double>(), 0.5 * seen["reprojection_rms_before_px"].get<double>());
  ASSERT_EQ(j["mounts"].size(), 2u);
  EXPECT_EQ(j["mounts"][0]["kind"], "camera");
  ASSERT_EQ(j["mounts"][1]["kind"], "target");
  // Held out: 30 random configurations, the true tool against the calibrated file (in the board's world).
  const auto calibrated = load_robot(d + "/cal.yaml");
  Eigen::Isometry3d board_hat = Eigen::Isometry3d::Identity();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) board_hat.matrix()(row, col) = j["mounts"][1]["matrix"][row][col];
  }
  const Eigen::Isometry3d world_fix = board_true * board_hat.inverse();
  // A_C is judged by what it is for: at every held-out configuration, the mount that would put the calibrated
  // arm's camera where the true camera is (the same for all when the arm is right), against the identified one.
  const vision::StereoRig written = vision::read_camera_file(d + "/cameras.yaml");
  double nominal = 0, after = 0, mount_mm = 0, mount_deg = 0;
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    const Eigen::Vector3d real = robot->fk_errors(q, truth).translation();
    nominal += (robot->fk(q).translation() - real).squaredNorm();
    after += (world_fix * calibrated->fk(q).translation() - real).squaredNorm();
    const Eigen::Isometry3d needed = (world_fix * calibrated->fk(q)).inverse() * robot->fk_errors(q, truth) * mount_true;
    const Eigen::Isometry3d e = written.tool_from_left.inverse() * needed;
    mount_mm += e.translation().squaredNorm();
    mount_deg += std::pow(so3::log(e.linear()).norm() * 180 / M_PI, 2);
  }
  nominal = std::sqrt(nominal / 30), after = std::sqrt(after / 30);
  mount_mm = std::sqrt(mount_mm / 30), mount_deg = std::sqrt(mount_deg / 30);
  const Eigen::Isometry3d raw = mount_true.inverse() * written.tool_from_left;
  std::printf(
      "reprojection %.3f -> %.3f px over %d views; held-out tool error %.3f -> %.4f mm; A_C error %.3f mm, %.4f deg "
      "(against the true mount %.3f mm, %.4f deg: what the views cannot tell from the last joints' errors)\n",
      seen["reprojection_rms_before_px"].get<double>(), seen["reprojection_rms_after_px"].get<double>(), seen["views"].get<int>(),
      nominal, after, mount_mm, mount_deg, raw.translation().norm(), so3::log(raw.linear()).norm() * 180 / M_PI);
  EXPECT_LT(after, 0.15);
  EXPECT_LT(mount_mm, 0.3);
  EXPECT_LT(mount_deg, 0.1);
  expect_report(d + "/report", j);
}

TEST(CliArmCameras, ModelSaysWhatCamerasCannotIdentifyAndWhatTouchesBringBack) {
  const auto r = test_support::run_process(std::string(KINEGEN_CLI) + " model ta40 --measure cameras --json 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["measurement"], "cameras");
  EXPECT_EQ(j["identifiable"], 21);
  EXPECT_EQ(j["lost_without_touches"].size(), 3u);
  int mount = 0, board = 0;
  for (const auto& p : j["parameters"]) {
    if (p["kept"].get<bool>()) continue;
    mount += p["rule"] == "camera-mount";
    board += p["rule"] == "camera-target";
  }
  EXPECT_EQ(mount, 3);  // the last frame's rotations
  EXPECT_GE(board, 4);  // E_0 (its other two go by the revolute-axis rule) and what a motion of the board imitates
}

}  // namespace
