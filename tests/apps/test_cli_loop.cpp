// A tree calibrated through its own head camera, from the command line: a
// simulated true robot (hidden errors of 1 mm / 0.25 deg in every frame of the
// head-to-hand loop), target poses with 0.5 mm / 0.1 deg of noise, calibrate,
// then validate on held-out poses; the calibrated URDF keeps every line of the
// file but the origins it calibrated, and reads back along other branches.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::text_of;

const std::string kTree = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf";
const std::string kLoop = " --loop camera_optical_frame:right_board";
const std::string kBoardFace = " --target-normal 0,0,-1";  // the board's seen face, for the camera's view limits

using test_support::kinegen;

using test_support::temp_dir;

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CliLoop, AHeadCameraCalibratesTheTreeAndValidatesOnHeldOutPoses) {
  const fs::path dir = temp_dir("head");
  const std::string noise = kBoardFace + " --measure pose --noise 0.0005 --rotation-noise 0.1";
  const auto truth = kinegen("simulate " + kTree + kLoop + noise +
                             " --poses 40 --translation-error 0.001 --rotation-error 0.25 "
                             "--seed 3 --truth-out " +
                             (dir / "true.urdf").string() + " --out " + (dir / "fit.csv").string());
  ASSERT_EQ(truth.code, 0) << truth.out;
  const auto held = kinegen("simulate " + kTree + kLoop + noise + " --poses 200 --seed 4 --truth-in " +
                            (dir / "true.urdf").string() + " --out " + (dir / "held.csv").string());
  ASSERT_EQ(held.code, 0) << held.out;
  const auto fit = kinegen("calibrate " + kTree + kLoop + " --target-poses " + (dir / "fit.csv").string() + " --out " +
                           (dir / "cal.urdf").string() + " --json");
  ASSERT_EQ(fit.code, 0) << fit.out;
  const auto j = nlohmann::json::parse(fit.out);
  EXPECT_EQ(j["units"]["length"], "m");
  EXPECT_EQ(j["backend"], "generated");  // this loop of this file is compiled in (CMakeLists.txt): its error Jacobian is generated
  EXPECT_EQ(j["loop"]["moves_both_ends"], nlohmann::json::array({"torso_lift_joint"}));
  EXPECT_EQ(j["prior"]["kind"], "relevance");
  EXPECT_EQ(j["pose_weights"]["mode"], "estimated");
  EXPECT_EQ(j["parameters"][0]["in_tree"], "the mount of camera_optical_frame on head_2_link");
  EXPECT_LT(j["loop"]["fit"]["calibrated"]["position_rms"].get<double>(),
            j["loop"]["fit"]["registration"]["position_rms"].get<double>());
  // Held out: the calibrated loop within twice the noise (0.87 mm, 3.0 mrad RMS), far below the registration.
  const auto v = kinegen("validate " + kTree + " --calibration " + (dir / "cal.urdf").string() + kLoop + " --target-poses " +
                         (dir / "held.csv").string() + " --json");
  ASSERT_EQ(v.code, 0) << v.out;
  const auto h = nlohmann::json::parse(v.out.substr(v.out.find('{')));
  EXPECT_EQ(h["poses"], 200);
  EXPECT_LT(h["calibrated"]["position_rms"].get<double>(), 2 * 0.5e-3 * std::sqrt(3.0));
  EXPECT_LT(h["calibrated"]["rotation_rms"].get<double>(), 2 * 0.1 * M_PI / 180 * std::sqrt(3.0));
  EXPECT_LT(3 * h["calibrated"]["position_rms"].get<double>(), h["registration"]["position_rms"].get<double>());
  EXPECT_LT(h["registration"]["position_rms"].get<double>(), h["nominal"]["position_rms"].get<double>());
  EXPECT_EQ(v.out.find("does not say which nominal"), std::string::npos) << v.out;  // the file records its nominal loop
  // The calibrated URDF is the source with origins changed and kinegen's lines added: every link, joint and mesh stays.
  const auto source = lines_of(kTree), calibrated = lines_of(dir / "cal.urdf");
  ASSERT_EQ(calibrated.size(), source.size() + 3);  // the comment, the <kinegen/> element, <kinegen_loop .../>
  int origins = 0;
  for (std::size_t a = 0, b = 0; a < source.size(); ++a, ++b) {
    while (b < calibrated.size() && (calibrated[b].find("<kinegen") != std::string::npos ||
                                     calibrated[b].find("<!-- Calibrated by kinegen") != std::string::npos)) {
      ++b;
    }
    ASSERT_LT(b, calibrated.size());
    if (source[a] != calibrated[b]) {
      EXPECT_NE(source[a].find("<origin"), std::string::npos) << source[a] << "\n" << calibrated[b];
      ++origins;
    }
  }
  EXPECT_EQ(origins, 10);  // the camera's mount, head_2_joint, the turn (into right_arm_1_joint), 6 arm joints, the board's mount
  // Other branches read the calibrated file too: the arm from the torso moves, the lift's joint and the odometry do not.
  const std::string q = " --q 0.1,0.3,-0.4,0.5,0.6,0.2,-0.3 --json";
  const auto arm_nominal = kinegen("fk " + kTree + " --base torso_lift_link --tip right_arm_7_link" + q);
  const auto arm_calibrated = kinegen("fk " + (dir / "cal.urdf").string() + " --base torso_lift_link --tip right_arm_7_link" + q);
  ASSERT_EQ(arm_calibrated.code, 0) << arm_calibrated.out;
  EXPECT_NE(arm_nominal.out, arm_calibrated.out);
  const auto lift_nominal = kinegen("fk " + kTree + " --base base_link --tip torso_lift_link --q 0.2 --json");
  const auto lift_calibrated =
      kinegen("fk " + (dir / "cal.urdf").string() + " --base base_link --tip torso_lift_link --q 0.2 --json");
  ASSERT_EQ(lift_calibrated.code, 0) << lift_calibrated.out;
  EXPECT_EQ(lift_nominal.out, lift_calibrated.out);
}

// calibrate --loop --report: report.json says what --json says, with each posture's residuals of the nominal,
// registered and calibrated loop, the two mounts and what the loop cannot see; report.html shows them.
TEST(CliLoop, TheReportShowsEachPosturesResidualsAndWhatTheLoopCannotSee) {
  const fs::path dir = temp_dir("report");
  const auto truth = kinegen("simulate " + kTree + kLoop + kBoardFace +
                             " --measure pose --noise 0.0005 --rotation-noise 0.1 --poses 30 "
                             "--translation-error 0.001 --rotation-error 0.25 --seed 5 --out " +
                             (dir / "fit.csv").string());
  ASSERT_EQ(truth.code, 0) << truth.out;
  const std::string calibrate = "calibrate " + kTree + kLoop + " --target-poses " + (dir / "fit.csv").string() + " --out " +
                                (dir / "cal.urdf").string() + " --report " + (dir / "report").string();
  const auto fit = kinegen(calibrate + " --json");
  ASSERT_EQ(fit.code, 0) << fit.out;
  const auto j = nlohmann::json::parse(fit.out.substr(fit.out.find('{')));
  const auto r = nlohmann::json::parse(text_of(dir / "report" / "report.json"));
  EXPECT_EQ(r["loop"]["fit"], j["loop"]["fit"]);
  EXPECT_EQ(r["parameters"].size(), j["parameters"].size());
  for (const char* model : {"nominal", "registration", "calibrated"}) {
    ASSERT_EQ(r["per_posture"][model]["position"].size(), 30u) << model;
    ASSERT_EQ(r["per_posture"][model]["rotation"].size(), 30u) << model;
    double sum = 0;
    for (double e : r["per_posture"][model]["position"]) sum += e * e;
    EXPECT_NEAR(std::sqrt(sum / 30), j["loop"]["fit"][model]["position_rms"].get<double>(), 1e-9) << model;
  }
  ASSERT_EQ(r["registered_mounts"].size(), 2u);
  EXPECT_EQ(r["registered_mounts"][0]["what"], "the mount of camera_optical_frame on head_2_link");
  EXPECT_NE(r["unseen"][0].get<std::string>().find("torso_lift_joint"), std::string::npos);
  const std::string html = text_of(dir / "report" / "report.html");
  for (const char* part : {"Residuals per posture", "What the loop cannot see", "torso_lift_joint", "The registration baseline",
                           "what it is in the tree", "the mount of right_board on right_arm_7_link"}) {
    EXPECT_NE(html.find(part), std::string::npos) << part;
  }
  for (const auto& figure : r["plots"]) EXPECT_TRUE(fs::exists(dir / "report" / (figure.get<std::string>() + ".png"))) << figure;
  // A report where a file is: refused before the solve, nothing written.
  fs::remove_all(dir / "cal.urdf");
  std::ofstream(dir / "taken") << "x";
  const auto refused = kinegen("calibrate " + kTree + kLoop + " --target-poses " + (dir / "fit.csv").string() + " --out " +
                               (dir / "cal.urdf").string() + " --report " + (dir / "taken").string());
  EXPECT_EQ(refused.code, 2) << refused.out;
  EXPECT_NE(refused.out.find("is a file, not a directory"), std::string::npos) << refused.out;
  EXPECT_FALSE(fs::exists(dir / "cal.urdf"));
}

// plan-poses --loop writes postures by URDF joint names that simulate --loop
// --configurations reads; they calibrate the loop within twice the noise on
// held-out poses the camera sees.
TEST(CliLoop, PlannedPosturesAreSeenAndCalibrateTheLoop) {
  const fs::path dir = temp_dir("plan");
  const auto plan =
      kinegen("plan-poses " + kTree + kLoop + kBoardFace + " --count 40 --seed 2 --json --out " + (dir / "plan.csv").string());
  ASSERT_EQ(plan.code, 0) << plan.out;
  const auto p = nlohmann::json::parse(plan.out);
  EXPECT_EQ(p["poses"], 40);
  EXPECT_GE(p["candidates"]["seen"].get<int>(), 40);
  EXPECT_GT(p["planned"]["O1"].get<double>(), p["random"]["O1"].get<double>());
  EXPECT_EQ(p["rest"]["torso_lift_joint"], 0.0);
  const auto rows = lines_of(dir / "plan.csv");
  ASSERT_EQ(rows.size(), 41u);
  EXPECT_EQ(rows[0].rfind("head_2_joint,head_1_joint,right_arm_1_joint,", 0), 0u) << rows[0];
  const std::string noise = kBoardFace + " --measure pose --noise 0.0005 --rotation-noise 0.1";
  const auto fit = kinegen("simulate " + kTree + kLoop + noise + " --configurations " + (dir / "plan.csv").string() +
                           " --translation-error 0.001 --rotation-error 0.25 --seed 3 --json --truth-out " +
                           (dir / "true.urdf").string() + " --out " + (dir / "fit.csv").string());
  ASSERT_EQ(fit.code, 0) << fit.out;
  const auto f = nlohmann::json::parse(fit.out);
  EXPECT_EQ(f["poses"], 40);
  EXPECT_EQ(f["view"]["outside_view_limits"], 0);  // the plan's postures are all seen
  const auto held = kinegen("simulate " + kTree + kLoop + noise + " --poses 200 --seed 4 --json --truth-in " +
                            (dir / "true.urdf").string() + " --out " + (dir / "held.csv").string());
  ASSERT_EQ(held.code, 0) << held.out;
  EXPECT_EQ(nlohmann::json::parse(held.out)["view"]["seen"], 200);
  const auto cal = kinegen("calibrate " + kTree + kLoop + " --target-poses " + (dir / "fit.csv").string() + " --out " +
                           (dir / "cal.urdf").string());
  ASSERT_EQ(cal.code, 0) << cal.out;
  const auto v = kinegen("validate " + kTree + " --calibration " + (dir / "cal.urdf").string() + kLoop + " --target-poses " +
                         (dir / "held.csv").string() + " --json");
  ASSERT_EQ(v.code, 0) << v.out;
  const auto h = nlohmann::json::parse(v.out.substr(v.out.find('{')));
  EXPECT_LT(h["calibrated"]["position_rms"].get<double>(), 2 * 0.5e-3 * std::sqrt(3.0));            // measured 0.97 mm
  EXPECT_LT(h["calibrated"]["rotation_rms"].get<double>(), 2 * 0.1 * M_PI / 180 * std::sqrt(3.0));  // 3.0 mrad
  EXPECT_LT(3 * h["calibrated"]["position_rms"].get<double>(), h["registration"]["position_rms"].get<double>());
  // Postures from anywhere inside the joint limits: most of them the camera could not see.
  const auto anywhere =
      kinegen("simulate " + kTree + kLoop + " --measure pose --noise 0.0005 --poses 50 --no-view-limits --json --out " +
              (dir / "any.csv").string());
  ASSERT_EQ(anywhere.code, 0) << anywhere.out;
  EXPECT_TRUE(nlohmann::json::parse(anywhere.out)["view"].is_null());
  // The planned postures against a narrower view: simulated all the same, the ones it refuses counted.
  const auto recheck = kinegen("simulate " + kTree + kLoop + noise + " --configurations " + (dir / "plan.csv").string() +
                               " --fov 10 --json --out " + (dir / "x.csv").string());
  ASSERT_EQ(recheck.code, 0) << recheck.out;
  EXPECT_NE(recheck.out.find("warning: "), std::string::npos) << recheck.out;
  const auto r = nlohmann::json::parse(recheck.out.substr(recheck.out.find('{')));
  EXPECT_GT(r["view"]["outside_view_limits"].get<int>(), 0);
  EXPECT_EQ(r["poses"], 40);
}

TEST(CliLoop, ModelNamesWhatTheLoopCannotSee) {
  const auto r = kinegen("model " + kTree + kLoop + " --measure pose --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["identifiable"], 42);
  EXPECT_NE(j["loop"]["not_seen"][0].get<std::string>().find("torso_lift_joint"), std::string::npos);
  EXPECT_EQ(j["parameters"][0]["in_tree"], "the mount of camera_optical_frame on head_2_link");
  const auto text = kinegen("model " + kTree + kLoop + " --measure pose");
  EXPECT_NE(text.out.find("moves both ends together"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("where head_1_joint meets right_arm_1_joint"), std::string::npos) << text.out;
}

}  // namespace

namespace {

// The joint-offsets level through the head camera (whose joints run up the tree), head_1_joint's axis made oblique:
// its offset is no single error parameter, a constant joint term; calibrate writes the offsets into the URDF's
// origins, and validate on the calibration's own rows reproduces the fit. The first head joint's offset, which the
// camera mount takes, is named. Least squares (--prior none): the relevance prior may hold an offset the poses
// barely determine (offset_2 on these 24 poses).
TEST(CliLoop, TheJointOffsetsLevelCalibratesTheLoopAndItsUrdfReadsBack) {
  const fs::path dir = temp_dir("offsets");
  std::string text = text_of(kTree);
  const std::size_t axis = text.find("<axis xyz=\"0 0 1\"/>", text.find("\"head_1_joint\""));
  text.replace(axis, std::string("<axis xyz=\"0 0 1\"/>").size(), "<axis xyz=\"0 0.6 0.8\"/>");
  const std::string tree = (dir / "oblique.urdf").string();
  std::ofstream(tree) << text;
  const std::string noise = kBoardFace + " --measure pose --noise 0.0005 --rotation-noise 0.1";
  const auto sim =
      kinegen("simulate " + tree + kLoop + noise +
              " --poses 24 --translation-error 0.0002 --rotation-error 0.25 --seed 5 --out " + (dir / "fit.csv").string());
  ASSERT_EQ(sim.code, 0) << sim.out;
  const std::string poses = " --target-poses " + (dir / "fit.csv").string();
  const auto fit = kinegen("calibrate " + tree + kLoop + poses + " --parameters joint-offsets --prior none --out " +
                           (dir / "cal.urdf").string() + " --json");
  ASSERT_EQ(fit.code, 0) << fit.out;
  const auto j = nlohmann::json::parse(fit.out);
  ASSERT_TRUE(j["loop"].contains("joint_offsets")) << fit.out;
  EXPECT_EQ(j["loop"]["joint_offsets"][0]["joint"], "head_1_joint");
  EXPECT_NE(fit.out.find("the zero offset of joint head_2_joint"), std::string::npos) << fit.out;
  const double calibrated = j["loop"]["fit"]["calibrated"]["position_rms"].get<double>();
  EXPECT_LT(calibrated, j["loop"]["fit"]["registration"]["position_rms"].get<double>());
  const auto v = kinegen("validate " + tree + " --calibration " + (dir / "cal.urdf").string() + kLoop + poses + " --json");
  ASSERT_EQ(v.code, 0) << v.out;
  const auto h = nlohmann::json::parse(v.out.substr(v.out.find('{')));
  EXPECT_NEAR(h["calibrated"]["position_rms"].get<double>(), calibrated, 1e-9 * calibrated);
  EXPECT_NEAR(h["calibrated"]["rotation_rms"].get<double>(), j["loop"]["fit"]["calibrated"]["rotation_rms"].get<double>(),
              1e-9 * calibrated);
  fs::remove_all(dir);
}

}  // namespace
