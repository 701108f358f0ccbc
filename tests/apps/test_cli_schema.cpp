// One result, one schema: every calibrate mode's --json (several points per
// pose too), on cheap simulated inputs, follows docs/schema/calibration-result.schema.json (the camera modes,
// whose inputs are rendered images, are checked where their tests render them:
// test_cli_arm_cameras.cpp, test_cli_arm_features.cpp, test_cli_loop_cameras.cpp);
// and an output that breaks the schema fails the check.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "calibration_schema.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::expect_calibration_schema;
using test_support::kinegen;
using test_support::temp_dir;

const std::string kTree = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf";
const std::string kLoop = " --loop camera_optical_frame:right_board";

// calibrate ARGS --json: exit 0, the mode it says, and the schema.
nlohmann::json calibrated(const std::string& args, const std::string& mode) { return test_support::calibrated_json(args, mode); }

// Three files a.csv, b.csv, c.csv of one simulated true TA-40 (50 poses, 0.05 mm noise; `extra`: more simulate
// options), as --measurements arguments ("" when a simulation failed).
std::string three_sessions(const fs::path& dir, const std::string& extra) {
  std::string files;
  for (const char* name : {"a", "b", "c"}) {
    const std::string file = (dir / (std::string(name) + ".csv")).string();
    const std::string truth = (dir / "truth.yaml").string(), seed = std::to_string(name[0]);
    if (kinegen("simulate ta40 --poses 50 --noise 0.05" + extra + " --seed " + seed +
                (name[0] == 'a' ? " --truth-out " : " --truth-in ") + truth + " --out " + file)
            .code != 0)
      return "";
    files += " --measurements " + file;
  }
  return files;
}

TEST(CalibrationSchema, EveryInstrumentModeFollowsIt) {
  const fs::path dir = temp_dir("instrument");
  const std::string a = (dir / "a.csv").string(), b = (dir / "b.csv").string(), pose = (dir / "pose.csv").string();
  ASSERT_EQ(kinegen("simulate ta40 --poses 60 --noise 0.1 --seed 2 --out " + a).code, 0);
  ASSERT_EQ(kinegen("simulate ta40 --poses 60 --noise 0.1 --seed 3 --out " + b).code, 0);
  ASSERT_EQ(kinegen("simulate ta40 --poses 60 --noise 0.1 --measure pose --seed 4 --out " + pose).code, 0);
  const auto world = calibrated("ta40 --measurements " + a + " --out " + (dir / "c.yaml").string(), "instrument");
  EXPECT_EQ(world["outputs"]["calibrated_robot"], (dir / "c.yaml").string());
  EXPECT_EQ(world["identifiable"], world["parameters"].size());
  EXPECT_EQ(world["parameters"].size() + world["eliminated"].size(), 42u);
  calibrated("ta40 --measurements " + a + " --method linear", "instrument");
  const auto terms = calibrated("ta40 --measurements " + a + " --measurements " + b + " --terms auto --loss none", "instrument");
  EXPECT_EQ(terms["joint_terms"]["cross_validation"].size(), 4u);
  EXPECT_EQ(terms["sources"].size(), 2u);
  const auto weighted = calibrated("ta40 --measurements " + pose + " --pose-weights estimated", "instrument");
  EXPECT_EQ(weighted["pose_weights"]["mode"], "estimated");
  const auto sensor = calibrated(
      "ta40 --frame sensor --measurements " + a + " --measurements " + b + " --frames-out " + (dir / "frames.yaml").string(),
      "sensor-frames");
  ASSERT_EQ(sensor["mounts"].size(), 2u);
  EXPECT_EQ(sensor["mounts"][1]["name"], b);
  EXPECT_EQ(sensor["outputs"]["sensor_frames"], (dir / "frames.yaml").string());
}

// Several points per pose (a format with `positions`): the points on the last link, in the world frame and in
// sensor frames, and each point's own weight.
TEST(CalibrationSchema, SeveralPointsPerPoseFollowIt) {
  const fs::path dir = temp_dir("tool_points");
  const std::string a = (dir / "a.csv").string(), b = (dir / "b.csv").string(), format = (dir / "format.yaml").string();
  const std::string markers =
      " --noise 0.0001 --marker 0.05,0,0.12 --marker 0,0.06,0.13 --marker -0.04,-0.03,0.16 --hidden 0.25 --poses 40";
  ASSERT_EQ(kinegen("simulate ur5" + markers + " --seed 2 --out " + a).code, 0);
  ASSERT_EQ(kinegen("simulate ur5" + markers + " --seed 3 --out " + b).code, 0);
  std::ofstream(format) << "positions: [[x1, y1, z1], [x2, y2, z2], [x3, y3, z3]]\n";
  const std::string points = (dir / "points.yaml").string();
  const auto world = calibrated("ur5 --measurements " + a + " --format " + format + " --tool-points-out " + points, "instrument");
  ASSERT_EQ(world["points"].size(), 3u);
  EXPECT_EQ(world["points"][2]["name"], "x3,y3,z3");
  EXPECT_EQ(world["points"][2]["parent"], "last link");
  EXPECT_EQ(world["mounts"].size(), 0u);
  EXPECT_EQ(world["outputs"]["tool_points"], points);
  EXPECT_EQ(world["pose_weights"]["mode"], "reach");
  const auto weighted = calibrated("ur5 --measurements " + a + " --format " + format + " --pose-weights estimated", "instrument");
  EXPECT_EQ(weighted["pose_weights"], nlohmann::json({{"mode", "estimated"}, {"per_point", true}}));
  for (const auto& p : weighted["points"]) EXPECT_GT(p["estimated_sigma"].get<double>(), 0) << p;
  const auto sensor = calibrated("ur5 --frame sensor --measurements " + a + " --measurements " + b + " --format " + format +
                                     " --frames-out " + (dir / "frames.yaml").string(),
                                 "sensor-frames");
  ASSERT_EQ(sensor["mounts"].size(), 2u);
  EXPECT_EQ(sensor["mounts"][1]["kind"], "sensor-frame");
  EXPECT_EQ(sensor["mounts"][1]["name"], b);
  EXPECT_EQ(sensor["points"].size(), 3u);
  EXPECT_EQ(sensor["sources"].size(), 2u);
  EXPECT_EQ(sensor["outputs"]["sensor_frames"], (dir / "frames.yaml").string());
}

TEST(CalibrationSchema, FixedPointsAndLoopsFollowIt) {
  const fs::path dir = temp_dir("points_loops");
  const std::string plan = (dir / "plan.csv").string(), poses = (dir / "poses.csv").string();
  ASSERT_EQ(kinegen("plan-poses ta40 --point a,1200,300,200 --point b,1200,350,200 --count 12 --out " + plan).code, 0);
  const auto points = calibrated("ta40 --points " + plan + " --distance a,b,50", "fixed-points");
  EXPECT_EQ(points["points"].size(), 2u);
  EXPECT_EQ(points["points"][0]["parent"], "world");
  EXPECT_EQ(points["prior"]["kind"], "relevance");
  EXPECT_EQ(points["held"].size(), points["prior"]["held_at_nominal"].size());
  calibrated("ta40 --points " + plan + " --distance a,b,50 --prior none --terms compliance", "fixed-points");
  ASSERT_EQ(kinegen("simulate " + kTree + kLoop +
                    " --target-normal 0,0,-1 --measure pose --noise 0.0005 --rotation-noise 0.1 "
                    "--poses 40 --seed 3 --out " +
                    poses)
                .code,
            0);
  const auto loop = calibrated(kTree + kLoop + " --target-poses " + poses, "loop");
  EXPECT_EQ(loop["parameters"][0]["in_tree"], "the mount of camera_optical_frame on head_2_link");
  EXPECT_EQ(loop["loop"]["fit"]["calibrated"]["count"], 40);
}

// --cross-validate sessions: each file (or placement) held out in turn, in the world frame, in sensor frames and at
// fixed points; the table in the JSON, the text and the report; one session is refused (exit 2, nothing written).
TEST(CalibrationSchema, CrossValidationBySessionFollowsIt) {
  const fs::path dir = temp_dir("cross_validation");
  const std::string files = three_sessions(dir, "");
  ASSERT_FALSE(files.empty());
  const std::string report = (dir / "report").string();
  const auto world = calibrated("ta40" + files + " --cross-validate sessions --report " + report, "instrument");
  const auto& cv = world["cross_validation"];
  ASSERT_EQ(cv["sessions"].size(), 3u);
  EXPECT_EQ(cv["sessions"][1]["name"], (dir / "b.csv").string());
  ASSERT_EQ(cv["levels"].size(), 3u);
  EXPECT_EQ(cv["levels"][2]["level"], "geometric");
  EXPECT_TRUE(cv["levels"][2]["holds"]);
  EXPECT_EQ(cv["recommended"], "geometric");
  EXPECT_LT(cv["levels"][2]["held_out"][0]["rms"].get<double>(), 0.02 * cv["sessions"][0]["nominal"]["rms"].get<double>());
  EXPECT_EQ(nlohmann::json::parse(test_support::text_of(report + "/report.json"))["cross_validation"]["recommended"],
            "geometric");
  EXPECT_NE(test_support::text_of(report + "/report.html").find("Recommended level: geometric"), std::string::npos);
  const auto text = kinegen("calibrate ta40" + files + " --cross-validate sessions --terms compliance");
  EXPECT_NE(text.out.find("cross-validation by session: held-out position error (mm)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("recommended level: "), std::string::npos);
  EXPECT_NE(text.out.find("as-given"), std::string::npos);
  const auto sensor =
      calibrated("ta40 --frame sensor" + files + " --cross-validate sessions --parameters joint-offsets", "sensor-frames");
  EXPECT_EQ(sensor["cross_validation"]["levels"].size(), 3u);
  const std::string plan = (dir / "plan.csv").string();
  ASSERT_EQ(kinegen("plan-poses ta40 --point a,1200,300,200 --point b,1200,350,200 --point c,900,-300,400 --point d,900,-250,400 "
                    "--count 12 --out " +
                    plan)
                .code,
            0);
  const auto points =
      calibrated("ta40 --points " + plan + " --distance a,b,50 --distance c,d,50 --cross-validate sessions", "fixed-points");
  ASSERT_EQ(points["cross_validation"]["sessions"].size(), 2u);
  EXPECT_EQ(points["cross_validation"]["sessions"][0]["name"], "a+b");
  EXPECT_EQ(points["cross_validation"]["what"], "spread about each point's mean");
  const auto one = kinegen("calibrate ta40 --measurements " + (dir / "a.csv").string() + " --cross-validate sessions --out " +
                           (dir / "one.yaml").string());
  EXPECT_EQ(one.code, 2);
  EXPECT_NE(one.out.find("--cross-validate: sessions: holding each session out needs 2 sessions or more"), std::string::npos)
      << one.out;
  EXPECT_FALSE(fs::exists(dir / "one.yaml"));
}

// --loss auto (`frame`: "" for the world frame, or " --frame sensor") on three simulated TA-40 files with 10 % gross
// outliers of 2 mm: each file held out in turn, every loss fitted on the others; a robust loss predicts the held-out
// files better and is the one the calibration then uses (JSON, checked against the schema as `mode`); one file is
// refused (exit 2, nothing written). Returns the files as --measurements arguments.
std::string expect_robust_loss_chosen(const fs::path& dir, const std::string& frame, const std::string& mode) {
  const std::string files = three_sessions(dir, " --outliers 0.1 --outlier-size 2");
  EXPECT_FALSE(files.empty());
  const auto j = calibrated("ta40" + frame + files + " --loss auto", mode);
  const auto& losses = j["loss_selection"];
  EXPECT_EQ(losses["by"], "sessions");
  EXPECT_EQ(losses["sessions"][2], (dir / "c.csv").string());
  EXPECT_NE(losses["chosen"], "none") << losses;
  EXPECT_EQ(j["termination"]["loss"], losses["chosen"]);
  if (losses["candidates"].size() == 3u) {
    EXPECT_LT(losses["candidates"][losses["chosen"] == "huber" ? 1 : 2]["mean_rms"].get<double>(),
              0.99 * losses["candidates"][0]["mean_rms"].get<double>());
  } else {
    ADD_FAILURE() << "expected 3 candidates: " << losses;
  }
  const std::string out = (dir / "one.yaml").string();
  const auto one = kinegen("calibrate ta40" + frame + " --measurements " + (dir / "a.csv").string() + " --loss auto --out " + out);
  EXPECT_EQ(one.code, 2);
  EXPECT_NE(one.out.find("loss: auto holds each session out in turn: it needs 2 measurement files or more"), std::string::npos)
      << one.out;
  EXPECT_FALSE(fs::exists(out));
  return files;
}

// In the world frame, and the text says which loss was chosen.
TEST(CalibrationSchema, LossChosenBySessionFollowsIt) {
  const fs::path dir = temp_dir("loss_auto");
  const std::string files = expect_robust_loss_chosen(dir, "", "instrument");
  const auto text = kinegen("calibrate ta40" + files + " --loss auto");
  EXPECT_NE(text.out.find("loss chosen by holding each session out in turn: "), std::string::npos) << text.out;
}

// In the sensor frame: each file in its own frame, the held-out file's frame registered with the arm fitted on the
// others; the loss_selection section as in the world frame, and the sensor-frame solve uses the chosen loss.
TEST(CalibrationSchema, LossChosenBySessionInSensorFrames) {
  expect_robust_loss_chosen(temp_dir("loss_auto_sensor"), " --frame sensor", "sensor-frames");
}

// The checker fails what breaks the schema, naming where: the old keys, a missing section, a wrong type.
TEST(CalibrationSchema, AnOutputThatBreaksItFails) {
  const fs::path dir = temp_dir("broken");
  const std::string a = (dir / "a.csv").string();
  ASSERT_EQ(kinegen("simulate ta40 --poses 40 --noise 0.1 --seed 2 --out " + a).code, 0);
  const auto r = kinegen("calibrate ta40 --measurements " + a + " --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json good = nlohmann::json::parse(r.out);
  ASSERT_EQ(test_support::calibration_schema_check(good.dump()).code, 0);
  // Each broken copy in its own file, all checked by one run of the checker: each must fail, saying where.
  std::vector<std::pair<std::string, std::string>> broken;  // (file, what the checker must say about it)
  auto with = [&](const std::function<void(nlohmann::json&)>& change, const std::string& expected) {
    nlohmann::json j = good;
    change(j);
    const std::string file = (dir / ("broken" + std::to_string(broken.size()) + ".json")).string();
    std::ofstream(file) << j.dump(2);
    broken.emplace_back(file, expected);
  };
  with([](nlohmann::json& j) { j.erase("parameters"); }, "'parameters' is a required property");
  with([](nlohmann::json& j) { j["rms_after"] = 0.1; }, "'rms_after' was unexpected");
  with(
      [](nlohmann::json& j) {
        j["parameters"][0]["value"] = j["parameters"][0]["estimate"];
        j["parameters"][0].erase("estimate");
      },
      "parameters/0");
  with([](nlohmann::json& j) { j["termination"] = "converged"; }, "termination");
  with(
      [](nlohmann::json& j) {
        j["mode"] = "fixed-points";
        j["measurement"] = "contacts";
      },
      "'fixed_points' is a required property");
  with([](nlohmann::json& j) { j["parameters"][0]["stddev"] = nullptr; }, "parameters/0/stddev");
  with([](nlohmann::json& j) { j["units"]["length"] = "inch"; }, "units/length");
  with([](nlohmann::json& j) { j["pose_weights"]["per_point"] = true; }, "pose_weights");  // per point only when estimated
  with([](nlohmann::json& j) { j["cross_validation"] = {{"by", "rows"}}; }, "cross_validation");
  std::vector<std::string> files;
  for (const auto& b : broken) files.push_back(b.first);
  const auto check = test_support::check_calibration_schema(files);
  EXPECT_EQ(check.code, 1) << check.out;
  for (const auto& [file, expected] : broken) {
    bool said = false;  // a line of this file's that says it
    std::istringstream lines(check.out);
    for (std::string line; std::getline(lines, line);)
      said |= line.rfind(file + ":", 0) == 0 && line.find(expected) != std::string::npos;
    EXPECT_TRUE(said) << file << ": expected '" << expected << "' in:\n" << check.out;
  }
}

}  // namespace
