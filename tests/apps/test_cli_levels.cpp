// calibrate --parameters / --fix from the command line (issue 41): validate's
// registration row comes from the calibration's own training rows (world and
// sensor frames, YAML and URDF, fixed points), and export writes the joint
// offsets where a controller takes them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using test_support::kinegen;
using test_support::temp_dir;

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Training and held-out rows of one true arm.
void simulate_pair(const fs::path& dir) {
  const std::string train = (dir / "train.csv").string(), held = (dir / "held.csv").string(), truth = (dir / "truth.yaml").string();
  ASSERT_EQ(kinegen("simulate ur5 --poses 60 --noise 1e-5 --seed 11 --truth-out " + truth + " --out " + train).code, 0);
  ASSERT_EQ(kinegen("simulate ur5 --poses 40 --noise 1e-5 --seed 12 --truth-in " + truth + " --out " + held).code, 0);
}

Json run_json(const std::string& args) {
  const auto r = kinegen(args + " --json", false);
  EXPECT_EQ(r.code, 0) << args << "\n" << r.out;
  return r.code == 0 ? Json::parse(r.out) : Json::object();
}

TEST(CliLevels, ValidatesRegistrationRowIsFittedOnTheTrainingRows) {
  const fs::path dir = temp_dir("registration");
  simulate_pair(dir);
  const std::string train = (dir / "train.csv").string(), held = (dir / "held.csv").string();
  const std::string cal = (dir / "cal.yaml").string(), reg = (dir / "reg.yaml").string();
  const Json full = run_json("calibrate ur5 --measurements " + train + " --out " + cal);
  const Json registration = run_json("calibrate ur5 --measurements " + train + " --parameters registration --out " + reg);
  EXPECT_EQ(registration["parameter_level"]["level"], "registration");
  EXPECT_LT(full["residuals"]["rms_after"].get<double>(), registration["residuals"]["rms_after"].get<double>());
  // On the training rows the stored registration is the registration level's fit.
  const Json on_train = run_json("validate ur5 --calibration " + cal + " --measurements " + train);
  ASSERT_TRUE(on_train.contains("registration")) << on_train.dump();
  EXPECT_NEAR(on_train["registration"]["rms"].get<double>(), registration["residuals"]["rms_after"].get<double>(),
              1e-6 * registration["residuals"]["rms_after"].get<double>());
  // On held-out rows: the training rows' registration, worse than one fitted on the held-out rows themselves.
  const Json on_held = run_json("validate ur5 --calibration " + cal + " --measurements " + held);
  const Json level = run_json("validate ur5 --calibration " + reg + " --measurements " + held);
  EXPECT_NEAR(on_held["registration"]["rms"].get<double>(), level["calibrated"]["rms"].get<double>(), 1e-9);
  const Json fitted_on_held = run_json("calibrate ur5 --measurements " + held + " --parameters registration");
  EXPECT_LT(fitted_on_held["residuals"]["rms_after"].get<double>(), on_held["registration"]["rms"].get<double>());
  EXPECT_LT(on_held["calibrated"]["rms"].get<double>(), on_held["registration"]["rms"].get<double>());
  const auto text = kinegen("validate ur5 --calibration " + cal + " --measurements " + held);
  ASSERT_EQ(text.code, 0) << text.out;
  for (const char* row : {"nominal", "registration", "calibrated"})
    EXPECT_NE(text.out.find("  " + std::string(row) + " "), std::string::npos) << text.out;
  // The registration-level file leaves every joint at nominal: only E_0's and E_6's entries.
  const std::string written = text_of(reg);
  const std::string errors = written.substr(written.find("\nerrors:"));
  for (int frame = 1; frame < 6; ++frame) {
    for (const char c : std::string("xyzprs"))
      EXPECT_EQ(errors.find(std::string("eps_") + c + std::to_string(frame) + ":"), std::string::npos);
  }
}

// The same for a URDF robot: the calibrated URDF stores the registration (<kinegen_registration/>).
TEST(CliLevels, ACalibratedUrdfStoresTheRegistrationRow) {
  const fs::path dir = temp_dir("registration_urdf");
  const std::string urdf = std::string(KINEGEN_SOURCE_DIR) + "/robots/ur5e.urdf";
  const std::string train = (dir / "train.csv").string(), held = (dir / "held.csv").string(), cal = (dir / "cal.urdf").string();
  const std::string truth = (dir / "truth.urdf").string();
  ASSERT_EQ(kinegen("simulate " + urdf + " --poses 60 --noise 1e-5 --seed 11 --truth-out " + truth + " --out " + train).code, 0);
  ASSERT_EQ(kinegen("simulate " + urdf + " --poses 40 --noise 1e-5 --seed 12 --truth-in " + truth + " --out " + held).code, 0);
  run_json("calibrate " + urdf + " --measurements " + train + " --out " + cal);
  EXPECT_NE(text_of(cal).find("<kinegen_registration mount_a="), std::string::npos);
  const Json level = run_json("calibrate " + urdf + " --measurements " + train + " --parameters registration");
  const double fitted = level["residuals"]["rms_after"].get<double>();
  const Json on_train = run_json("validate " + urdf + " --calibration " + cal + " --measurements " + train);
  ASSERT_TRUE(on_train.contains("registration")) << on_train.dump();
  EXPECT_NEAR(on_train["registration"]["rms"].get<double>(), fitted, 1e-6 * fitted);
  const Json on_held = run_json("validate " + urdf + " --calibration " + cal + " --measurements " + held);
  const Json refit = run_json("calibrate " + urdf + " --measurements " + held + " --parameters registration");
  EXPECT_LT(1.01 * refit["residuals"]["rms_after"].get<double>(), on_held["registration"]["rms"].get<double>());
  EXPECT_LT(on_held["calibrated"]["rms"].get<double>(), on_held["registration"]["rms"].get<double>());
  const auto text = kinegen("validate " + urdf + " --calibration " + cal + " --measurements " + held);
  for (const char* row : {"nominal", "registration", "calibrated"})
    EXPECT_NE(text.out.find("  " + std::string(row) + " "), std::string::npos) << text.out;
}

// In sensor frames: the registration's own frames go into the frames file; a new set-up (no frames file) gets a
// frame registered on its rows for the registration as for the calibrated arm, the tool point from the training rows.
TEST(CliLevels, SensorFrameCalibrationsStoreTheRegistrationRow) {
  const fs::path dir = temp_dir("registration_sensor");
  simulate_pair(dir);
  const std::string a = (dir / "a.csv").string(), b = (dir / "train.csv").string(), held = (dir / "held.csv").string();
  ASSERT_EQ(
      kinegen("simulate ur5 --poses 50 --noise 1e-5 --seed 13 --truth-in " + (dir / "truth.yaml").string() + " --out " + a).code,
      0);
  const std::string series = " --frame sensor --measurements " + a + " --measurements " + b;
  const std::string cal = (dir / "cal.yaml").string(), frames = (dir / "frames.yaml").string();
  run_json("calibrate ur5" + series + " --out " + cal + " --frames-out " + frames);
  EXPECT_NE(text_of(frames).find("registration: {xyz: ["), std::string::npos);
  const std::string reg = (dir / "reg.yaml").string();
  const Json level = run_json("calibrate ur5" + series + " --parameters registration --out " + reg);
  const double fitted = level["mounts"][1]["rms_after"].get<double>();
  const Json on_b = run_json("validate ur5 --calibration " + cal + " --measurements " + b + " --frame sensor --frames " + frames +
                             " --series 1");
  ASSERT_TRUE(on_b.contains("registration")) << on_b.dump();
  EXPECT_NEAR(on_b["registration"]["rms"].get<double>(), fitted, 1e-6 * fitted);
  const Json on_held = run_json("validate ur5 --calibration " + cal + " --measurements " + held + " --frame sensor");
  ASSERT_TRUE(on_held.contains("registration")) << on_held.dump();
  // The registration level's own file scores the same there (its tool point, a frame registered on these rows) ...
  const Json level_on_held = run_json("validate ur5 --calibration " + reg + " --measurements " + held + " --frame sensor");
  EXPECT_NEAR(on_held["registration"]["rms"].get<double>(), level_on_held["calibrated"]["rms"].get<double>(), 1e-9);
  // ... and a registration fitted on the held-out rows themselves does better.
  const Json refit = run_json("calibrate ur5 --frame sensor --measurements " + held + " --parameters registration");
  EXPECT_LT(1.001 * refit["residuals"]["rms_after"].get<double>(), on_held["registration"]["rms"].get<double>());
  EXPECT_LT(on_held["calibrated"]["rms"].get<double>(), on_held["registration"]["rms"].get<double>());
}

// At fixed points (contacts planned on ta40, calibrated from a calibrated TA-40 given as the robot): the tool point
// alone fitted on the training contacts is stored even where `--parameters registration` itself is refused (worse
// than the nominal arm on a known distance: a baseline is what a registration alone gives), and validate scores it.
TEST(CliLevels, FixedPointCalibrationsStoreTheRegistrationRow) {
  const fs::path dir = temp_dir("registration_points");
  const std::string train = (dir / "train.csv").string(), held = (dir / "held.csv").string();
  ASSERT_EQ(kinegen("plan-poses ta40 --point a,1200,300,200 --point b,1200,350,200 --point c,900,-300,400 --point d,900,-250,400 "
                    "--count 12 --seed 1 --out " +
                    train)
                .code,
            0);
  ASSERT_EQ(kinegen("plan-poses ta40 --point e,1000,-100,300 --point f,1000,-50,300 --count 12 --seed 2 --out " + held).code, 0);
  const std::string robot = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/ta40_calibrated.yaml";
  const std::string contacts = " --points " + train + " --distance a,b,50 --distance c,d,50";
  const std::string cal = (dir / "cal.yaml").string();
  run_json("calibrate " + robot + contacts + " --out " + cal);
  EXPECT_NE(text_of(cal).find("\nregistration:\n"), std::string::npos);
  EXPECT_EQ(kinegen("calibrate " + robot + contacts + " --parameters registration").code, 2);  // refused as a calibration
  const std::string on_held = " --points " + held + " --distance e,f,50";
  const Json v = run_json("validate " + robot + " --calibration " + cal + on_held);
  ASSERT_TRUE(v.contains("registration")) << v.dump();
  const double row = v["registration"]["spread_rms"].get<double>();
  EXPECT_LT(v["calibrated"]["spread_rms"].get<double>(), row);
  EXPECT_NE(row, v["nominal"]["spread_rms"].get<double>());
  const auto text = kinegen("validate " + robot + " --calibration " + cal + on_held);
  EXPECT_NE(text.out.find("registration"), std::string::npos) << text.out;
}

// The values of `joint_offsets: [...]` in an exported file.
std::vector<double> joint_offsets(const std::string& text) {
  const std::size_t at = text.find("\njoint_offsets: [");
  std::vector<double> out;
  if (at == std::string::npos) return out;
  std::stringstream in(text.substr(at + 17, text.find(']', at) - at - 17));
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(std::stod(cell));
  return out;
}

TEST(CliLevels, ExportWritesTheJointOffsetsOfAJointOffsetCalibration) {
  const fs::path dir = temp_dir("export");
  simulate_pair(dir);
  const std::string cal = (dir / "offsets.yaml").string();
  const Json c =
      run_json("calibrate ur5 --measurements " + (dir / "train.csv").string() + " --parameters joint-offsets --out " + cal);
  EXPECT_EQ(c["parameter_level"]["level"], "joint-offsets");
  std::map<std::string, double> estimate;
  for (const Json& p : c["parameters"]) estimate[p["name"]] = p["estimate"];
  const auto ur = kinegen("export ur5 --calibration " + cal + " --format ur", false);
  ASSERT_EQ(ur.code, 0) << ur.out;
  const std::vector<double> offsets = joint_offsets(ur.out);
  ASSERT_EQ(offsets.size(), 6u) << ur.out;
  // ur5 is a DH table: joint i's offset is E_{i-1}'s rotation about z, eps_r(i-1).
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(offsets[i], estimate["eps_r" + std::to_string(i)], 1e-12) << i;
  EXPECT_NE(ur.out.find("q_i + joint_offsets[i]"), std::string::npos);
  // A DH robot file carries them too (degrees) and reads back.
  const std::string dh = (dir / "dh.yaml").string();
  ASSERT_EQ(kinegen("export ur5 --calibration " + cal + " --format dh --out " + dh).code, 0);
  const std::vector<double> degrees = joint_offsets(text_of(dh));
  ASSERT_EQ(degrees.size(), 6u);
  EXPECT_NEAR(degrees[1], offsets[1] * 180 / M_PI, 1e-9);
  EXPECT_EQ(kinegen("model " + dh).code, 0);
  // A full calibration changes more than the offsets: export says so.
  const std::string full = (dir / "full.yaml").string();
  ASSERT_EQ(kinegen("calibrate ur5 --measurements " + (dir / "train.csv").string() + " --out " + full).code, 0);
  const auto warned = kinegen("export ur5 --calibration " + full + " --format ur");
  EXPECT_NE(warned.out.find("a controller that takes joint offsets alone does not get"), std::string::npos) << warned.out;
}

TEST(CliLevels, FixHoldsANamedParameterAndTheLevelIsReported) {
  const fs::path dir = temp_dir("fix");
  simulate_pair(dir);
  const std::string train = (dir / "train.csv").string();
  const Json free = run_json("calibrate ur5 --measurements " + train);
  const std::string held = free["parameters"][3]["name"];
  const Json fixed = run_json("calibrate ur5 --measurements " + train + " --fix " + held);
  for (const Json& p : fixed["parameters"]) EXPECT_NE(p["name"], held);
  EXPECT_EQ(fixed["identifiable"].get<int>(), free["identifiable"].get<int>() - 1);
  EXPECT_EQ(fixed["parameter_level"]["held_at_start"], Json::array({held}));
  const auto text = kinegen("calibrate ur5 --measurements " + train + " --parameters eps_x0,eps_y0,eps_z0");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("parameters: list, 3 identified of the full model's"), std::string::npos) << text.out;
}

}  // namespace
