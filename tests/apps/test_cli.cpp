// The kinegen command line, run as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "process.hpp"
#include "real_data.hpp"

namespace {

namespace fs = std::filesystem;

using Result = test_support::ProcessResult;

using test_support::kinegen;

using test_support::temp_dir;

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// A number as the CLI reads it back exactly.
std::string fmt_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

const char* kArm = R"(name: two_link
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0.7, d: 0, alpha: 0, theta: 0, limits: [-180, 180]}
  - {type: revolute, a: 0.4, d: 0, alpha: 0, theta: 0, limits: [-180, 180]}
)";

TEST(Cli, FkJsonReportsUnitsBackendAndPose) {
  const Result r = kinegen("fk puma560 --q 0,0,0,0,0,0 --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["backend"], "generated");
  EXPECT_EQ(j["units"]["length"], "m");
  EXPECT_EQ(j["units"]["angle"], "rad");
  EXPECT_NEAR(j["translation"][0].get<double>(), 0.4521, 1e-12);
}

TEST(Cli, DegreesFlagConvertsRevoluteJoints) {
  const auto rad = nlohmann::json::parse(kinegen("fk ta40 --q 10,20,30,40,50,60 --deg --json", false).out);
  const auto deg = nlohmann::json::parse(kinegen("fk ta40 --json --q 0.17453292519943295,0.3490658503988659,0.5235987755982988,"
                                                 "0.6981317007977318,0.8726646259971648,1.0471975511965976",
                                                 false)
                                             .out);
  EXPECT_EQ(rad["translation"], deg["translation"]);
}

TEST(Cli, FileNotCompiledInUsesNumericReference) {
  const fs::path dir = temp_dir("numeric");
  write(dir / "arm.yaml", kArm);
  const Result r = kinegen("fk " + (dir / "arm.yaml").string() + " --q 0,90 --deg --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["backend"], "numeric");
  EXPECT_NEAR(j["translation"][0].get<double>(), 0.7, 1e-12);
  EXPECT_NEAR(j["translation"][1].get<double>(), 0.4, 1e-12);
  // check generates and compiles the file's code itself (docs/package.md).
  const Result c = kinegen("check " + (dir / "arm.yaml").string() + " --samples 50");
  EXPECT_EQ(c.code, 0) << c.out;
  EXPECT_NE(c.out.find("generating and compiling"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("\npass (tolerance"), std::string::npos) << c.out;
}

TEST(Cli, CheckPassesForEveryCompiledRobot) {
  const auto list = nlohmann::json::parse(kinegen("robots --json", false).out);
  ASSERT_GE(list["robots"].size(), 5u);
  for (const auto& robot : list["robots"]) {
    const Result r = kinegen("check " + robot["name"].get<std::string>() + " --samples 300 --seed 7 --json", false);
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["pass"].get<bool>());
    EXPECT_LE(j["functions"]["fk"]["max_rel_length"].get<double>(), 1e-12);
    // IK (issue 26 item 5): fk(ik(T)) on T, every configuration found, counts as the run-time solver's.
    const auto& ik = j["functions"]["ik"];
    if (ik["note"].get<std::string>().empty()) {
      EXPECT_LE(ik["max_rel_length"].get<double>(), 1e-9) << robot["name"];
      EXPECT_EQ(ik["missed"].get<int>(), 0) << robot["name"];
      EXPECT_LE(ik["count_mismatches"].get<int>(), 3) << robot["name"];
    } else {
      EXPECT_NE(robot["dof"].get<int>(), 6) << robot["name"] << ": every 6-joint arm here has a closed form; " << ik["note"];
    }
  }
  // The text form says what it checked.
  const Result text = kinegen("check ur5 --samples 50");
  EXPECT_NE(text.out.find("count mismatches with the run-time solver, 0 configurations missed  ok"), std::string::npos) << text.out;
}

TEST(Cli, WrongNumberOfJointValues) {
  const Result r = kinegen("fk ta40 --q 0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("has 6 joints, got 3 values"), std::string::npos) << r.out;
}

TEST(Cli, NonNumericJointValue) {
  const Result r = kinegen("jacobian ta40 --q 0,0,x,0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("'x' is not a number"), std::string::npos) << r.out;
  EXPECT_EQ(kinegen("fk ta40 --q 0,0,nan,0,0,0").code, 2);
}

TEST(Cli, UnknownRobot) {
  const Result r = kinegen("fk no_such_arm --q 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("neither a compiled-in robot"), std::string::npos) << r.out;
}

TEST(Cli, BadRobotFileNamesLineAndKeyAndWritesNothing) {
  const fs::path dir = temp_dir("bad");
  std::string text = kArm;
  text.replace(text.find("alpha: 0, theta: 0, limits: [-180, 180]}\n  - "), 5, "alfa");
  write(dir / "bad.yaml", text);
  const Result r = kinegen("generate " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.yaml:5:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("joints[0].alfa: unknown key"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, GenerateWritesHeaderAndManifest) {
  const fs::path dir = temp_dir("generate");
  write(dir / "arm.yaml", kArm);
  const Result r = kinegen("generate " + (dir / "arm.yaml").string() + " --out " + (dir / "out").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "out/two_link/two_link.hpp"));
  EXPECT_TRUE(fs::exists(dir / "out/two_link/manifest.json"));
  std::ifstream manifest(dir / "out/two_link/manifest.json");
  const auto m = nlohmann::json::parse(manifest);
  EXPECT_EQ(m["robot"]["dof"], 2);
  EXPECT_EQ(m["robot"]["struct"], "kinegen::generated::TwoLink");
  EXPECT_GT(m["functions"]["fk"]["mul"].get<int>(), 0);
  for (const auto& entry : fs::directory_iterator(dir / "out/two_link")) {
    EXPECT_NE(entry.path().extension(), ".tmp") << "temporary left behind";
  }
  // A 2-joint arm has no closed form: the reason is said, numeric IK applies.
  EXPECT_EQ(m["inverse_kinematics"]["analytic"], false);
  const Result text = kinegen("generate " + (dir / "arm.yaml").string() + " --out " + (dir / "out").string(), false);
  EXPECT_NE(text.out.find("no analytic IK: the analytic solver needs 6 joints, robot has 2"), std::string::npos) << text.out;
  // The same file gives the same header wherever it is named from (issue 26 item 5).
  const Result relative =
      test_support::run_process("cd " + dir.string() + " && " + KINEGEN_CLI + " generate arm.yaml --out out2 2>&1");
  ASSERT_EQ(relative.code, 0) << relative.out;
  const auto read_all = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(read_all(dir / "out/two_link/two_link.hpp"), read_all(dir / "out2/two_link/two_link.hpp"));
  EXPECT_NE(read_all(dir / "out2/two_link/two_link.hpp").find("kSourceFile = \"arm.yaml\""), std::string::npos);
  const Result ta40 =
      kinegen("generate " + std::string(KINEGEN_SOURCE_DIR "/robots/ta40.yaml") + " --out " + (dir / "out").string(), false);
  EXPECT_NE(ta40.out.find("analytic IK: ik(), decoupled method, joint 3 from a harmonic equation of degree 1"), std::string::npos)
      << ta40.out;
}

}  // namespace

namespace {

TEST(Cli, ModelExplainsEveryParameter) {
  const Result r = kinegen("model ta40 --measure position --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["identifiable"], 25);
  EXPECT_EQ(j["parameters"].size(), 42u);
  for (const auto& p : j["parameters"]) {
    if (!p["kept"].get<bool>()) {
      EXPECT_FALSE(p["explanation"].get<std::string>().empty()) << p["name"];
    }
  }
  const Result text = kinegen("model ta40 --measure pose");
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("30 of 42 parameters are identifiable"), std::string::npos) << text.out;
}

TEST(Cli, ModelRejectsUnknownMeasurementAndDegenerateRobot) {
  EXPECT_EQ(kinegen("model ta40 --measure orientation").code, 2);
  const fs::path dir = temp_dir("model");
  std::string text = kArm;
  text.replace(text.find("[-180, 180]"), 11, "[10, 10]");
  write(dir / "locked.yaml", text);
  const Result r = kinegen("model " + (dir / "locked.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no motion"), std::string::npos) << r.out;
}

}  // namespace

namespace {

TEST(Cli, CalibrationCampaignEndToEnd) {
  const fs::path dir = temp_dir("campaign");
  const std::string d = dir.string();
  ASSERT_EQ(kinegen("plan-poses ta40 --count 60 --seed 2 --out " + d + "/poses.csv").code, 0);
  ASSERT_EQ(kinegen("simulate ta40 --configurations " + d + "/poses.csv --noise 0.1 --seed 3 --truth-out " + d +
                    "/truth.yaml --out " + d + "/meas.csv")
                .code,
            0);
  ASSERT_EQ(
      kinegen("simulate ta40 --poses 300 --noise 0 --seed 4 --truth-in " + d + "/truth.yaml --out " + d + "/holdout.csv").code, 0);
  const Result cal = kinegen("calibrate ta40 --measurements " + d + "/meas.csv --out " + d + "/cal.yaml --json", false);
  ASSERT_EQ(cal.code, 0) << cal.out;
  const auto c = nlohmann::json::parse(cal.out);
  EXPECT_EQ(c["identifiable"], 25);
  EXPECT_LT(c["residuals"]["rms_after"].get<double>(), 0.25);
  const Result val = kinegen("validate ta40 --calibration " + d + "/cal.yaml --measurements " + d + "/holdout.csv --json", false);
  ASSERT_EQ(val.code, 0) << val.out;
  const auto v = nlohmann::json::parse(val.out);
  EXPECT_GT(v["improvement_rms"].get<double>(), 20);
  // Every command takes the calibrated file; fk answers with the calibrated arm.
  const auto fk_cal = nlohmann::json::parse(kinegen("fk " + d + "/cal.yaml --q 0,0,0,0,0,0 --json", false).out);
  const auto fk_nom = nlohmann::json::parse(kinegen("fk ta40 --q 0,0,0,0,0,0 --json", false).out);
  EXPECT_EQ(fk_cal["backend"], "numeric");
  EXPECT_NE(fk_cal["translation"], fk_nom["translation"]);
  EXPECT_EQ(kinegen("generate " + d + "/cal.yaml --out " + d + "/gen").code, 0);
  EXPECT_TRUE(fs::exists(dir / "gen/ta40/ta40.hpp"));
}

// A calibrated file's joint terms (here a simulated sagging TA-40) apply to
// every command: fk differs from the same file without them, ik of that pose
// returns the configuration (from the file, and as --calibration of the nominal
// arm), validate on exact measurements of that arm finds no error, and
// generate refuses to drop them.
TEST(Cli, CalibratedJointTermsApplyToEveryCommand) {
  const fs::path dir = temp_dir("joint_terms");
  const std::string d = dir.string();
  ASSERT_EQ(kinegen("simulate ta40 --poses 40 --noise 0 --seed 5 --compliance 3e-7 --truth-out " + d + "/truth.yaml --out " + d +
                    "/exact.csv")
                .code,
            0);
  std::string text = test_support::text_of(dir / "truth.yaml");
  ASSERT_NE(text.find("joint_terms:"), std::string::npos);
  write(dir / "rigid.yaml", text.substr(0, text.find("# Non-geometric joint terms")));
  const std::string q = "0.3,0.4,-0.5,0.6,0.7,0.8";
  const auto sag = nlohmann::json::parse(kinegen("fk " + d + "/truth.yaml --q " + q + " --json", false).out);
  const auto rigid = nlohmann::json::parse(kinegen("fk " + d + "/rigid.yaml --q " + q + " --json", false).out);
  double moved = 0;
  for (int i = 0; i < 3; ++i) moved += std::pow(sag["translation"][i].get<double>() - rigid["translation"][i].get<double>(), 2);
  EXPECT_GT(std::sqrt(moved), 0.5);  // mm
  std::string matrix;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) matrix += fmt_number(sag["rotation"][r][c].get<double>()) + ",";
    matrix += fmt_number(sag["translation"][r].get<double>()) + (r < 2 ? "," : "");
  }
  for (const std::string& call : {"ik " + d + "/truth.yaml", "ik ta40 --calibration " + d + "/truth.yaml"}) {
    const Result ik = kinegen(call + " --matrix " + matrix + " --json", false);
    ASSERT_EQ(ik.code, 0) << call << ": " << ik.out;
    bool found = false;
    const auto answer = nlohmann::json::parse(ik.out);
    for (const auto& s : answer["solutions"]) {
      const std::vector<double> v = s["q"];
      const std::vector<double> expected = {0.3, 0.4, -0.5, 0.6, 0.7, 0.8};
      double worst = 0;
      for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(v[i] - expected[i]));
      found = found || worst < 1e-7;
    }
    EXPECT_TRUE(found) << call << ": " << ik.out;
  }
  const Result val = kinegen("validate ta40 --calibration " + d + "/truth.yaml --measurements " + d + "/exact.csv --json", false);
  ASSERT_EQ(val.code, 0) << val.out;
  EXPECT_LT(nlohmann::json::parse(val.out)["calibrated"]["rms"].get<double>(), 1e-3);  // mm; the sag is about 1 mm
  // Generated code applies the terms (codegen/joint_terms.hpp; GeneratedJointTerms.* checks its numbers).
  const Result gen = kinegen("generate " + d + "/truth.yaml --out " + d + "/gen");
  ASSERT_EQ(gen.code, 0) << gen.out;
  const std::string generated = test_support::text_of(dir / "gen" / "ta40" / "ta40.hpp");
  EXPECT_NE(generated.find("struct Ta40 final : ::kinegen::WithJointTerms<Ta40_Geometric, Ta40_JointTerms>"), std::string::npos);
}

// A calibrated URDF holds the identified geometry (no error entries): ik --calibration must use it.
TEST(Cli, IkWithACalibratedUrdfSolvesForTheCalibratedArm) {
  const fs::path dir = temp_dir("calibrated_urdf_ik");
  const std::string urdf = std::string(KINEGEN_SOURCE_DIR) + "/robots/ur5e.urdf", truth = (dir / "true.urdf").string();
  ASSERT_EQ(kinegen("simulate " + urdf + " --poses 2 --noise 0 --seed 3 --translation-error 0.002 --truth-out " + truth +
                    " --out " + (dir / "m.csv").string())
                .code,
            0);
  const std::vector<double> q = {0.3, -1.2, 1.4, -0.8, 1.1, 0.4};
  const auto fk = nlohmann::json::parse(kinegen("fk " + truth + " --q 0.3,-1.2,1.4,-0.8,1.1,0.4 --json", false).out);
  std::string matrix;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) matrix += fmt_number(fk["rotation"][i][j].get<double>()) + ",";
    matrix += fmt_number(fk["translation"][i].get<double>()) + (i < 2 ? "," : "");
  }
  auto nearest = [&](const std::string& extra) {
    const Result r = kinegen("ik " + urdf + extra + " --matrix " + matrix + " --json", false);
    EXPECT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    double best = 1e9;
    for (const auto& s : j["solutions"]) {
      double d = 0;
      for (int i = 0; i < 6; ++i) d = std::max(d, std::abs(s["q"][i].get<double>() - q[i]));
      best = std::min(best, d);
    }
    return best;
  };
  EXPECT_LT(nearest(" --calibration " + truth), 1e-6);
  EXPECT_GT(nearest(""), 1e-3);  // the nominal arm needs other joint values
}

TEST(Cli, CalibrationBadInput) {
  const fs::path dir = temp_dir("calbad");
  const std::string d = dir.string();
  write(dir / "short.csv", "q1,q2,q3,q4,q5,q6,x,y,z\n0,0,0,0,0,0,1,2,3\n");
  Result r = kinegen("calibrate ta40 --measurements " + d + "/short.csv --out " + d + "/cal.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("fewer than the 25 identifiable parameters"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "cal.yaml"));
  write(dir / "bad.csv", "q1,q2,q3,q4,q5,q6,x,y,z\n0,0,0,0,0,0,1,2\n");
  r = kinegen("calibrate ta40 --measurements " + d + "/bad.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.csv:2:1: row has 8 columns"), std::string::npos) << r.out;
  // A calibration of another robot does not validate this one.
  ASSERT_EQ(kinegen("simulate puma560 --poses 50 --noise 0.0001 --truth-out " + d + "/puma.yaml --out " + d + "/p.csv").code, 0);
  r = kinegen("validate ta40 --calibration " + d + "/puma.yaml --measurements " + d + "/short.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("is not a calibration of robot"), std::string::npos) << r.out;
}

}  // namespace

namespace {

// The pose of `robot` at q at full JSON precision, as --matrix takes it: the 3 x 4 [R | p] row by row.
std::string exact_matrix(const std::string& robot, const std::string& q) {
  const auto fk = nlohmann::json::parse(kinegen("fk " + robot + " --q " + q + " --json", false).out);
  std::string exact;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) exact += nlohmann::json(fk["rotation"][r][c]).dump() + ",";
    exact += nlohmann::json(fk["translation"][r]).dump() + (r < 2 ? "," : "");
  }
  return exact;
}

TEST(Cli, IkPrintsEverySolutionAndReportsUnreachable) {
  const std::string exact = exact_matrix("ta40", "0.3,0.2,-0.9,0.4,0.7,-0.3");
  const Result r = kinegen("ik ta40 --matrix " + exact + " --current 0.3,0.2,-0.9,0.4,0.7,-0.3 --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "analytic");
  EXPECT_EQ(j["code"], "generated");  // the ik() emitted into generated/ta40/ta40.hpp
  EXPECT_GE(j["solutions"].size(), 4u);
  const auto chosen = j["solutions"][j["chosen"].get<int>()]["q"];
  EXPECT_NEAR(chosen[0].get<double>(), 0.3, 1e-6);
  EXPECT_NEAR(chosen[2].get<double>(), -0.9, 1e-6);
  const Result far = kinegen("ik ta40 --xyz 5000,0,0 --rpy 0,0,0");
  EXPECT_EQ(far.code, 1);
  EXPECT_NE(far.out.find("unreachable"), std::string::npos) << far.out;
  const Result two = kinegen("ik ta40 --xyz 1,2 --rpy 0,0,0");
  EXPECT_EQ(two.code, 2);
  EXPECT_EQ(two.out, "error: --xyz: expected 3 values, got 2\n");
  const Result scaled = kinegen("ik ta40 --matrix 1,0,0,0,0,1,0,0,0,0,2,0");  // not a rotation
  EXPECT_EQ(scaled.code, 2);
  EXPECT_EQ(scaled.out, "error: --matrix: the 3 x 3 block is not a rotation (orthonormal, determinant +1) within 1e-6\n");
  const Result numeric = kinegen("ik ur5 --xyz 0.3,0.2,0.4 --position-only --json", false);
  ASSERT_EQ(numeric.code, 0) << numeric.out;
  EXPECT_EQ(nlohmann::json::parse(numeric.out)["method"], "numeric");
}

// Every turn (issue 26 item 1): the UR5 (limits +-360 deg) at the issue's target,
// its current configuration with q6 - 2 pi: that configuration itself is chosen,
// and --all-turns lists the 512 copies within the limits, each on the target.
TEST(Cli, IkChoosesTheCurrentTurnAndListsEveryTurn) {
  const std::string exact = exact_matrix("ur5", "0.3,-1.2,1.4,-0.5,1.1,0.7");
  const std::string current = " --current 0.3,-1.2,1.4,-0.5,1.1," + fmt_number(0.7 - 2 * M_PI);
  const Result one = kinegen("ik ur5 --matrix " + exact + current + " --json", false);
  ASSERT_EQ(one.code, 0) << one.out;
  const auto j = nlohmann::json::parse(one.out);
  const auto chosen = j["solutions"][j["chosen"].get<int>()]["q"];
  const std::vector<double> expected = {0.3, -1.2, 1.4, -0.5, 1.1, 0.7 - 2 * M_PI};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(chosen[i].get<double>(), expected[i], 1e-9) << i;
  const Result all = kinegen("ik ur5 --matrix " + exact + current + " --all-turns --json", false);
  ASSERT_EQ(all.code, 0) << all.out;
  const auto a = nlohmann::json::parse(all.out);
  EXPECT_TRUE(a["all_turns"].get<bool>());
  ASSERT_EQ(a["solutions"].size(), 512u);
  for (const auto& s : a["solutions"]) {
    EXPECT_TRUE(s["within_limits"].get<bool>());
    EXPECT_LT(s["position_residual"].get<double>(), 1e-9);
    EXPECT_LT(s["rotation_residual"].get<double>(), 1e-9);
  }
  const auto chosen_all = a["solutions"][a["chosen"].get<int>()]["q"];
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(chosen_all[i].get<double>(), expected[i], 1e-9) << i;
  // Weights: joint 6 weighed 0, the chooser picks by the other joints alone (still the same configuration).
  const Result weighted = kinegen("ik ur5 --matrix " + exact + current + " --weights 1,1,1,1,1,0 --json", false);
  ASSERT_EQ(weighted.code, 0) << weighted.out;
  const auto w = nlohmann::json::parse(weighted.out);
  EXPECT_NEAR(w["solutions"][w["chosen"].get<int>()]["q"][4].get<double>(), 1.1, 1e-9);
}

// kinegen export (issue 26 item 3): the ABB IRB 2400's OPW parameters as
// opw_kinematics publishes them, to a file MoveIt's OPW plugin reads; DH and
// URDF as further formats of the one command.
TEST(Cli, ExportWritesOpwDhAndUrdf) {
  const fs::path dir = temp_dir("export");
  const std::string abb = std::string(KINEGEN_SOURCE_DIR) + "/tests/io/files/abb_irb2400.urdf";
  const Result opw = kinegen("export " + abb + " --format opw --out " + (dir / "opw.yaml").string());
  ASSERT_EQ(opw.code, 0) << opw.out;
  const std::string text = test_support::text_of(dir / "opw.yaml");
  for (const char* line : {"  a1: 0.1\n", "  a2: -0.135\n", "  b: 0\n", "  c1: 0.615\n", "  c2: 0.705\n", "  c3: 0.755\n",
                           "  c4: 0.085\n", "kinematics_solver_joint_offsets: [0, 0, -1.5707963267949, 0, 0, 0]\n",
                           "kinematics_solver_joint_sign_corrections: [1, 1, 1, 1, 1, 1]\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << " in\n" << text;
  }
  // The DH case reads back as the same arm.
  const Result dh = kinegen("export " + abb + " --format dh --out " + (dir / "abb_dh.yaml").string());
  ASSERT_EQ(dh.code, 0) << dh.out;
  const auto a = nlohmann::json::parse(kinegen("fk " + abb + " --q 0.1,0.2,0.3,0.4,0.5,0.6 --json", false).out);
  const auto b =
      nlohmann::json::parse(kinegen("fk " + (dir / "abb_dh.yaml").string() + " --q 0.1,0.2,0.3,0.4,0.5,0.6 --json", false).out);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a["translation"][i].get<double>(), b["translation"][i].get<double>(), 1e-9);
  const Result urdf = kinegen("export ta40 --format urdf --name my_ta40");
  ASSERT_EQ(urdf.code, 0);
  EXPECT_NE(urdf.out.find("<robot name=\"my_ta40\""), std::string::npos) << urdf.out.substr(0, 300);
}

// The worked example of docs/calibration.md (issue 26 item 2): ur_description's
// UR10 file is the robot, calibrated on the real Series A (development data),
// and written back as a UR calibration file with the controller's hash.
TEST(Cli, RealUr10CalibrationIsWrittenAsAUrCalibrationFile) {
  const std::string data = std::string(KINEGEN_SOURCE_DIR) + "/../shared/data/realdata/ipa_ur10_landgraf/";
  KINEGEN_REQUIRE_REAL_DATA(fs::exists(data), data);
  const fs::path dir = temp_dir("ur_export");
  const std::string ur = data + "nominal/ur10_default_kinematics.yaml";
  const Result cal =
      kinegen("calibrate " + ur + " --measurements " + data + "Series_A/measurements_grid.csv --format " +
              KINEGEN_SOURCE_DIR "/examples/tracker/ipa_ur10_position.yaml --frame sensor --out " + (dir / "cal.yaml").string());
  ASSERT_EQ(cal.code, 0) << cal.out;
  EXPECT_NE(cal.out.find("-> 0.0004"), std::string::npos) << cal.out;  // 0.44 mm RMS in the tracker's frame
  const Result exported = kinegen("export " + ur + " --calibration " + (dir / "cal.yaml").string() + " --format ur --out " +
                                  (dir / "ur10_calibration.yaml").string());
  ASSERT_EQ(exported.code, 0) << exported.out;
  EXPECT_NE(exported.out.find("warning: E_6 (after the last joint: the tool's offset from tool0"), std::string::npos)
      << exported.out;
  const std::string text = test_support::text_of(dir / "ur10_calibration.yaml");
  EXPECT_NE(text.find("  hash: calib_17227329492635474227\n"), std::string::npos) << text;
  // Every kinegen command reads it as a robot; it is the calibrated arm up to tool0.
  const Result fk = kinegen("fk " + (dir / "ur10_calibration.yaml").string() + " --q 0.1,-1.2,1.3,0.4,1.5,0.6");
  EXPECT_EQ(fk.code, 0) << fk.out;
  EXPECT_EQ(kinegen("export " + ur + " --calibration " + (dir / "cal.yaml").string() + " --format opw").code, 2);
}

// The issue's example: a UR5 target had 7 numeric solutions; the generated
// three-parallel-axes ik() gives all 8. A Panda with a free joint, and a scan of it.
TEST(Cli, IkClosedFormsBeyondTheSphericalWrist) {
  const Result ur5 = kinegen("ik ur5 --xyz 0.4,0.2,0.3 --rpy 3.1,0,0 --json", false);
  ASSERT_EQ(ur5.code, 0) << ur5.out;
  const auto u = nlohmann::json::parse(ur5.out);
  EXPECT_EQ(u["method"], "analytic");
  EXPECT_EQ(u["code"], "generated");
  EXPECT_EQ(u["structure"], "three parallel axes");
  EXPECT_EQ(u["solutions"].size(), 8u);
  const Result text = kinegen("ik ur5 --xyz 0.4,0.2,0.3 --rpy 3.1,0,0");
  EXPECT_NE(text.out.find("8 solution(s) (analytic IK, generated code, three parallel axes)"), std::string::npos) << text.out;
  const Result panda = kinegen("ik panda --xyz 0.4,0.1,0.5 --rpy 3.1,0.2,0 --free 0.5 --json", false);
  ASSERT_EQ(panda.code, 0) << panda.out;
  const auto p = nlohmann::json::parse(panda.out);
  EXPECT_EQ(p["structure"], "spherical wrist");
  ASSERT_GE(p["solutions"].size(), 1u);
  for (const auto& s : p["solutions"]) EXPECT_DOUBLE_EQ(s["q"][6].get<double>(), 0.5);  // joint 7 held
  const Result held3 = kinegen("ik panda --xyz 0.4,0.1,0.5 --rpy 3.1,0.2,0 --free 0.2 --free-joint 3 --json", false);
  ASSERT_EQ(held3.code, 0) << held3.out;
  EXPECT_EQ(nlohmann::json::parse(held3.out)["structure"], "general 6R");
  const Result scan = kinegen("ik panda --xyz 0.4,0.1,0.5 --rpy 3.1,0.2,0 --scan 16 --current 0,0,0,-1.5,0,1.6,0.8 --json", false);
  ASSERT_EQ(scan.code, 0) << scan.out;
  const auto sc = nlohmann::json::parse(scan.out);
  EXPECT_GE(sc["solutions"].size(), 16u);
  EXPECT_GE(sc["chosen"].get<int>(), 0);
  const Result generate =
      kinegen("generate " + std::string(KINEGEN_SOURCE_DIR) + "/robots/ur5.yaml --out " + temp_dir("generate_ur5").string());
  EXPECT_NE(
      generate.out.find("analytic IK: ik(), three_parallel_axes method (joint axes 2, 3 and 4 parallel, axes 5 and 6 meet)"),
      std::string::npos)
      << generate.out;
}

}  // namespace

TEST(Cli, CalibrateCamerasOnTheOpenCvSamples) {
  const fs::path dir = temp_dir("cameras");
  const std::string data = "/usr/share/doc/opencv-doc/examples/data/";
  const Result r = kinegen("calibrate-cameras --left '" + data + "left??.jpg' --right '" + data +
                               "right??.jpg' --board 9x6 --square 25 --out " + (dir / "cameras.yaml").string() + " --json",
                           false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pairs"], 13);
  EXPECT_LT(j["left"]["rms_px"].get<double>(), 0.3);
  EXPECT_NEAR(j["baseline"].get<double>() / 25, 3.33, 0.05);
  EXPECT_TRUE(fs::exists(dir / "cameras.yaml"));
  // Unpaired globs and a board that is not COLSxROWS are bad input.
  EXPECT_EQ(kinegen("calibrate-cameras --left '" + data + "left??.jpg' --right '" + data +
                    "right0?.jpg' --board 9x6 --square 25 --out " + (dir / "x.yaml").string())
                .code,
            2);
  const Result bad_board = kinegen("calibrate-cameras --left '" + data + "left??.jpg' --right '" + data +
                                   "right??.jpg' --board nine --square 25 --out " + (dir / "x.yaml").string());
  EXPECT_EQ(bad_board.code, 2);
  EXPECT_NE(bad_board.out.find("--board"), std::string::npos) << bad_board.out;
  EXPECT_FALSE(fs::exists(dir / "x.yaml"));
}

TEST(Cli, MatchDrawsAndReportsAHomography) {
  const fs::path dir = temp_dir("match");
  const std::string data = "/usr/share/doc/opencv-doc/examples/data/";
  const Result r = kinegen(
      "match " + data + "graf1.png " + data + "graf3.png --model homography --draw " + (dir / "m.png").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model"], "homography");
  EXPECT_GT(j["inliers"].get<int>(), 50);
  EXPECT_EQ(j["matches"].size(), j["inliers"].get<std::size_t>());
  EXPECT_TRUE(fs::exists(dir / "m.png"));
  const Result missing = kinegen("match " + data + "graf1.png /no/such.png");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("/no/such.png"), std::string::npos) << missing.out;
  const Result epipolar = kinegen("match " + data + "graf1.png " + data + "graf3.png --model epipolar");
  EXPECT_EQ(epipolar.code, 2);
  EXPECT_NE(epipolar.out.find("--cameras"), std::string::npos) << epipolar.out;
}

TEST(Cli, UrdfExportAndDhTable) {
  const fs::path dir = temp_dir("urdf");
  ASSERT_EQ(kinegen("urdf puma560 --out " + (dir / "puma.urdf").string()).code, 0);
  // The exported URDF's DH table reproduces the arm (dh checks it by FK before printing).
  const Result dh = kinegen("dh " + (dir / "puma.urdf").string() + " --out " + (dir / "puma_dh.yaml").string());
  ASSERT_EQ(dh.code, 0) << dh.out;
  const Result a = kinegen("fk puma560 --q 0.1,0.2,0.3,0.4,0.5,0.6 --json", false);
  const Result b = kinegen("fk " + (dir / "puma_dh.yaml").string() + " --q 0.1,0.2,0.3,0.4,0.5,0.6 --json", false);
  ASSERT_EQ(b.code, 0) << b.out;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ja["translation"][i].get<double>(), jb["translation"][i].get<double>(), 1e-12);
  // A URDF without a <kinegen> element needs --base and --tip.
  const std::string urdf = KINEGEN_SOURCE_DIR "/tests/robots/skew_urdf.urdf";
  std::string text = test_support::text_of(urdf);
  text.erase(text.find("<kinegen"), text.find("/>", text.find("<kinegen")) + 2 - text.find("<kinegen"));
  write(dir / "plain.urdf", text);
  const Result unnamed = kinegen("dh " + (dir / "plain.urdf").string());
  EXPECT_EQ(unnamed.code, 2);
  EXPECT_NE(unnamed.out.find("--base"), std::string::npos) << unnamed.out;
  EXPECT_EQ(kinegen("dh " + (dir / "plain.urdf").string() + " --base pedestal --tip tcp").code, 0);
  EXPECT_EQ(kinegen("generate " + (dir / "plain.urdf").string() + " --base pedestal --tip tcp --out " + dir.string()).code, 0);
  EXPECT_TRUE(fs::exists(dir / "skew_urdf" / "skew_urdf.hpp"));
  const Result wrong_tip = kinegen("dh " + (dir / "plain.urdf").string() + " --base pedestal --tip nowhere");
  EXPECT_EQ(wrong_tip.code, 2);
  EXPECT_NE(wrong_tip.out.find("no link named 'nowhere'"), std::string::npos) << wrong_tip.out;
}

TEST(Cli, DemoRejectsBadInputBeforeWriting) {
  const fs::path dir = temp_dir("demo") / "out";
  const Result robot = kinegen("demo puma560 --out " + dir.string());
  EXPECT_EQ(robot.code, 2);
  EXPECT_NE(robot.out.find("millimetres"), std::string::npos) << robot.out;
  const Result pixel = kinegen("demo ta40 --pixel 5000,3 --out " + dir.string());
  EXPECT_EQ(pixel.code, 2);
  EXPECT_NE(pixel.out.find("--pixel"), std::string::npos) << pixel.out;
  EXPECT_FALSE(fs::exists(dir));
}
