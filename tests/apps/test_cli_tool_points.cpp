// Several points per pose from the command line: three markers on a UR5's
// tool link in a motion-capture export (millimetres, some markers hidden as
// empty cells), calibrated in the world frame and in the tracker's own frame,
// then validated point by point on held-out rows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/registry/registry.hpp"
#include "calibration_schema.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kinegen;
using test_support::kinegen;

constexpr double kNoise = 1e-4;  // metres per coordinate

// Rows of three markers (hidden ones empty) through world_from_sensor, in mm, a column the format ignores.
void write_rows(const fs::path& file, const Robot& robot, const Eigen::VectorXd& truth, const std::vector<Eigen::Vector3d>& markers,
                int poses, double hidden, const Eigen::Isometry3d& world_from_sensor, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < poses; ++k) qs.push_back(random_configuration(robot.model(), rng));
  const Eigen::Isometry3d sensor_from_world = world_from_sensor.inverse();
  std::ofstream o(file);
  o << "frame,j1,j2,j3,j4,j5,j6,m1x,m1y,m1z,m2x,m2y,m2z,m3x,m3y,m3z\n";
  for (std::size_t k = 0; k < qs.size(); ++k) {
    o << k;
    for (int i = 0; i < 6; ++i) o << "," << number_text(qs[k][i]);
    for (std::size_t p = 0; p < markers.size(); ++p) {
      const auto row = simulate_tool_points(robot, truth, {markers[p]}, {qs[k]}, kNoise, 0, rng)[0];
      const bool seen = std::uniform_real_distribution<double>(0, 1)(rng) >= hidden || p == 0;
      const Eigen::Vector3d x = 1e3 * (sensor_from_world * row.position[0]);
      if (seen) {
        o << "," << number_text(x.x()) << "," << number_text(x.y()) << "," << number_text(x.z());
      } else {
        o << ",,,";
      }
    }
    o << "\n";
  }
}

// Three markers on the UR5's tool link, in its frame (m).
std::vector<Eigen::Vector3d> markers_on(const ChainModel& model) {
  const Eigen::Vector3d t = model.tool.translation();
  return {t + Eigen::Vector3d(0.05, 0, 0.02), t + Eigen::Vector3d(0, 0.06, 0.03), t + Eigen::Vector3d(-0.04, -0.03, 0.06)};
}

class CliToolPoints : public ::testing::TestWithParam<bool> {};  // true: in the tracker's frame

TEST_P(CliToolPoints, CalibratesThreeMarkersAndValidatesEachPoint) {
  const bool sensor = GetParam();
  const fs::path dir = test_support::temp_dir(sensor ? "sensor" : "world");
  const auto robot = load_robot("ur5");
  std::mt19937_64 rng(11);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 1e-3 * robot->model().reach(), 0.003, rng);
  const std::vector<Eigen::Vector3d> markers = markers_on(robot->model());
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  if (sensor) {
    S.linear() = Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.2, 0.5, 1).normalized()).toRotationMatrix();
    S.translation() = Eigen::Vector3d(2.5, 1.0, -0.4);
  }
  write_rows(dir / "fit.csv", *robot, truth, markers, 60, 0.25, S, 1);
  write_rows(dir / "held.csv", *robot, truth, markers, 80, 0.25, S, 2);
  std::ofstream(dir / "format.yaml")
      << "joints: [j1, j2, j3, j4, j5, j6]\npositions: [[m1x, m1y, m1z], [m2x, m2y, m2z], [m3x, m3y, m3z]]\n"
         "position_unit: mm\n";
  const std::string frame = sensor ? " --frame sensor --frames-out " + (dir / "frames.yaml").string() : "";
  const auto fit = kinegen("calibrate ur5 --measurements " + (dir / "fit.csv").string() + " --format " +
                               (dir / "format.yaml").string() + frame + " --out " + (dir / "cal.yaml").string() +
                               " --tool-points-out " + (dir / "points.yaml").string() + " --json",
                           false);
  ASSERT_EQ(fit.code, 0) << fit.out;
  const auto j = nlohmann::json::parse(fit.out);  // the one calibration schema (CalibrationSchema.* validates it)
  EXPECT_EQ(j["mode"], sensor ? "sensor-frames" : "instrument");
  EXPECT_EQ(j["measurement"], "position");
  EXPECT_EQ(j["units"]["length"], "m");
  ASSERT_EQ(j["points"].size(), 3u);
  for (const auto& p : j["points"]) {
    EXPECT_EQ(p["parent"], "last link");
    EXPECT_NEAR(p["rms_after"].get<double>(), kNoise * std::sqrt(3.0), 0.4 * kNoise);
    EXPECT_GT(p["rms_before"].get<double>(), 3 * p["rms_after"].get<double>()) << p;
  }
  EXPECT_EQ(j["points"][0]["name"], "m1x,m1y,m1z");
  EXPECT_EQ(j["points"][0]["rows"], 60);
  // Each point on the last link, in its frame and in m (the CSV is in mm): the marker, moved by the true E_n the
  // offsets take up (about 1 mm and 3 mrad here; a world position would be off by the arm's reach).
  for (int p = 0; p < 3; ++p) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(j["points"][p]["position"][c].get<double>(), markers[p][c], 5e-3) << p << " " << c;
  }
  ASSERT_EQ(j["mounts"].size(), sensor ? 1u : 0u);
  if (sensor) {
    EXPECT_EQ(j["mounts"][0]["kind"], "sensor-frame");
    EXPECT_EQ(j["mounts"][0]["name"], (dir / "fit.csv").string());
    EXPECT_EQ(j["outputs"]["sensor_frames"], (dir / "frames.yaml").string());
  }
  EXPECT_EQ(j["outputs"]["tool_points"], (dir / "points.yaml").string());
  EXPECT_EQ(j["outputs"]["calibrated_robot"], (dir / "cal.yaml").string());
  EXPECT_TRUE(j["poorly_observable"].is_array());
  EXPECT_EQ(j["measurements"],
            j["points"][0]["rows"].get<int>() + j["points"][1]["rows"].get<int>() + j["points"][2]["rows"].get<int>());
  EXPECT_LT(j["points"][1]["rows"].get<int>(), 60);  // hidden in some rows
  EXPECT_TRUE(fs::exists(dir / "cal.yaml"));
  EXPECT_EQ(fs::exists(dir / "frames.yaml"), sensor);
  const std::string frames = sensor ? " --frames " + (dir / "frames.yaml").string() + " --series 0" : "";
  const auto v = kinegen("validate ur5 --calibration " + (dir / "cal.yaml").string() + " --measurements " +
                             (dir / "held.csv").string() + " --format " + (dir / "format.yaml").string() + " --tool-points " +
                             (dir / "points.yaml").string() + frames + " --json",
                         false);
  ASSERT_EQ(v.code, 0) << v.out;
  const auto s = nlohmann::json::parse(v.out);
  EXPECT_EQ(s["units"]["length"], "m");
  ASSERT_EQ(s["points"].size(), 3u);
  for (const auto& p : s["points"]) {
    EXPECT_LT(p["calibrated"]["rms"].get<double>(), 2.0 * kNoise * std::sqrt(3.0)) << p;
    EXPECT_GT(p["nominal"]["rms"].get<double>(), 3 * p["calibrated"]["rms"].get<double>()) << p;
  }
  EXPECT_EQ(s["measurements"],
            s["points"][0]["poses"].get<int>() + s["points"][1]["poses"].get<int>() + s["points"][2]["poses"].get<int>());
  EXPECT_LT(s["calibrated"]["rms"].get<double>(), 2.0 * kNoise * std::sqrt(3.0));
  // The text names each point and all of them together.
  const auto text =
      kinegen("validate ur5 --calibration " + (dir / "cal.yaml").string() + " --measurements " + (dir / "held.csv").string() +
              " --format " + (dir / "format.yaml").string() + " --tool-points " + (dir / "points.yaml").string() + frames);
  ASSERT_EQ(text.code, 0) << text.out;
  for (const char* line : {"point 1 calibrated", "point 3 nominal", "all calibrated", "calibration reduces"}) {
    EXPECT_NE(text.out.find(line), std::string::npos) << text.out;
  }
  // Without the points' file the validation cannot score them: refused.
  const auto missing = kinegen("validate ur5 --calibration " + (dir / "cal.yaml").string() + " --measurements " +
                               (dir / "held.csv").string() + " --format " + (dir / "format.yaml").string());
  EXPECT_EQ(missing.code, 2) << missing.out;
  EXPECT_NE(missing.out.find("give --tool-points"), std::string::npos) << missing.out;
}

// The registration baseline of several points (E_0 in the world frame, or the frames, and every point's offset,
// fitted alone on the training rows at the registration level) is stored in the calibrated file, the tool-points
// file (each point's `registration`) and the frames file; validate scores it on any rows without fitting on them:
// on the training rows it is the registration level's own residual, point by point.
TEST_P(CliToolPoints, StoresTheRegistrationRowOfEachPoint) {
  const bool sensor = GetParam();
  const fs::path dir = test_support::temp_dir(sensor ? "reg_sensor" : "reg_world");
  const auto robot = load_robot("ur5");
  std::mt19937_64 rng(13);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 1e-3 * robot->model().reach(), 0.003, rng);
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  if (sensor) S.translation() = Eigen::Vector3d(1.5, -0.5, 0.3);
  write_rows(dir / "fit.csv", *robot, truth, markers_on(robot->model()), 50, 0.2, S, 3);
  write_rows(dir / "held.csv", *robot, truth, markers_on(robot->model()), 40, 0.2, S, 4);
  std::ofstream(dir / "format.yaml")
      << "joints: [j1, j2, j3, j4, j5, j6]\npositions: [[m1x, m1y, m1z], [m2x, m2y, m2z], [m3x, m3y, m3z]]\n"
         "position_unit: mm\n";
  const std::string rows = " --format " + (dir / "format.yaml").string() + (sensor ? " --frame sensor" : "");
  const std::string files = " --out " + (dir / "cal.yaml").string() + " --tool-points-out " + (dir / "points.yaml").string() +
                            (sensor ? " --frames-out " + (dir / "frames.yaml").string() : "");
  ASSERT_EQ(kinegen("calibrate ur5 --measurements " + (dir / "fit.csv").string() + rows + files, false).code, 0);
  const auto level =
      kinegen("calibrate ur5 --measurements " + (dir / "fit.csv").string() + rows + " --parameters registration --json", false);
  ASSERT_EQ(level.code, 0) << level.out;
  const auto l = nlohmann::json::parse(level.out);
  const std::string points = " --tool-points " + (dir / "points.yaml").string();
  auto validate = [&](const std::string& held, const std::string& more) {
    const auto v = kinegen("validate ur5 --calibration " + (dir / "cal.yaml").string() + " --measurements " +
                               (dir / held).string() + " --format " + (dir / "format.yaml").string() + more + " --json",
                           false);
    EXPECT_EQ(v.code, 0) << v.out;
    return nlohmann::json::parse(v.out);
  };
  // On the training rows (in a sensor's frame through the registration's own frame of that series).
  const auto on_fit = validate("fit.csv", points + (sensor ? " --frames " + (dir / "frames.yaml").string() + " --series 0" : ""));
  ASSERT_TRUE(on_fit.contains("registration")) << on_fit;
  const double all = l["residuals"]["rms_after"].get<double>();
  EXPECT_NEAR(on_fit["registration"]["rms"].get<double>(), all, 1e-6 * all);
  for (int p = 0; p < 3; ++p) {
    const double point = l["points"][p]["rms_after"].get<double>();
    EXPECT_NEAR(on_fit["points"][p]["registration"]["rms"].get<double>(), point, 1e-6 * point) << p;
  }
  // On held-out rows (a new set-up in a sensor's frame): the training registration, which the calibration beats.
  const auto on_held = validate("held.csv", points + (sensor ? " --frame sensor" : ""));
  ASSERT_TRUE(on_held.contains("registration")) << on_held;
  EXPECT_LT(5 * on_held["calibrated"]["rms"].get<double>(), on_held["registration"]["rms"].get<double>()) << on_held;
  EXPECT_GT(on_held["improvement_rms_over_registration"].get<double>(), 5.0);
  for (const auto& p : on_held["points"]) EXPECT_TRUE(p.contains("registration")) << p;
  // A tool-points file without the registration's points (written before) gives no row, and the text says why.
  std::string old = test_support::text_of(dir / "points.yaml");
  for (std::size_t at; (at = old.find(",\n     registration: [")) != std::string::npos;)
    old.erase(at, old.find(']', at) + 1 - at);
  std::ofstream(dir / "old_points.yaml") << old;
  EXPECT_FALSE(validate("held.csv", " --tool-points " + (dir / "old_points.yaml").string() + (sensor ? " --frame sensor" : ""))
                   .contains("registration"));
  const auto text =
      kinegen("validate ur5 --calibration " + (dir / "cal.yaml").string() + " --measurements " + (dir / "held.csv").string() +
              " --format " + (dir / "format.yaml").string() + points + (sensor ? " --frame sensor" : ""));
  for (const char* line : {"point 1 registration", "point 3 registration", "all registration"})
    EXPECT_NE(text.out.find(line), std::string::npos) << text.out;
}

// --cross-validate sessions with three markers: each file held out in turn, each point scored and all together;
// --parameters chooses the arm's parameters as for one point per pose.
TEST_P(CliToolPoints, CrossValidatesBySessionScoringEachPoint) {
  const bool sensor = GetParam();
  const fs::path dir = test_support::temp_dir(sensor ? "xval_sensor" : "xval_world");
  const auto robot = load_robot("ur5");
  std::mt19937_64 rng(12);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 1e-3 * robot->model().reach(), 0.003, rng);
  const std::vector<Eigen::Vector3d> markers = markers_on(robot->model());
  std::string files;
  for (int s = 0; s < 3; ++s) {
    Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
    if (sensor)
      S.translation() = Eigen::Vector3d(1.0 + s, -0.5 * s, 0.2),
      S.linear() = Eigen::AngleAxisd(0.7 * s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const fs::path file = dir / ("s" + std::to_string(s) + ".csv");
    write_rows(file, *robot, truth, markers, 40, 0.2, S, 20 + s);
    files += " --measurements " + file.string();
  }
  std::ofstream(dir / "format.yaml")
      << "joints: [j1, j2, j3, j4, j5, j6]\npositions: [[m1x, m1y, m1z], [m2x, m2y, m2z], [m3x, m3y, m3z]]\n"
         "position_unit: mm\n";
  const std::string args = "calibrate ur5" + files + " --format " + (dir / "format.yaml").string() +
                           (sensor ? " --frame sensor" : "") + " --cross-validate sessions --parameters joint-offsets --json";
  const auto r = kinegen(args, false);
  ASSERT_EQ(r.code, 0) << r.out;
  test_support::expect_calibration_schema(r.out, "calibrate --format (positions) --cross-validate sessions");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parameter_level"]["level"], "joint-offsets");
  const auto& cv = j["cross_validation"];
  EXPECT_EQ(cv["points"], nlohmann::json::array({"m1x,m1y,m1z", "m2x,m2y,m2z", "m3x,m3y,m3z"}));
  ASSERT_EQ(cv["sessions"].size(), 3u);
  ASSERT_EQ(cv["levels"].size(), 3u);
  for (const auto& level : cv["levels"]) {
    for (const auto& held : level["held_out"]) {
      ASSERT_TRUE(held["solved"].get<bool>()) << held;
      ASSERT_EQ(held["points"].size(), 3u);
      for (const auto& p : held["points"]) EXPECT_LE(p["rms"].get<double>(), 1.5 * held["max"].get<double>());
    }
  }
  EXPECT_EQ(cv["levels"][2]["level"], "geometric");
  EXPECT_TRUE(cv["levels"][2]["holds"].get<bool>());
  EXPECT_LT(cv["levels"][2]["mean_rms"].get<double>(), 3 * kNoise * std::sqrt(3.0));
  EXPECT_LT(3 * cv["levels"][2]["mean_rms"].get<double>(), cv["levels"][0]["mean_rms"].get<double>());
  EXPECT_EQ(cv["recommended"], "geometric");
  const auto text = kinegen("calibrate ur5" + files + " --format " + (dir / "format.yaml").string() +
                            (sensor ? " --frame sensor" : "") + " --cross-validate sessions");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("points' RMS"), std::string::npos) << text.out;
}

// The text says each point on the last link (its rows, residuals and, with estimated weights, its level), the
// arm's parameters and the files written, as every calibrate mode does (report::calibration_text).
TEST(CliToolPointsText, SaysEachPointAndItsLevel) {
  const fs::path dir = test_support::temp_dir("text");
  const std::string rows = (dir / "m.csv").string(), format = (dir / "format.yaml").string(),
                    points = (dir / "points.yaml").string();
  ASSERT_EQ(kinegen("simulate ur5 --noise 0.0001 --marker 0.05,0,0.12 --marker 0,0.06,0.13 --marker -0.04,-0.03,0.16 --poses 40 "
                    "--seed 5 --out " +
                    rows)
                .code,
            0);
  std::ofstream(format) << "positions: [[x1, y1, z1], [x2, y2, z2], [x3, y3, z3]]\n";
  const auto r = kinegen("calibrate ur5 --measurements " + rows + " --format " + format +
                         " --pose-weights estimated --tool-points-out " + points);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::vector<std::string> lines = {"ur5: 3 points per pose in 1 file(s) (world frame)",
                                          "  point x1,y1,z1 (40 rows): (",
                                          "  point x3,y3,z3 (40 rows)",
                                          "m on the last link, residual RMS ",
                                          ", weighted by its level ",
                                          "  eps_",
                                          "position residual RMS ",
                                          "(over every point; the nominal arm with the points' offsets fitted first",
                                          "tool points written to " + points};
  for (const std::string& line : lines) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  }
  EXPECT_TRUE(fs::exists(points));
}

INSTANTIATE_TEST_SUITE_P(Frames, CliToolPoints, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? std::string("Sensor") : std::string("World"); });

}  // namespace
