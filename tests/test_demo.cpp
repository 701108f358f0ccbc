// The main job in its quick configuration: the figures the README promises.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "kinegen/demo/demo.hpp"

TEST(Demo, CalibratedPipelinePutsTheTrueToolOnTheTarget) {
  kinegen::demo::DemoOptions options;
  options.out_dir = testing::TempDir() + "/kinegen_demo";
  options.calibration_poses = 30;
  options.board_views = 8;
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
  EXPECT_LT(calibrated, 2.0);
  EXPECT_GE(nominal / calibrated, 5.0);
  EXPECT_LT(report["joint_calibration"]["calibrated_rms_mm"].get<double>(), 0.1);
  EXPECT_LT(report["hand_eye"]["position_error_mm"].get<double>(), 1.0);
  EXPECT_LT(report["points"]["multiview_rms_error_mm"].get<double>(), report["points"]["stereo_rms_error_mm"].get<double>());
  // Honest uncertainties: errors within 3 sigma on every principal axis.
  EXPECT_GE(report["points"]["stereo_within_3_sigma"].get<double>(), 0.95);
  EXPECT_GE(report["points"]["multiview_within_3_sigma"].get<double>(), 0.95);
  // The report exists and every picture it references exists.
  const std::filesystem::path dir(options.out_dir);
  ASSERT_TRUE(std::filesystem::exists(dir / "report.json"));
  std::ifstream in(dir / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex img("<img src='([^']+)'");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it) {
    EXPECT_TRUE(std::filesystem::exists(dir / (*it)[1].str())) << (*it)[1].str();
    ++images;
  }
  EXPECT_GE(images, 7);
}
