// The calibrate, validate and simulate workflows (report/calibration_runs.hpp,
// validation.hpp, simulation.hpp) on files, as the CLI calls them: a simulated
// campaign calibrated in the world frame, in sensor frames, with several
// markers per pose and at fixed points; each validated on held-out rows; bad
// input refused before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "kinegen/calibration/planning.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/report/calibration_runs.hpp"
#include "kinegen/report/simulation.hpp"
#include "kinegen/report/validation.hpp"
#include "process.hpp"

namespace {

using namespace kinegen;
namespace fs = std::filesystem;
using test_support::temp_dir;

// `poses` exact measurements (no noise) of ur5 with the true errors of `truth` (written there when it does not exist yet).
report::RunOutput simulate(const Robot& robot, const fs::path& out, const fs::path& truth, int poses, std::uint64_t seed,
                           const std::vector<Eigen::Vector3d>& markers = {}) {
  report::CampaignSimulation in;
  std::optional<ChainModel> true_arm;
  if (fs::exists(truth)) true_arm = load_robot_file(truth.string());
  in.true_arm = true_arm ? &*true_arm : nullptr;
  in.truth_out = true_arm ? "" : truth.string();
  in.out = out.string();
  in.poses = poses;
  in.seed = seed;
  in.markers = markers;
  return report::simulate_campaign(robot, in);
}

TEST(CalibrationRuns, SimulateCalibrateValidateInTheWorldFrame) {
  const fs::path dir = temp_dir("world");
  const auto robot = load_robot("ur5");
  const report::RunOutput sim = simulate(*robot, dir / "train.csv", dir / "truth.yaml", 60, 1);
  EXPECT_EQ(sim.json["poses"], 60);
  EXPECT_EQ(sim.json["measurement"], "position");
  EXPECT_NE(sim.text.find("simulated 60 position measurements of ur5"), std::string::npos) << sim.text;
  ASSERT_TRUE(fs::exists(dir / "train.csv") && fs::exists(dir / "truth.yaml"));
  simulate(*robot, dir / "held.csv", dir / "truth.yaml", 30, 2);  // the same true arm, other poses

  report::MeasurementCalibration in;
  in.files = {(dir / "train.csv").string()};
  in.out = (dir / "cal.yaml").string();
  const report::CalibrationRun run = report::calibrate_measurements(*robot, in);
  EXPECT_EQ(run.json["mode"], "instrument");
  // Exact rows (no noise), written to the CSV's precision: micrometres left of millimetres.
  EXPECT_LT(run.json["residuals"]["rms_after"].get<double>(), 1e-5);
  EXPECT_GT(run.json["residuals"]["rms_before"].get<double>(), 1e-4);
  EXPECT_EQ(run.json["outputs"]["calibrated_robot"], in.out);
  EXPECT_NE(run.text.find("ur5"), std::string::npos);
  ASSERT_TRUE(fs::exists(dir / "cal.yaml"));

  const auto calibrated = load_robot((dir / "cal.yaml").string());
  const report::ValidationSummary v = report::validate_measurements(
      *robot, *calibrated, {(dir / "held.csv").string(), "", "", "", (dir / "cal.yaml").string(), 0, false});
  EXPECT_EQ(v.all.rows, 30u);
  EXPECT_LT(v.all.calibrated.rms, 1e-5);
  EXPECT_GT(v.all.nominal.rms, 30 * v.all.calibrated.rms);
  ASSERT_TRUE(v.all.registration.has_value());  // a calibrated YAML stores the registration
  const auto j = report::validation_json(v);
  EXPECT_EQ(j["poses"], 30);
  EXPECT_EQ(j["units"]["length"], "m");
  EXPECT_TRUE(j.contains("improvement_rms_over_registration"));
  const std::string text = report::validation_text(v);
  for (const char* line : {"  nominal ", "  registration ", "  calibrated ", "calibration reduces the RMS error"}) {
    EXPECT_NE(text.find(line), std::string::npos) << text;
  }
  // The nominal arm "calibrated" against itself: no improvement, said the right way round.
  const report::ValidationSummary same =
      report::validate_measurements(*robot, *robot, {(dir / "held.csv").string(), "", "", "", "ur5", 0, false});
  EXPECT_NE(report::validation_text(same).find("(no registration row: ur5 stores none"), std::string::npos);
}

TEST(CalibrationRuns, SensorFramesWriteTheFrames) {
  const fs::path dir = temp_dir("sensor");
  const auto robot = load_robot("ur5");
  simulate(*robot, dir / "a.csv", dir / "truth.yaml", 40, 3);
  simulate(*robot, dir / "b.csv", dir / "truth.yaml", 40, 4);
  report::MeasurementCalibration in;
  in.files = {(dir / "a.csv").string(), (dir / "b.csv").string()};
  in.sensor = true;
  in.out = (dir / "cal.yaml").string();
  in.frames_out = (dir / "frames.yaml").string();
  const report::CalibrationRun run = report::calibrate_measurements(*robot, in);
  EXPECT_EQ(run.json["mode"], "sensor-frames");
  EXPECT_EQ(run.json["mounts"].size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "frames.yaml"));
  EXPECT_TRUE(fs::exists(dir / "cal.yaml"));
}

TEST(CalibrationRuns, SeveralPointsPerPose) {
  const fs::path dir = temp_dir("points");
  const auto robot = load_robot("ur5");
  const std::vector<Eigen::Vector3d> markers = {{0.05, 0, 0.02}, {0, 0.06, 0.03}, {-0.04, -0.03, 0.06}};
  simulate(*robot, dir / "train.csv", dir / "truth.yaml", 60, 5, markers);
  simulate(*robot, dir / "held.csv", dir / "truth.yaml", 30, 6, markers);
  ASSERT_EQ(test_support::text_of(dir / "train.csv").find("q1,q2,q3,q4,q5,q6,x1,y1,z1,x2,y2,z2,x3,y3,z3\n"), 0u);
  const fs::path format = dir / "format.yaml";
  { std::ofstream(format) << "positions: [[x1, y1, z1], [x2, y2, z2], [x3, y3, z3]]\n"; }
  EXPECT_TRUE(report::gives_point_series(format.string(), robot->model()));
  EXPECT_FALSE(report::gives_point_series("", robot->model()));
  report::MeasurementCalibration in;
  in.files = {(dir / "train.csv").string()};
  in.format = format.string();
  in.out = (dir / "cal.yaml").string();
  in.points_out = (dir / "points.yaml").string();
  const report::CalibrationRun run = report::calibrate_measurements(*robot, in);
  ASSERT_EQ(run.json["points"].size(), 3u);
  EXPECT_EQ(run.json["points"][0]["name"], "x1,y1,z1");
  EXPECT_LT(run.json["residuals"]["rms_after"].get<double>(), 1e-8);
  ASSERT_TRUE(fs::exists(dir / "points.yaml"));

  const auto calibrated = load_robot((dir / "cal.yaml").string());
  report::MeasurementValidation v{
      (dir / "held.csv").string(), format.string(), "", (dir / "points.yaml").string(), (dir / "cal.yaml").string(), 0, false};
  const report::ValidationSummary s = report::validate_measurements(*robot, *calibrated, v);
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_LT(s.all.calibrated.rms, 1e-6);
  const auto j = report::validation_json(s);
  EXPECT_EQ(j["measurements"], 90);
  EXPECT_EQ(j["points"][2]["poses"], 30);
  const std::string text = report::validation_text(s);
  for (const char* line : {"point 1 calibrated", "point 3 nominal", "all calibrated", "of every point together"}) {
    EXPECT_NE(text.find(line), std::string::npos) << text;
  }
  v.tool_points.clear();
  EXPECT_THROW(report::validate_measurements(*robot, *calibrated, v), std::invalid_argument);
}

TEST(CalibrationRuns, FixedPoints) {
  const fs::path dir = temp_dir("fixed");
  const auto robot = load_robot("ur5");
  const std::vector<NamedPoint> points = {{"a", {0.4, 0.1, 0.3}}, {"b", {0.3, -0.2, 0.4}}};
  const auto planned = plan_point_poses(robot->model(), points, 20, 1);
  PointContacts contacts;
  for (std::size_t p = 0; p < planned.size(); ++p) {
    contacts.names.push_back(points[p].name);
    for (const auto& q : planned[p])
      contacts.q.push_back(q), contacts.point.push_back(static_cast<int>(p)), contacts.line.push_back(0);
  }
  write_point_contacts((dir / "contacts.csv").string(), robot->model(), contacts);
  const double d = (points[0].position - points[1].position).norm();
  report::FixedPointCalibration in{
      (dir / "contacts.csv").string(), {{"a", "b", d}}, {}, (dir / "cal.yaml").string(), "", "--distance "};
  const report::CalibrationRun run = report::calibrate_fixed_points(*robot, in);
  EXPECT_EQ(run.json["mode"], "fixed-points");
  EXPECT_EQ(run.json["fixed_points"]["known_distances"], 1);
  EXPECT_TRUE(fs::exists(dir / "cal.yaml"));
  const report::FixedPointValidation v =
      report::validate_fixed_points(*robot, *robot, (dir / "contacts.csv").string(), {{"a", "b", d}});
  EXPECT_EQ(report::fixed_point_validation_json(v)["contacts"], 40);
  EXPECT_NE(report::fixed_point_validation_text(v).find("all rows: spread RMS"), std::string::npos);
  // A distance between points the file does not have: refused, nothing written.
  in.distances = {{"a", "c", d}};
  in.out = (dir / "other.yaml").string();
  EXPECT_THROW(report::calibrate_fixed_points(*robot, in), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "other.yaml"));
}

TEST(CalibrationRuns, RefusalsBeforeAnythingIsWritten) {
  const fs::path dir = temp_dir("refused");
  const auto robot = load_robot("ur5");
  simulate(*robot, dir / "train.csv", dir / "truth.yaml", 30, 7);
  report::MeasurementCalibration in;
  in.files = {(dir / "train.csv").string(), (dir / "train.csv").string()};
  in.out = (dir / "cal.yaml").string();
  in.name = "--measurements";
  try {
    report::calibrate_measurements(*robot, in);
    ADD_FAILURE() << "the same file twice was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--measurements '"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("are the same file"), std::string::npos) << e.what();
  }
  in.files = {(dir / "train.csv").string()};
  in.options.fixed = {"no_such_parameter"};
  try {
    report::calibrate_measurements(*robot, in);
    ADD_FAILURE() << "an unknown fixed parameter was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("fix: ", 0), 0u) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "cal.yaml"));
}

}  // namespace
