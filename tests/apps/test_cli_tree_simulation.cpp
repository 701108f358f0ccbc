// A tree campaign made by `kinegen simulate` alone (docs/trees.md): markers on
// three links of the humanoid seen by one motion-capture system in its own
// frame, and both hands of the dual-arm torso held at three sockets. simulate
// draws the true tree (1 mm / 0.25 deg per joint on the ways), writes the files
// calibrate reads and the true tree; a second simulate of the same true tree
// (--truth-in) gives held-out rows. The calibration predicts them within twice
// the noise floor, recovers the markers and the sockets, and says how
// uncertain the instrument's frame and the sockets are.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "calibration_schema.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kinegen;
using test_support::kinegen;
using test_support::temp_dir;

const std::string kTrees = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/";

nlohmann::json run_json(const std::string& args) {
  const auto r = kinegen(args + " --json", false);
  EXPECT_EQ(r.code, 0) << args << "\n" << r.out;
  return r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(CliTreeSimulation, SimulatedMarkersCalibrateTheHumanoidToItsNoise) {
  const fs::path dir = temp_dir("markers");
  const std::string robot = kTrees + "humanoid_torso.urdf", d = dir.string() + "/";
  const std::string common = "simulate " + robot + " --base pelvis --frame sensor --noise 0.0003 ";
  const auto s = run_json(common +
                          "--tree-marker left_board,0.03,-0.02,0.035 --tree-marker right_board,-0.02,0.03,0.04 "
                          "--tree-marker camera_link,0.05,0,0.06 --hidden 0.1 --poses 60 --seed 3 --out " +
                          d + "fit.csv --format-out " + d + "mocap.yaml --truth-out " + d + "true.urdf");
  ASSERT_EQ(s["markers"].size(), 3u);
  EXPECT_EQ(s["mode"], "tree-points");
  EXPECT_GT(s["hidden_errors"]["joints"].get<int>(), 20);
  EXPECT_EQ(link_points(load_urdf_tree(d + "true.urdf")).size(), 3u);  // the true markers, stored with the true tree
  // Held out: the same true tree and instrument, its markers read from the true tree's file.
  run_json(common + "--truth-in " + d + "true.urdf --poses 100 --seed 4 --out " + d + "held.csv --format-out " + d + "held.yaml");
  const std::string points = robot + " --base pelvis --frame sensor --format " + d + "mocap.yaml";
  const auto j = test_support::calibrated_json(
      points + " --tree-points " + d + "fit.csv --out " + d + "cal.urdf --report " + d + "report", "sensor-frames");
  ASSERT_EQ(j["points"].size(), 3u);
  // The report: the --json with each row's residuals before and after and the identified parameters' correlation.
  EXPECT_EQ(j["outputs"]["report"], d + "report");
  std::ifstream report_file(d + "report/report.json");
  const auto report = nlohmann::json::parse(report_file);
  ASSERT_EQ(report["per_row"].size(), 3u);
  EXPECT_EQ(report["per_row"][0]["calibrated"].size(), j["points"][0]["rows"].get<std::size_t>());
  EXPECT_EQ(report["correlation"].size(), j["identifiable"].get<std::size_t>());
  EXPECT_EQ(report["parameters"], j["parameters"]);
  EXPECT_TRUE(fs::exists(d + "report/report.html"));
  for (std::size_t p = 0; p < 3; ++p) {
    // Each marker where the nominal link carries the true one, up to the last joint's placement along its axis (~1 mm).
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(j["points"][p]["position"][c].get<double>(), s["markers"][p]["on_nominal_link"][c].get<double>(), 3e-3)
          << p << " " << c;
    }
  }
  // The instrument's frame: recovered (up to the waist's own placement, which it absorbs), and with real uncertainties.
  ASSERT_EQ(j["mounts"].size(), 1u);
  const auto& frame = j["mounts"][0];
  // (A weak check: 0.25 deg of the waist's placement moves a frame 2.5 m away by about 2 cm; TreeUncertainty.* checks
  // the deviations themselves against the estimates' spread.)
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(frame["matrix"][c][3].get<double>(), s["sensor_frame"]["xyz"][c].get<double>(), 0.05) << c;
    EXPECT_GT(frame["stddev_translation"][c].get<double>(), 1e-6) << c;
    EXPECT_LT(frame["stddev_translation"][c].get<double>(), 1e-2) << c;
    EXPECT_GT(frame["stddev_rotation_rad"][c].get<double>(), 1e-7) << c;
  }
  const auto v = run_json("validate " + points + " --calibration " + d + "cal.urdf --tree-points " + d + "held.csv");
  const double floor = 0.3e-3 * std::sqrt(3.0);
  std::cout << "simulated humanoid markers, held out: nominal " << v["nominal"]["rms"] << " m, calibrated "
            << v["calibrated"]["rms"] << " m (noise floor " << floor << " m)\n";
  EXPECT_LT(v["calibrated"]["rms"].get<double>(), 2 * floor);
  EXPECT_GT(v["nominal"]["rms"].get<double>(), 3 * v["calibrated"]["rms"].get<double>());
  // The instrument has not moved: in the frame the calibration stored, nothing is fitted on the held-out rows.
  std::cout << "  in the stored frame: " << v["stored_frame"]["rms"] << " m\n";
  EXPECT_LT(v["stored_frame"]["rms"].get<double>(), 2 * floor);
  EXPECT_GE(v["stored_frame"]["rms"].get<double>(), 0.98 * v["calibrated"]["rms"].get<double>());
}

TEST(CliTreeSimulation, SimulatedContactsCalibrateBothArmsAndFindTheSockets) {
  const fs::path dir = temp_dir("contacts");
  const std::string robot = kTrees + "dual_arm_torso.urdf", d = dir.string() + "/";
  const std::string common = "simulate " + robot +
                             " --tree-tool left_tool --tree-tool right_tool --point a,0.55,0,1.05 --point b,0.6,0.15,1.2 "
                             "--point c,0.5,-0.15,0.95 --noise 0.0001 ";
  const auto s = run_json(common + "--poses 16 --seed 5 --out " + d + "fit.csv --truth-out " + d + "true.urdf");
  EXPECT_EQ(s["rows"], 96);
  run_json(common + "--poses 8 --seed 6 --truth-in " + d + "true.urdf --out " + d + "held.csv");
  const auto j =
      test_support::calibrated_json(robot + " --tree-contacts " + d + "fit.csv --out " + d + "cal.urdf", "fixed-points");
  ASSERT_EQ(j["points"].size(), 3u);
  for (std::size_t p = 0; p < 3; ++p) {
    // The sockets, up to the waist's placement (the contacts cannot tell it from moving every socket).
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(j["points"][p]["position"][c].get<double>(), s["fixed_points"][p]["position"][c].get<double>(), 0.02);
      EXPECT_GT(j["points"][p]["stddev"][c].get<double>(), 1e-7) << p << " " << c;
      EXPECT_LT(j["points"][p]["stddev"][c].get<double>(), 1e-3) << p << " " << c;
    }
  }
  const auto v = run_json("validate " + robot + " --calibration " + d + "cal.urdf --tree-contacts " + d + "held.csv");
  // The tools miss their point by 0.1 mm per coordinate.
  const double floor = 1e-4 * std::sqrt(3.0);
  std::cout << "simulated dual-arm contacts, held out: nominal spread " << v["nominal"]["spread_rms"] << " m, calibrated "
            << v["calibrated"]["spread_rms"] << " m (noise floor " << floor << " m)\n";
  EXPECT_LT(v["calibrated"]["spread_rms"].get<double>(), 2 * floor);
  EXPECT_GT(v["nominal"]["spread_rms"].get<double>(), 5 * v["calibrated"]["spread_rms"].get<double>());
}

TEST(CliTreeSimulation, RefusesWhatATreeCannotSimulate) {
  const fs::path dir = temp_dir("refused");
  const std::string robot = kTrees + "dual_arm_torso.urdf", out = " --noise 0.001 --out " + (dir / "x.csv").string();
  for (const std::string& bad : {" --tree-marker left_tool,0,0,0" + out,  // no --format-out
                                 " --tree-marker nowhere,0,0,0 --format-out " + (dir / "f.yaml").string() + out,  // not a link
                                 " --tree-tool left_tool" + out,                                                  // no --point
                                 " --tree-tool left_tool --point a,0.5,0,1 --measure pose" + out,                 // not a pose
                                 " --tree-tool left_tool --tree-marker right_tool,0,0,0 --point a,0.5,0,1" + out}) {  // both
    const auto r = kinegen("simulate " + robot + bad);
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
}

}  // namespace
