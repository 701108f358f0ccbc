// What calibrate reports is what it writes (issue 38), from the command line:
// a calibrated URDF with a tool offset and joint terms read back by validate
// on the training rows gives the reported fit; the terms written are the ones
// the data determine; a diverged solve exits 1, names its method and writes
// nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using test_support::kinegen;

using test_support::temp_dir;

// calibrate ROBOT --terms TERMS --out OUT, then validate on the same rows: the
// RMS validate reads back against the one calibrate reported.
void expect_read_back(const std::string& robot, const std::string& terms, const fs::path& dir, const std::string& out) {
  const std::string m = (dir / "m.csv").string();
  ASSERT_EQ(kinegen("simulate " + robot + " --poses 150 --noise 2e-5 --compliance 2e-3 --seed 3 --out " + m).code, 0);
  const auto fit =
      kinegen("calibrate " + robot + " --measurements " + m + " --terms " + terms + " --out " + out + " --json", false);
  ASSERT_EQ(fit.code, 0) << fit.out;
  const Json c = Json::parse(fit.out);
  const auto check = kinegen("validate " + robot + " --calibration " + out + " --measurements " + m + " --json", false);
  ASSERT_EQ(check.code, 0) << check.out;
  const double reported = c["residuals"]["rms_after"], read = Json::parse(check.out)["calibrated"]["rms"];
  EXPECT_NEAR(read, reported, 1e-6 * reported) << robot << " --terms " << terms;
  std::printf("%s --terms %s: reported %.7g, validate %.7g\n", robot.c_str(), terms.c_str(), reported, read);
  // Every term written is determined (at least kTermSignificance = 2 standard deviations from 0).
  const Json& t = c["joint_terms"];
  for (const char* kind : {"compliance", "sine", "cosine"}) {
    for (std::size_t i = 0; i < t[kind].size(); ++i) {
      const double v = t[kind][i], sd = t[std::string(kind) + "_stddev"][i];
      if (v != 0) EXPECT_GE(std::abs(v), 2 * sd) << kind << "_" << i + 1 << " " << v << " +- " << sd;
    }
  }
}

// The case: a mobile arm's URDF with a 90 mm marker off the gripper,
// --terms auto. Before: 3.223e-05 m reported, 4.103e-05 m read back (the
// terms' lever arms taken on the calibrated origins).
TEST(CliTruth, CalibratedUrdfWithATerminalOffsetReadsBackToTheReportedFit) {
  const fs::path dir = temp_dir("urdf");
  const std::string robot = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/mobile_arm.urdf";
  for (const char* terms : {"auto", "all"}) expect_read_back(robot, terms, dir, (dir / (std::string(terms) + ".urdf")).string());
}

TEST(CliTruth, CalibratedYamlWithJointTermsReadsBackToTheReportedFit) {
  const fs::path dir = temp_dir("yaml");
  expect_read_back(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/mdh_prismatic.yaml", "auto", dir, (dir / "cal.yaml").string());
}

// In a sensor's frame, with terms: the calibrated URDF and the frames file
// written together read back (validate --frames) to the series' reported RMS.
TEST(CliTruth, SensorFrameCalibrationReadsBackWithItsFrames) {
  const fs::path dir = temp_dir("sensor");
  const std::string robot = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/mobile_arm.urdf";
  const std::string m = (dir / "m.csv").string(), out = (dir / "cal.urdf").string(), frames = (dir / "frames.yaml").string();
  ASSERT_EQ(kinegen("simulate " + robot + " --poses 150 --noise 2e-5 --compliance 2e-3 --seed 4 --out " + m).code, 0);
  const auto fit = kinegen("calibrate " + robot + " --measurements " + m + " --frame sensor --terms compliance --out " + out +
                               " --frames-out " + frames + " --json",
                           false);
  ASSERT_EQ(fit.code, 0) << fit.out;
  const double reported = Json::parse(fit.out)["mounts"][0]["rms_after"];
  const auto check = kinegen(
      "validate " + robot + " --calibration " + out + " --measurements " + m + " --frames " + frames + " --series 0 --json", false);
  ASSERT_EQ(check.code, 0) << check.out;
  EXPECT_NEAR(Json::parse(check.out)["calibrated"]["rms"].get<double>(), reported, 1e-6 * reported);
}

// The mobile arm's lift carries a constant load (an offset, no term), and its
// harmonics on no data are left out: named, with the reason, in text and JSON.
TEST(CliTruth, UndeterminedTermsAreLeftOutAndNamed) {
  const fs::path dir = temp_dir("terms");
  const std::string robot = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/mobile_arm.urdf";
  const std::string m = (dir / "m.csv").string();
  ASSERT_EQ(kinegen("simulate " + robot + " --poses 150 --noise 2e-5 --compliance 2e-3 --seed 5 --out " + m).code, 0);
  const auto text = kinegen("calibrate " + robot + " --measurements " + m + " --terms all");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("terms left out (geometric-dependency"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("terms left out (undetermined"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("nan"), std::string::npos) << text.out;  // every standard deviation is a number
  const auto json = kinegen("calibrate " + robot + " --measurements " + m + " --terms all --json", false);
  const Json j = Json::parse(json.out);
  bool lift = false;
  for (const Json& e : j["joint_terms"]["eliminated"]) lift |= e["name"] == "compliance_1" && e["rule"] == "geometric-dependency";
  EXPECT_TRUE(lift) << j["joint_terms"].dump(2);
  EXPECT_EQ(j["joint_terms"]["compliance"][0].get<double>(), 0.0);
  for (const Json& p : j["parameters"]) EXPECT_TRUE(std::isfinite(p["stddev"].get<double>())) << p.dump();
}

// --method linear far from the nominal arm steps away from the fit: exit 1,
// the method that ran named, nothing written. Before: 1.342 -> 25.86 m, exit 0,
// the file written (and with a worse divergence the user's URDF blamed).
TEST(CliTruth, ADivergedLinearIterationIsNoCalibration) {
  const fs::path dir = temp_dir("linear");
  const std::string robot = std::string(KINEGEN_SOURCE_DIR) + "/robots/ur5e.urdf";
  const std::string m = (dir / "m.csv").string(), out = (dir / "cal.urdf").string();
  ASSERT_EQ(
      kinegen("simulate " + robot + " --poses 60 --noise 1e-4 --translation-error 0.3 --rotation-error 20 --seed 1 --out " + m).code,
      0);
  const auto r = kinegen("calibrate " + robot + " --measurements " + m + " --method linear --out " + out + " --report " +
                         (dir / "r").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("the linear iteration (method linear) diverged"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Levenberg-Marquardt solve"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("check_urdf"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "r"));
  // Levenberg-Marquardt on the same rows is a calibration.
  EXPECT_EQ(kinegen("calibrate " + robot + " --measurements " + m + " --out " + out).code, 0);
}

}  // namespace
