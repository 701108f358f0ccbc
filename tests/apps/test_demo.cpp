// The main job in its quick configuration: the figures the README promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include <fmt/format.h>

#include <Eigen/Core>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "kinegen/demo/demo.hpp"
#include "process.hpp"

TEST(Demo, CalibratedPipelinePutsTheTrueToolOnTheTarget) {
  kinegen::demo::DemoOptions options;
  options.out_dir = testing::TempDir() + "/kinegen_demo";
  options.calibration_poses = 40;
  options.board_views = 10;
  options.hand_eye_views = 8;
  options.supersampling = 2;
  int lines = 0;
  const auto report = kinegen::demo::run_demo(options, [&](const std::string&) { ++lines; });
  EXPECT_EQ(lines, 6);
  const double calibrated = report["reach"]["calibrated_miss_mm"].get<double>();
  const double nominal = report["reach"]["nominal_pipeline"]["miss_mm"].get<double>();
  std::printf("true tool %.3f mm from the target (nominal pipeline %.1f mm); multi-view points %.2f mm RMS, stereo %.2f mm\n",
              calibrated, nominal, report["points"]["multiview_rms_error_mm"].get<double>(),
              report["points"]["stereo_rms_error_mm"].get<double>());
  EXPECT_LT(calibrated, 1.0);
  EXPECT_GE(nominal / calibrated, 5.0);
  // The joints from the arm's own cameras (40 stereo poses, 2x2 anti-aliasing in this quick run): no tracker.
  // The lab's 10 board views matter: with 8, the intrinsics leave A_C 0.6 mm off and the tool 0.2 mm.
  const auto& joints = report["joint_calibration"];
  EXPECT_EQ(joints["instrument"], "cameras");
  std::printf("own cameras: reprojection %.3f -> %.3f px; held-out tool error %.2f -> %.3f mm; A_C %.3f mm, %.4f deg\n",
              joints["reprojection_rms_before_px"].get<double>(), joints["reprojection_rms_after_px"].get<double>(),
              joints["nominal_rms_mm"].get<double>(), joints["calibrated_rms_mm"].get<double>(),
              report["hand_eye"]["position_error_mm"].get<double>(), report["hand_eye"]["rotation_error_deg"].get<double>());
  EXPECT_LT(joints["calibrated_rms_mm"].get<double>(), 0.2);
  EXPECT_GT(joints["nominal_rms_mm"].get<double>(), 10 * joints["calibrated_rms_mm"].get<double>());
  EXPECT_LT(joints["reprojection_rms_after_px"].get<double>(), 0.1);
  EXPECT_FALSE(joints["not_identifiable"].empty());
  // The hidden arm sags under gravity: the compliance terms are identified with the geometry.
  EXPECT_EQ(joints["joint_terms"]["compliance"].size(), 6u) << joints["joint_terms"];
  EXPECT_LT(report["hand_eye"]["position_error_mm"].get<double>(), 0.5);
  EXPECT_LT(report["hand_eye"]["rotation_error_deg"].get<double>(), 0.1);
  EXPECT_LT(report["points"]["multiview_rms_error_mm"].get<double>(), report["points"]["stereo_rms_error_mm"].get<double>());
  // Honest uncertainties: errors within 3 sigma on every principal axis.
  EXPECT_GE(report["points"]["stereo_within_3_sigma"].get<double>(), 0.95);
  EXPECT_GE(report["points"]["multiview_within_3_sigma"].get<double>(), 0.95);
  // The report exists and every picture it references exists.
  const std::filesystem::path dir(options.out_dir);
  ASSERT_TRUE(std::filesystem::exists(dir / "report.json"));
  const std::string html = test_support::text_of(dir / "report.html");
  const std::regex img("<img src='([^']+)'");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it) {
    EXPECT_TRUE(std::filesystem::exists(dir / (*it)[1].str())) << (*it)[1].str();
    ++images;
  }
  EXPECT_GE(images, 7);
  // Every file of the run is one the demo checks before its first stage.
  const auto& files = kinegen::demo::output_files();
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_NE(std::find(files.begin(), files.end(), e.path().filename().string()), files.end()) << e.path();
  }

  // The operator's single step on the demo's files, through the CLI: the same
  // target point from the stereo pair alone, and joint angles within the limits.
  std::string q;
  for (const auto& v : report["work_pose_rad"]) q += (q.empty() ? "" : ",") + fmt::format("{:.17g}", v.get<double>());
  const auto pick = report["reach"]["pixel"];
  const std::string command = fmt::format(
      "{} reach ta40 --pixel {},{} --left {d}/left.png --right {d}/right.png --q {} --cameras {d}/cameras.yaml "
      "--calibration {d}/calibrated.yaml --json",
      KINEGEN_CLI, pick[0].get<double>(), pick[1].get<double>(), q, fmt::arg("d", options.out_dir));
  const auto run = test_support::run_process(command);
  ASSERT_EQ(run.code, 0) << run.out;
  const auto reach = nlohmann::json::parse(run.out);
  ASSERT_TRUE(reach["reachable"].get<bool>());
  Eigen::Vector3d point;
  for (int i = 0; i < 3; ++i) {
    point(i) = reach["point"][i].get<double>();
  }
  // The stereo-only estimate is in the calibrated model's frame (the board's): compare it there.
  Eigen::Vector3d truth_in_model;
  for (int i = 0; i < 3; ++i) truth_in_model(i) = report["reach"]["true_point_in_model_mm"][i].get<double>();
  EXPECT_LT((point - truth_in_model).norm(), 5.0) << "stereo-only estimate of the picked point";
}

TEST(Demo, TheTrackerCampaignStaysAvailable) {
  kinegen::demo::DemoOptions options;
  options.out_dir = testing::TempDir() + "/kinegen_demo_tracker";
  options.joint_calibration = "tracker";
  options.calibration_poses = 30;
  options.board_views = 8;
  options.hand_eye_views = 8;
  options.supersampling = 2;
  const auto report = kinegen::demo::run_demo(options, [](const std::string&) {});
  EXPECT_EQ(report["joint_calibration"]["instrument"], "tracker");
  EXPECT_LT(report["joint_calibration"]["calibrated_rms_mm"].get<double>(), 0.1);
  // The hidden arm sags under gravity: cross-validation keeps the compliance terms.
  EXPECT_EQ(report["joint_calibration"]["joint_terms"]["compliance"].size(), 6u) << report["joint_calibration"]["joint_terms"];
  EXPECT_LT(report["hand_eye"]["position_error_mm"].get<double>(), 1.0);
  EXPECT_LT(report["reach"]["calibrated_miss_mm"].get<double>(), 0.8);  // it lands 0.26 mm from the target
}
