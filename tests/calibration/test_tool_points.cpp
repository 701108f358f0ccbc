// Several points per pose: three markers on a UR5's tool link (some hidden in
// some rows), measured in the world frame or in a tracker's own frame. The arm
// and the markers' offsets come back to the noise floor on held-out poses, at
// least as well as from one marker; estimated weights find each marker's own
// noise; the reader takes hidden markers as empty cells; the tool-points file
// reads back what it wrote.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/tool_point_file.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/io/tracker_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "process.hpp"

namespace {

using namespace kinegen;

constexpr double kNoise = 1e-4;  // 0.1 mm per coordinate

struct Campaign {
  std::unique_ptr<Robot> robot;
  Eigen::VectorXd truth;
  std::vector<Eigen::Vector3d> markers;  // in the true frame n
  std::vector<Eigen::VectorXd> held;     // held-out configurations
};

Campaign campaign(std::mt19937_64& rng) {
  Campaign c;
  c.robot = load_robot("ur5");
  const ChainModel& model = c.robot->model();
  c.truth = draw_errors(model, 1e-3 * model.reach(), 0.003, rng);
  const Eigen::Vector3d t = model.tool.translation();
  c.markers = {t + Eigen::Vector3d(0.05, 0, 0.02), t + Eigen::Vector3d(0, 0.06, 0.03), t + Eigen::Vector3d(-0.04, -0.03, 0.06)};
  for (int k = 0; k < 100; ++k) c.held.push_back(random_configuration(model, rng));
  return c;
}

std::vector<Eigen::VectorXd> configurations(const ChainModel& model, int count, std::mt19937_64& rng) {
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < count; ++k) qs.push_back(random_configuration(model, rng));
  return qs;
}

// Held-out RMS of marker p: the true marker against the calibrated arm's prediction.
double held_out_rms(const Campaign& c, const Eigen::VectorXd& arm, const Eigen::Vector3d& offset, std::size_t p) {
  std::mt19937_64 rng(1);
  const auto truth = simulate_tool_points(*c.robot, c.truth, c.markers, c.held, 0, 0, rng);
  Measurements m = truth[p];
  return position_errors(*c.robot, point_errors(c.robot->model(), arm, offset), m).rms;
}

TEST(ToolPoints, ThreeHiddenMarkersRecoverTheArmAndTheirOffsetsToTheNoiseFloor) {
  std::mt19937_64 rng(5);
  const Campaign c = campaign(rng);
  const auto fit = simulate_tool_points(*c.robot, c.truth, c.markers, configurations(c.robot->model(), 60, rng), kNoise, 0.25, rng);
  for (const Measurements& m : fit) EXPECT_LT(m.size(), 60u);  // every marker hidden in some rows
  const ToolPointsCalibration r = calibrate_tool_points(*c.robot, {fit}, false, {});
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.arm.errors.segment<6>(6 * c.robot->model().dof()).norm(), 0);  // the offsets take E_n's place
  for (std::size_t p = 0; p < 3; ++p) {
    const double held = held_out_rms(c, r.arm.errors, r.points[p].offset, p);
    EXPECT_LT(held, 1.5 * kNoise) << "marker " << p;  // the noise floor: 0.1 mm per coordinate, 0.17 mm in 3D
    EXPECT_GT(r.points[p].rms_before, 10 * r.points[p].rms_after) << "marker " << p;
    EXPECT_NEAR(r.points[p].rms_after, kNoise * std::sqrt(3.0), 0.3 * kNoise) << "marker " << p;
    EXPECT_GT(r.points[p].stddev.minCoeff(), 0);
    // The markers' distances are rigid: they come back whatever frame n absorbed.
    const std::size_t q = (p + 1) % 3;
    EXPECT_NEAR((r.points[p].offset - r.points[q].offset).norm(), (c.markers[p] - c.markers[q]).norm(), 3 * kNoise);
  }
}

TEST(ToolPoints, ThreeMarkersAreAtLeastAsGoodAsOne) {
  std::mt19937_64 rng(6);
  const Campaign c = campaign(rng);
  const auto fit = simulate_tool_points(*c.robot, c.truth, c.markers, configurations(c.robot->model(), 40, rng), kNoise, 0.2, rng);
  const ToolPointsCalibration three = calibrate_tool_points(*c.robot, {fit}, false, {});
  const ToolPointsCalibration one = calibrate_tool_points(*c.robot, {{fit[0]}}, false, {});
  // The standard one-point calibration of marker 0 (its E_n translation takes the marker's offset).
  const CalibrationResult standard = calibrate(*c.robot, fit[0], {});
  std::mt19937_64 none(1);
  const Measurements held = simulate_tool_points(*c.robot, c.truth, c.markers, c.held, 0, 0, none)[0];
  const double with_three = held_out_rms(c, three.arm.errors, three.points[0].offset, 0);
  const double with_one = held_out_rms(c, one.arm.errors, one.points[0].offset, 0);
  const double with_standard = position_errors(*c.robot, standard.errors, held).rms;
  // One marker off the tool point: its own analysis (rank on its rows) keeps what the standard
  // calibration, whose analysis is made for the robot file's tool point, leaves out.
  EXPECT_LE(with_one, with_standard);
  EXPECT_LE(with_three, with_one);
  std::printf("marker 0 held-out RMS: three markers %.4g mm, one %.4g mm, standard calibrate %.4g mm\n", 1e3 * with_three,
              1e3 * with_one, 1e3 * with_standard);
}

TEST(ToolPoints, SensorFrameVariantFindsBothTrackerPlacementsAndTheMarkers) {
  std::mt19937_64 rng(7);
  const Campaign c = campaign(rng);
  // Two series: the tracker turned and metres away, then moved.
  std::vector<Eigen::Isometry3d> world_from_sensor(2, Eigen::Isometry3d::Identity());
  world_from_sensor[0].linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.3, -0.4, 1).normalized()).toRotationMatrix();
  world_from_sensor[0].translation() = Eigen::Vector3d(3, -2, 0.6);
  world_from_sensor[1].linear() = Eigen::AngleAxisd(-1.2, Eigen::Vector3d(1, 0.2, 0.1).normalized()).toRotationMatrix();
  world_from_sensor[1].translation() = Eigen::Vector3d(-1, 4, -0.3);
  PointSeries fit;
  for (const Eigen::Isometry3d& S : world_from_sensor) {
    fit.push_back(simulate_tool_points(*c.robot, c.truth, c.markers, configurations(c.robot->model(), 40, rng), kNoise, 0.25, rng));
    for (Measurements& m : fit.back()) m = to_world(m, S.inverse());
  }
  const ToolPointsCalibration r = calibrate_tool_points(*c.robot, fit, true, {});
  ASSERT_EQ(r.frames.size(), 2u);
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_NEAR(r.points[p].rms_after, kNoise * std::sqrt(3.0), 0.3 * kNoise) << "marker " << p;
    const std::size_t q = (p + 1) % 3;
    EXPECT_NEAR((r.points[p].offset - r.points[q].offset).norm(), (c.markers[p] - c.markers[q]).norm(), 3 * kNoise);
  }
  // Held out in each tracker placement, through its identified frame (E_0 went into the frames: they
  // differ from the true ones by the same rigid motion, which the base error would have been).
  std::mt19937_64 none(2);
  const auto held = simulate_tool_points(*c.robot, c.truth, c.markers, c.held, 0, 0, none);
  const Eigen::Isometry3d relative = world_from_sensor[1].inverse() * world_from_sensor[0];  // sensor 1 from sensor 0
  const Eigen::Isometry3d identified = r.frames[1].world_from_sensor.inverse() * r.frames[0].world_from_sensor;
  EXPECT_LT((relative.translation() - identified.translation()).norm(), 5 * kNoise);
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t p = 0; p < 3; ++p) {
      const Measurements world = to_world(to_world(held[p], world_from_sensor[s].inverse()), r.frames[s].world_from_sensor);
      const double rms = position_errors(*c.robot, point_errors(c.robot->model(), r.arm.errors, r.points[p].offset), world).rms;
      EXPECT_LT(rms, 1.5 * kNoise) << "series " << s << " marker " << p;
    }
  }
}

TEST(ToolPoints, EstimatedWeightsFindEachMarkersOwnNoise) {
  std::mt19937_64 rng(8);
  const Campaign c = campaign(rng);
  const auto qs = configurations(c.robot->model(), 60, rng);
  std::vector<Measurements> fit;
  const double noise[] = {0.5 * kNoise, 0.5 * kNoise, 5 * kNoise};  // the third marker seen badly
  for (std::size_t p = 0; p < 3; ++p)
    fit.push_back(simulate_tool_points(*c.robot, c.truth, {c.markers[p]}, qs, noise[p], 0, rng)[0]);
  CalibrationOptions estimated;
  estimated.pose_weights = PoseWeights::Estimated;
  const ToolPointsCalibration plain = calibrate_tool_points(*c.robot, {fit}, false, {});
  const ToolPointsCalibration weighted = calibrate_tool_points(*c.robot, {fit}, false, estimated);
  double plain_held = 0, weighted_held = 0;
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_NEAR(weighted.points[p].estimated_sigma, noise[p], 0.25 * noise[p]) << "marker " << p;
    EXPECT_EQ(plain.points[p].estimated_sigma, 0);
    plain_held += held_out_rms(c, plain.arm.errors, plain.points[p].offset, p);
    weighted_held += held_out_rms(c, weighted.arm.errors, weighted.points[p].offset, p);
  }
  EXPECT_LT(weighted_held, plain_held);
}

TEST(ToolPoints, ReaderTakesHiddenMarkersAsEmptyCellsAndRefusesAPartialOne) {
  const auto robot = load_robot("ur5");
  const auto dir = test_support::temp_dir("reader");
  std::ofstream(dir / "format.yaml") << "positions: [[ax, ay, az], [bx, by, bz]]\nposition_unit: mm\n";
  std::ofstream(dir / "rows.csv") << "q1,q2,q3,q4,q5,q6,ax,ay,az,bx,by,bz,t\n"
                                     "0,0.1,0.2,0.3,0.4,0.5,100,200,300,,,,1\n"
                                     "0.1,0.1,0.2,0.3,0.4,0.5,,,,110,210,310,2\n"
                                     "0.2,0.1,0.2,0.3,0.4,0.5,120,220,320,130,230,330,3\n"
                                     "0.3,0.1,0.2,0.3,0.4,0.5,,,,,,,4\n";
  const TrackerFormat f = read_tracker_format((dir / "format.yaml").string(), robot->model());
  ASSERT_EQ(f.positions.size(), 2u);
  std::vector<std::string> notes;
  const auto points = read_tracker_points((dir / "rows.csv").string(), robot->model(), f, &notes);
  ASSERT_EQ(points.size(), 2u);
  ASSERT_EQ(points[0].size(), 2u);
  ASSERT_EQ(points[1].size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].q[1][0], 0.2);
  EXPECT_NEAR(points[1].position[0].x(), 0.11, 1e-15);  // mm to the robot's metres
  ASSERT_EQ(notes.size(), 2u);                          // the ignored column t, and the row that sees no point
  EXPECT_NE(notes[1].find("1 rows see no point"), std::string::npos) << notes[1];
  std::ofstream(dir / "partial.csv") << "q1,q2,q3,q4,q5,q6,ax,ay,az,bx,by,bz\n0,0.1,0.2,0.3,0.4,0.5,100,,300,1,2,3\n";
  try {
    read_tracker_points((dir / "partial.csv").string(), robot->model(), f, nullptr);
    FAIL() << "a point with one empty cell was read";
  } catch (const MeasurementFileError& e) {
    EXPECT_NE(std::string(e.what()).find("partial.csv:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ay: empty, and the point's other cells are not"), std::string::npos) << e.what();
  }
}

// The tool-points file (calibrate --tool-points-out): what write_tool_points writes read_tool_points reads back to
// the digit; a file in another length unit is refused, naming the file, line and key, and nothing is half-written.
TEST(ToolPoints, FileRoundTripsAndRefusesAnotherUnit) {
  const auto robot = load_robot("ur5");
  const auto dir = test_support::temp_dir("file");
  ToolPointsCalibration c;
  c.points.resize(2);
  c.points[0].offset = Eigen::Vector3d(0.05, -1.0 / 3, 0.12);
  c.points[1].offset = Eigen::Vector3d(0, 0.06, 0.13);
  c.points[1].rows = 7;
  const std::vector<std::array<std::string, 3>> columns = {{"ax", "ay", "az"}, {"bx", "by", "bz"}};
  const std::string file = (dir / "points.yaml").string();
  write_tool_points(file, robot->model(), columns, c);
  const std::vector<Eigen::Vector3d> read = read_tool_points(file, robot->model());
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0], c.points[0].offset);
  EXPECT_EQ(read[1], c.points[1].offset);
  // The registration baseline's points, when fitted (none in a file without them).
  EXPECT_TRUE(read_registration_tool_points(file, robot->model()).empty());
  c.registration_points = {Eigen::Vector3d(0.04, -0.2, 0.11), Eigen::Vector3d(0.01, 0.05, 1.0 / 7)};
  write_tool_points(file, robot->model(), columns, c);
  EXPECT_EQ(read_registration_tool_points(file, robot->model()), c.registration_points);
  EXPECT_EQ(read_tool_points(file, robot->model())[1], c.points[1].offset);
  c.registration_points.clear();
  EXPECT_THROW(write_tool_points((dir / "short.yaml").string(), robot->model(), {columns[0]}, c), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "short.yaml"));
  std::string text = tool_points_text(robot->model(), columns, c);
  text.replace(text.find("length: m"), 9, "length: mm");
  std::ofstream(dir / "mm.yaml") << text;
  try {
    read_tool_points((dir / "mm.yaml").string(), robot->model());
    FAIL() << "a tool-points file in mm was read for a robot in m";
  } catch (const MeasurementFileError& e) {
    EXPECT_NE(std::string(e.what()).find("mm.yaml:4:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("units.length: expected m, the robot's unit"), std::string::npos) << e.what();
  }
}

}  // namespace
