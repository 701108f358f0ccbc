// Batch files (fk, jacobian --configurations; ik --poses) give the numbers the
// single-call forms give, and every robot-taking command accepts a URDF chain
// named by --base/--tip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "process.hpp"
#include "real_data.hpp"

namespace {

namespace fs = std::filesystem;
using Result = test_support::ProcessResult;

using test_support::kinegen;

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(::testing::TempDir()) / ("kinegen_batch_" + name);
  std::ofstream(path) << text;
  return path;
}

std::vector<std::vector<std::string>> csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

const char* kConfigurations =
    "q1,q2,q3,q4,q5,q6\n0.1,0.2,-0.3,0.4,0.5,0.6\n0.7,-0.2,0.9,-1.4,0.3,2.0\n\n1.2,0.4,-1.1,0.2,-0.9,-0.6\n";

TEST(CliBatch, FkRowsEqualSingleCalls) {
  const fs::path in = temp_file("fk.csv", kConfigurations);
  const Result batch = kinegen("fk ta40 --configurations " + in.string());
  ASSERT_EQ(batch.code, 0) << batch.out;
  const auto rows = csv(batch.out);
  ASSERT_EQ(rows.size(), 4u) << batch.out;  // header + 3 (the blank line skipped)
  EXPECT_EQ(rows[0][6], "x");
  EXPECT_EQ(rows[0].size(), 18u);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::string q;
    for (int i = 0; i < 6; ++i) q += (i ? "," : "") + rows[r][i];
    const Result single = kinegen("fk ta40 --json --q " + q);
    ASSERT_EQ(single.code, 0) << single.out;
    const auto j = nlohmann::json::parse(single.out);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::stod(rows[r][6 + i]), j["translation"][i].get<double>(), 1e-9);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(std::stod(rows[r][9 + i]), j["rotation"][i / 3][i % 3].get<double>(), 1e-12);
  }
}

TEST(CliBatch, JacobianRowsEqualSingleCalls) {
  const fs::path in = temp_file("jac.csv", kConfigurations);
  const fs::path out = fs::path(::testing::TempDir()) / "kinegen_batch_jac_out.csv";
  const Result batch = kinegen("jacobian ta40 --configurations " + in.string() + " --out " + out.string());
  ASSERT_EQ(batch.code, 0) << batch.out;
  const auto rows = csv(test_support::text_of(out));
  ASSERT_EQ(rows.size(), 4u);
  ASSERT_EQ(rows[0].size(), 6u + 36u);
  const Result single = kinegen("jacobian ta40 --json --q " + std::string("0.7,-0.2,0.9,-1.4,0.3,2.0"));
  const auto j = nlohmann::json::parse(single.out);
  for (int k = 0; k < 36; ++k) EXPECT_NEAR(std::stod(rows[2][6 + k]), j["jacobian"][k / 6][k % 6].get<double>(), 1e-9);
}

TEST(CliBatch, IkRowsGiveTheChosenSolutionOrEmptyCells) {
  const fs::path in = temp_file("poses.csv", "x,y,z,roll,pitch,yaw\n1000,300,-400,0,3.1,0\n99999,0,0,0,0,0\n");
  const Result batch = kinegen("ik ta40 --poses " + in.string());
  ASSERT_EQ(batch.code, 0) << batch.out;
  const auto rows = csv(batch.out.substr(0, batch.out.find("kinegen ik:")));
  ASSERT_EQ(rows.size(), 3u) << batch.out;
  EXPECT_EQ(rows[1][6], "1");
  EXPECT_EQ(rows[2][6], "0");
  EXPECT_EQ(rows[2][8], "");
  EXPECT_NE(batch.out.find("1 of 2 targets unreachable"), std::string::npos);
  const auto single = nlohmann::json::parse(kinegen("ik ta40 --json --xyz 1000,300,-400 --rpy 0,3.1,0").out);
  const auto& chosen = single["solutions"][single["chosen"].get<int>()]["q"];
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(std::stod(rows[1][8 + i]), chosen[i].get<double>(), 1e-9);
}

TEST(CliBatch, BadHeaderIsALocatedError) {
  const fs::path in = temp_file("bad.csv", "a,b,c,d,e,f\n1,2,3,4,5,6\n");
  const Result r = kinegen("fk ta40 --configurations " + in.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(in.string() + ":1:1: header: expected 'q1,q2,q3,q4,q5,q6'"), std::string::npos) << r.out;
  const Result both = kinegen("fk ta40 --q 0,0,0,0,0,0 --configurations " + in.string());
  EXPECT_EQ(both.code, 2) << both.out;
}

TEST(CliBatch, UrdfChainNamedOnTheCommandLine) {
  const std::string urdf = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/abb_irb120.urdf";
  const Result by_element = kinegen("fk " + urdf + " --json --q 0.1,0.2,0.3,0.4,0.5,0.6");
  const Result by_option = kinegen("fk " + urdf + " --base base_link --tip tool0 --json --q 0.1,0.2,0.3,0.4,0.5,0.6");
  ASSERT_EQ(by_element.code, 0) << by_element.out;
  ASSERT_EQ(by_option.code, 0) << by_option.out;
  const auto a = nlohmann::json::parse(by_element.out), b = nlohmann::json::parse(by_option.out);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a["translation"][i].get<double>(), b["translation"][i].get<double>(), 1e-12);
  // A shorter chain of the same file: three joints.
  const Result short_chain = kinegen("jacobian " + urdf + " --base base_link --tip link_3 --q 0.1,0.2,0.3");
  EXPECT_EQ(short_chain.code, 0) << short_chain.out;
  const Result missing = kinegen("model " + urdf + " --base base_link --tip no_such_link");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("no_such_link"), std::string::npos) << missing.out;
  const Result yaml = kinegen("fk ta40 --base a --tip b --q 0,0,0,0,0,0");
  EXPECT_EQ(yaml.code, 2);
  EXPECT_NE(yaml.out.find("is not a .urdf file"), std::string::npos) << yaml.out;
}

TEST(CliBatch, HeavyCommandsRunInTheirHelpers) {
  const Result help = kinegen("--help");
  EXPECT_EQ(help.code, 0);
  for (const char* command : {"calibrate", "demo", "generate", "fk"}) EXPECT_NE(help.out.find(command), std::string::npos);
  const Result plan = kinegen("plan-poses ta40 --count 3 --out " + (fs::path(::testing::TempDir()) / "kb_plan.csv").string());
  EXPECT_EQ(plan.code, 0) << plan.out;
}

TEST(CliBatch, CalibratingAUrdfRobotWritesAUrdfEveryCommandReads) {
  const std::string urdf = std::string(KINEGEN_SOURCE_DIR) + "/robots/ur5e.urdf";
  const fs::path dir = fs::path(::testing::TempDir());
  const std::string fit = (dir / "ur5e_fit.csv").string(), held = (dir / "ur5e_held.csv").string();
  const std::string truth = (dir / "ur5e_truth.urdf").string(), out = (dir / "ur5e_calibrated.urdf").string();
  ASSERT_EQ(kinegen("simulate " + urdf + " --noise 0 --poses 80 --measure pose --out " + fit + " --truth-out " + truth).code, 0);
  ASSERT_EQ(
      kinegen("simulate " + urdf + " --noise 0 --poses 30 --measure pose --seed 4 --truth-in " + truth + " --out " + held).code, 0);
  const Result wrong = kinegen("calibrate " + urdf + " --measurements " + fit + " --out " + (dir / "x.yaml").string());
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.out.find("its calibrated file is a URDF"), std::string::npos) << wrong.out;
  ASSERT_EQ(kinegen("calibrate " + urdf + " --measurements " + fit + " --out " + out).code, 0);
  const Result v = kinegen("validate " + urdf + " --calibration " + out + " --measurements " + held + " --json");
  ASSERT_EQ(v.code, 0) << v.out;
  const auto j = nlohmann::json::parse(v.out);
  EXPECT_GT(j["nominal"]["rms"].get<double>(), 1e-3);
  EXPECT_LT(j["calibrated"]["rms"].get<double>(), 1e-9);
  // Its FK is the true arm's (exact measurements: to 1e-9 m and rad).
  const Result calibrated = kinegen("fk " + out + " --q 0.1,0.2,0.3,0.4,0.5,0.6 --json", false);
  const Result true_arm = kinegen("fk " + truth + " --q 0.1,0.2,0.3,0.4,0.5,0.6 --json", false);
  ASSERT_EQ(calibrated.code, 0) << calibrated.out;
  ASSERT_EQ(true_arm.code, 0) << true_arm.out;
  const auto c = nlohmann::json::parse(calibrated.out), t = nlohmann::json::parse(true_arm.out);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c["translation"][i].get<double>(), t["translation"][i].get<double>(), 1e-9) << i;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c["rotation"][i][k].get<double>(), t["rotation"][i][k].get<double>(), 1e-9) << i << k;
  }
  const Result nominal = kinegen("fk " + urdf + " --q 0.1,0.2,0.3,0.4,0.5,0.6 --json", false);
  EXPECT_GT(std::abs(nlohmann::json::parse(nominal.out)["translation"][0].get<double>() - t["translation"][0].get<double>()) +
                std::abs(nlohmann::json::parse(nominal.out)["translation"][2].get<double>() - t["translation"][2].get<double>()),
            1e-5);  // the nominal arm is not (the hidden errors are of millimetres)
}

// The real UR10 from the tracker's own files (development data: Series A and B):
// calibrate on A in the tracker's frame, validate on B, whose tracker was set up anew.
TEST(CliBatch, TrackerFilesInTheSensorFrame) {
  const fs::path data = fs::path(KINEGEN_SOURCE_DIR) / "../shared/data/realdata/ipa_ur10_landgraf";
  KINEGEN_REQUIRE_REAL_DATA(fs::exists(data), data.string());
  const std::string src = KINEGEN_SOURCE_DIR;
  const std::string robot = src + "/examples/python/ur10.yaml", format = src + "/examples/tracker/ipa_ur10_position.yaml";
  const fs::path dir = fs::path(::testing::TempDir());
  const std::string cal = (dir / "ur10_cal.yaml").string(), frames = (dir / "ur10_frames.yaml").string();
  const Result c = kinegen("calibrate " + robot + " --measurements " + (data / "Series_A/measurements_grid.csv").string() +
                           " --format " + format + " --frame sensor --out " + cal + " --frames-out " + frames + " --json");
  ASSERT_EQ(c.code, 0) << c.out;
  const auto j = nlohmann::json::parse(c.out.substr(c.out.find('{')));
  EXPECT_EQ(j["mounts"].size(), 1u);
  EXPECT_EQ(j["mounts"][0]["kind"], "sensor-frame");
  EXPECT_LT(j["residuals"]["rms_after"].get<double>(), 0.46);
  const Result v = kinegen("validate " + robot + " --calibration " + cal + " --measurements " +
                           (data / "Series_B/measurements_joint_configurations.csv").string() + " --format " + format +
                           " --frame sensor --json");
  ASSERT_EQ(v.code, 0) << v.out;
  const auto w = nlohmann::json::parse(v.out);
  std::printf("UR10: calibrated on Series A in the tracker frame, Series B (new set-up): %.3f -> %.3f mm RMS\n",
              w["nominal"]["rms"].get<double>(), w["calibrated"]["rms"].get<double>());
  EXPECT_LT(w["calibrated"]["rms"].get<double>(), 0.6 * w["nominal"]["rms"].get<double>());
  const Result bad = kinegen("calibrate " + robot + " --measurements " + (data / "Series_A/measurements_grid.csv").string());
  EXPECT_EQ(bad.code, 2) << bad.out;  // the tracker's file is not the plain CSV: a located error
}

// A sagging TA-40's campaign as a tracker half a turn away sees it:
// `calibrate --frame sensor --terms compliance` identifies the compliance with
// the frame; `validate --frames` on held-out rows of the same set-up leaves the
// noise, where the geometric calibration cannot.
TEST(CliBatch, JointTermsInTheSensorFrame) {
  const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_sensor_terms";
  fs::create_directories(dir);
  const std::string fit = (dir / "fit.csv").string(), held = (dir / "held.csv").string(), truth = (dir / "truth.yaml").string();
  ASSERT_EQ(kinegen("simulate ta40 --noise 0.02 --poses 120 --compliance 3e-7 --out " + fit + " --truth-out " + truth).code, 0);
  ASSERT_EQ(kinegen("simulate ta40 --noise 0.02 --poses 40 --seed 7 --truth-in " + truth + " --out " + held).code, 0);
  const auto robot = kinegen::load_robot("ta40");
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();  // world_from_sensor
  S.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d(0.3, -0.2, 1).normalized()).toRotationMatrix();
  S.translation() = Eigen::Vector3d(4000, -2500, 800);
  for (const std::string& f : {fit, held}) {
    const auto m = kinegen::read_measurements(f, robot->model(), nullptr);
    kinegen::write_measurements(f + ".sensor.csv", robot->model(), kinegen::to_world(m, S.inverse()));
  }
  const std::string cal = (dir / "cal.yaml").string(), frames = (dir / "frames.yaml").string();
  const std::string geometric = (dir / "geometric.yaml").string(), geometric_frames = (dir / "geometric_frames.yaml").string();
  const Result c = kinegen("calibrate ta40 --measurements " + fit +
                           ".sensor.csv --frame sensor --terms compliance --json --out " + cal + " --frames-out " + frames);
  ASSERT_EQ(c.code, 0) << c.out;
  const auto j = nlohmann::json::parse(c.out.substr(c.out.find('{')));
  EXPECT_EQ(j["joint_terms"]["compliance"].size(), 6u) << c.out;
  ASSERT_EQ(kinegen("calibrate ta40 --measurements " + fit + ".sensor.csv --frame sensor --out " + geometric + " --frames-out " +
                    geometric_frames)
                .code,
            0);
  auto held_rms = [&](const std::string& calibration, const std::string& frames_file) {
    const Result v = kinegen("validate ta40 --calibration " + calibration + " --measurements " + held + ".sensor.csv --frames " +
                             frames_file + " --json");
    EXPECT_EQ(v.code, 0) << v.out;
    return nlohmann::json::parse(v.out)["calibrated"]["rms"].get<double>();
  };
  const double with_terms = held_rms(cal, frames), without = held_rms(geometric, geometric_frames);
  std::printf("sagging TA-40 in a tracker's frame, held out: %.4f mm with compliance, %.4f mm geometric\n", with_terms, without);
  EXPECT_LT(with_terms, 0.06);  // the noise: 0.02 mm per coordinate on the measurements
  EXPECT_LT(with_terms, 0.5 * without);
}

TEST(CliBatch, CheckBuildsARobotFileThatIsNotCompiledIn) {
  const std::string file = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/pieper_arm.yaml";
  const Result r = kinegen("check " + file + " --samples 100 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  EXPECT_EQ(j["robot"], "pieper_arm");
  EXPECT_TRUE(j["pass"].get<bool>());
  EXPECT_EQ(j["samples"], 100);
  EXPECT_LT(j["functions"]["fk"]["max_rel_length"].get<double>(), 1e-12);
  // The checker checks the generated IK too (a spherical-wrist arm: closed form).
  EXPECT_TRUE(j["functions"]["ik"]["note"].get<std::string>().empty()) << j["functions"]["ik"];
  EXPECT_LE(j["functions"]["ik"]["max_rel_length"].get<double>(), 1e-9);
  EXPECT_EQ(j["functions"]["ik"]["missed"].get<int>(), 0);
  // Without cmake or a compiler on the PATH: a clear refusal, exit 2.
  const Result none = test_support::run_process("env PATH=/nonexistent " + std::string(KINEGEN_CLI) + " check " + file + " 2>&1");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.out.find("needs cmake and a C++ compiler"), std::string::npos) << none.out;
}

}  // namespace
