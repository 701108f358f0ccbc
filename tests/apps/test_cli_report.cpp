// `kinegen calibrate --report DIR`: the calibration report from the command
// line, in the world frame with a held-out file and repeated poses, and in the
// sensor's frame; report.json's figures agree with `validate`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/process.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

namespace fs = std::filesystem;
using Result = test_support::ProcessResult;

using test_support::kinegen;

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(CliReport, WorldFrameWithHeldOutPosesAndRepeats) {
  const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_report_world";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string fit = (dir / "fit.csv").string(), held = (dir / "held.csv").string(), truth = (dir / "truth.yaml").string();
  const std::string plan = (dir / "plan.csv").string();
  ASSERT_EQ(kinegen("plan-poses ta40 --count 20 --out " + plan).code, 0);
  // Every planned pose three times: ISO 9283 repeatability over repeated poses.
  std::ifstream in(plan);
  std::string header, line, rows;
  std::getline(in, header);
  while (std::getline(in, line)) rows += line + "\n";
  std::ofstream(dir / "repeated.csv") << header << "\n" << rows << rows << rows;
  ASSERT_EQ(kinegen("simulate ta40 --noise 0.05 --configurations " + (dir / "repeated.csv").string() + " --out " + fit +
                    " --truth-out " + truth)
                .code,
            0);
  ASSERT_EQ(kinegen("simulate ta40 --noise 0.05 --poses 40 --seed 8 --truth-in " + truth + " --out " + held).code, 0);
  const Result r = kinegen("calibrate ta40 --measurements " + fit + " --validation " + held + " --report " +
                           (dir / "report").string() + " --out " + (dir / "cal.yaml").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("report written to"), std::string::npos);
  for (const char* f : {"report.html", "report.json", "poses.png", "histogram.png", "validation.png", "correlation.png"}) {
    EXPECT_TRUE(fs::exists(dir / "report" / f)) << f;
  }
  const auto j = read_json(dir / "report" / "report.json");
  EXPECT_EQ(j["measurements"], 60);
  EXPECT_EQ(j["units"]["length"], "mm");
  EXPECT_EQ(j["iso9283"].size(), 20u);
  for (const auto& g : j["iso9283"]) EXPECT_LT(g["AP_calibrated"].get<double>(), g["AP_nominal"].get<double>());
  const std::size_t kept = j["parameters"]["identified"].size();
  EXPECT_EQ(j["parameters"]["correlation"].size(), kept);
  EXPECT_EQ(j["parameters"]["identified"].size() + j["parameters"]["eliminated"].size(), 42u);
  const auto v = nlohmann::json::parse(
      kinegen("validate ta40 --calibration " + (dir / "cal.yaml").string() + " --measurements " + held + " --json").out);
  EXPECT_NEAR(j["validation"]["calibrated"]["rms"].get<double>(), v["calibrated"]["rms"].get<double>(), 1e-9);
  EXPECT_LT(j["validation"]["calibrated"]["rms"].get<double>(), 0.2 * j["validation"]["nominal"]["rms"].get<double>());
  // --validation needs --report; a report directory that is a file is refused before anything is written.
  EXPECT_EQ(kinegen("calibrate ta40 --measurements " + fit + " --validation " + held).code, 2);
  std::ofstream(dir / "file") << "x";
  const Result bad = kinegen("calibrate ta40 --measurements " + fit + " --report " + (dir / "file").string());
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("is a file, not a directory"), std::string::npos) << bad.out;
}

}  // namespace

namespace {

// --pose-weights estimated on simulated poses (0.05 mm per coordinate, rotation
// noise reach-scaled): the levels in the output and in report.json match the
// noise; the default says "reach"; a wrong value is a usage error.
TEST(CliReport, PoseWeightsEstimatedFromTheResiduals) {
  const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_report_pose_weights";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string fit = (dir / "fit.csv").string();
  ASSERT_EQ(kinegen("simulate ta40 --noise 0.05 --poses 120 --measure pose --out " + fit).code, 0);
  const Result r =
      kinegen("calibrate ta40 --measurements " + fit + " --pose-weights estimated --json --report " + (dir / "report").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  ASSERT_EQ(j["pose_weights"]["mode"], "estimated") << r.out;
  EXPECT_NEAR(j["pose_weights"]["position_sigma"].get<double>(), 0.05, 0.01);
  const double reach = kinegen::load_robot("ta40")->model().reach();
  EXPECT_NEAR(j["pose_weights"]["rotation_sigma"].get<double>(), 0.05 / reach, 0.01 / reach);
  const auto report = read_json(dir / "report" / "report.json");
  EXPECT_EQ(report["pose_weights"], j["pose_weights"]);
  const auto reach_weighted = nlohmann::json::parse(kinegen("calibrate ta40 --measurements " + fit + " --json").out);
  EXPECT_EQ(reach_weighted["pose_weights"]["mode"], "reach");
  EXPECT_EQ(kinegen("calibrate ta40 --measurements " + fit + " --pose-weights heavy").code, 2);
}

}  // namespace

namespace {

// A figure gnuplot cannot draw is said on stderr and in the report's notes
// (it was dropped silently with exit 0).
TEST(CliReport, AFigureThatCannotBeDrawnIsSaid) {
  const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_report_no_gnuplot";
  fs::remove_all(dir);
  fs::create_directories(dir / "bin");
  std::ofstream(dir / "bin" / "gnuplot") << "#!/bin/sh\nexit 1\n";
  fs::permissions(dir / "bin" / "gnuplot", fs::perms::owner_all);
  const auto r = test_support::run_process(
      "PATH='" + (dir / "bin").string() + "':\"$PATH\" " + std::string(KINEGEN_CLI) + " calibrate ta40 --measurements " +
      KINEGEN_SOURCE_DIR + "/tests/bad_input/files/ta40_valid40.csv --report " + (dir / "report").string() + " 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: report: figure 'poses' was not drawn"), std::string::npos) << r.out;
  std::ifstream in(dir / "report" / "report.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["plots"].size(), 0u);
  bool noted = false;
  for (const auto& n : j["notes"]) noted = noted || n.get<std::string>().find("'correlation' was not drawn") != std::string::npos;
  EXPECT_TRUE(noted) << j["notes"].dump();
}

}  // namespace
