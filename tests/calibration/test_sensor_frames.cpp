// Calibration in the instrument's frame: arbitrary sensor poses (half turns,
// metres away), one frame per series, with and without orientation; then the
// UR10 of the IPA dataset (Series A, development data) from the tracker's own
// file, nothing registered by hand.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/io/tracker_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "ur10_series_a.hpp"
#include "real_data.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kinegen;
using kinegen::testing::sensor_pose;
using kinegen::testing::two_series;
using kinegen::testing::ur10_series_a;

struct Case {
  const char* robot;
  Measurement kind;
};

class SensorFrames : public ::testing::TestWithParam<Case> {};

TEST_P(SensorFrames, ConvergeFromAnyRelativePoseWithOneFramePerSeries) {
  const auto robot = load_robot(GetParam().robot);
  const ChainModel& model = robot->model();
  const double reach = model.reach();
  std::mt19937_64 rng(3);
  const Eigen::VectorXd truth = draw_errors(model, 1e-3 * reach, 0.003, rng);
  const auto poses = plan_poses(model, GetParam().kind, 60, ObservabilityIndex::O1, 5);
  SimulationOptions sim;
  sim.kind = GetParam().kind;
  const Measurements world = simulate_measurements(*robot, truth, poses, sim, rng);
  // Two series: the tracker turned by half a turn 5 reach-lengths away, then moved again.
  const std::vector<Eigen::Isometry3d> S = {sensor_pose(M_PI, {0.3, -0.2, 1}, {5 * reach, -2 * reach, 0.7 * reach}),
                                            sensor_pose(2.4, {-1, 0.5, 0.2}, {-3 * reach, 4 * reach, -1 * reach})};
  std::vector<Measurements> series(2);
  for (std::size_t k = 0; k < world.size(); ++k) {
    Measurements& m = series[k % 2];
    m.kind = world.kind;
    m.q.push_back(world.q[k]);
    m.position.push_back(S[k % 2].inverse() * world.position[k]);
    if (world.kind == Measurement::Pose) {
      m.rotation.push_back(so3::log(S[k % 2].linear().transpose() * so3::exp(world.rotation[k])));
    }
  }
  const SeriesCalibration c = calibrate_with_sensor_frames(*robot, series, {});
  EXPECT_TRUE(c.arm.converged());
  ASSERT_EQ(c.frames.size(), 2u);
  // As good as a calibration whose measurements were in the world frame all along
  // (noise-free; what is left is the error model's second order, about 1e-7 of the reach).
  const CalibrationResult in_world = calibrate(*robot, world, {});
  EXPECT_LE(c.arm.rms_after, 1.01 * in_world.rms_after + 1e-12 * reach) << c.arm.rms_after << " vs " << in_world.rms_after;
  EXPECT_LT(c.arm.rms_after, 1e-6 * reach);
  double worst = 0, worst_world = 0;
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    const Eigen::Vector3d truth_point = robot->fk_errors(q, truth).translation();
    const Eigen::Vector3d predicted = c.frames[1].world_from_sensor.inverse() * robot->fk_errors(q, c.arm.errors).translation();
    worst = std::max(worst, (S[1].inverse() * truth_point - predicted).norm());
    worst_world = std::max(worst_world, (truth_point - robot->fk_errors(q, in_world.errors).translation()).norm());
  }
  EXPECT_LE(worst, 1.5 * worst_world + 1e-9 * reach) << worst << " vs " << worst_world;
  EXPECT_LT(worst, 1e-5 * reach);
  for (int i = 0; i < kinegen::kErrorsPerFrame; ++i) EXPECT_EQ(c.arm.errors[i], 0.0) << "E_0 belongs to the frames";
}

INSTANTIATE_TEST_SUITE_P(Robots, SensorFrames,
                         ::testing::Values(Case{"ta40", Measurement::Position}, Case{"ta40", Measurement::Pose},
                                           Case{"ur5", Measurement::Position}, Case{"puma560", Measurement::Pose}),
                         [](const auto& info) {
                           return std::string(info.param.robot) +
                                  (info.param.kind == Measurement::Position ? "_position" : "_pose");
                         });

// The real UR10 (Series A): even rows fit, odd rows held out, in the tracker's frame.
TEST(SensorFramesRealData, Ur10SeriesAHeldOut) {
  const auto d = ur10_series_a("ipa_ur10_position.yaml");
  KINEGEN_REQUIRE_REAL_DATA(d, "../shared/data/realdata");
  ASSERT_EQ(d->all.size(), 11911u);
  const auto& robot = d->robot;
  const Measurements &fit = d->fit, &held = d->held;
  const SeriesCalibration c = calibrate_with_sensor_frames(*robot, {fit}, {});
  const ErrorStatistics nominal =
      position_errors(*robot, Eigen::VectorXd::Zero(c.arm.errors.size()),
                      to_world(held, register_series(*robot, Eigen::VectorXd::Zero(c.arm.errors.size()), fit)));
  const ErrorStatistics calibrated = position_errors(*robot, c.arm.errors, to_world(held, c.frames[0].world_from_sensor));
  std::printf(
      "UR10 Series A (tracker frame, even rows fit, odd rows held out): held-out RMS %.4f mm (rigid registration "
      "of the nominal model %.4f mm), fit RMS %.4f mm, %zu arm parameters\n",
      calibrated.rms, nominal.rms, c.arm.rms_after, c.arm.identifiability.kept.size());
  EXPECT_LT(calibrated.rms, 0.46);
  EXPECT_LT(calibrated.rms, 0.6 * nominal.rms);

  // The fit rows as two series, the second seen by a tracker deliberately moved
  // (a quarter turn about a tilted axis, 4 m away): the same arm, two frames.
  const Eigen::Isometry3d moved = sensor_pose(M_PI / 2, {0.2, 1, 0.4}, {4000, -1500, 300});
  const std::vector<Measurements> halves = two_series(fit, moved);
  const SeriesCalibration two = calibrate_with_sensor_frames(*robot, halves, {});
  const ErrorStatistics held_two = position_errors(*robot, two.arm.errors, to_world(held, two.frames[0].world_from_sensor));
  // The second frame is the first one composed with the deliberate move.
  const Eigen::Isometry3d recovered = two.frames[0].world_from_sensor.inverse() * two.frames[1].world_from_sensor;
  const double angle = Eigen::AngleAxisd(recovered.linear().transpose() * moved.inverse().linear()).angle();
  std::printf(
      "  as two series with a moved tracker: held-out RMS %.4f mm; relative frame off the deliberate move by "
      "%.3g mm and %.3g rad\n",
      held_two.rms, (recovered.translation() - moved.inverse().translation()).norm(), angle);
  EXPECT_LT(held_two.rms, 0.46);
  EXPECT_LT((recovered.translation() - moved.inverse().translation()).norm(), 0.5);
  EXPECT_LT(angle, 2e-4);
}

}  // namespace

namespace {

// A tracker export with unit quaternions (w, x, y, z) and a per-row position
// sigma: read back exactly, and the sigmas used as weights. Half the rows are
// 25 times noisier; weighting them by their sigma gives a better arm than
// treating every row alike (same data, same seeds).
TEST(TrackerSigmas, QuaternionsReadBackAndSigmasWeightTheFit) {
  const auto robot = load_robot("puma560");
  const ChainModel& model = robot->model();
  std::mt19937_64 rng(11);
  const Eigen::VectorXd truth = draw_errors(model, 5e-4 * model.reach(), 0.002, rng);
  const auto poses = plan_poses(model, Measurement::Pose, 120, ObservabilityIndex::O1, 2);
  SimulationOptions sim;
  sim.kind = Measurement::Pose;
  const Measurements exact = simulate_measurements(*robot, truth, poses, sim, rng);
  const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_tracker_sigmas";
  fs::create_directories(dir);
  std::ofstream(dir / "format.yaml") << "delimiter: \";\"\ndecimal: \",\"\nposition: [X, Y, Z]\nposition_unit: m\n"
                                        "orientation: {type: quaternion, columns: [QW, QX, QY, QZ]}\nsigma: {position: S}\n";
  std::normal_distribution<double> n(0, 1);
  std::ofstream csv(dir / "export.csv");
  csv << "q1;q2;q3;q4;q5;q6;X;Y;Z;QW;QX;QY;QZ;S;Note\n";
  Measurements noisy = exact;
  for (std::size_t k = 0; k < exact.size(); ++k) {
    const double sigma = k % 2 ? 2.5e-3 * model.reach() : 1e-4 * model.reach();
    noisy.position[k] += sigma * Eigen::Vector3d(n(rng), n(rng), n(rng));
    const Eigen::Quaterniond qr(so3::exp(exact.rotation[k]));
    auto text = [](double v) {
      std::string s = fmt::format("{:.17g}", v);
      std::replace(s.begin(), s.end(), '.', ',');
      return s;
    };
    for (int i = 0; i < model.dof(); ++i) csv << text(exact.q[k][i]) << ";";
    for (int i = 0; i < 3; ++i)
      csv << text(noisy.position[k][i] / (model.length_unit == LengthUnit::Millimetre ? 1e3 : 1)) << ";";
    csv << text(qr.w()) << ";" << text(qr.x()) << ";" << text(qr.y()) << ";" << text(qr.z()) << ";"
        << text(sigma / (model.length_unit == LengthUnit::Millimetre ? 1e3 : 1)) << ";pose " << k << "\n";
  }
  csv.close();
  std::vector<std::string> notes;
  const TrackerFormat format = read_tracker_format((dir / "format.yaml").string(), model);
  const Measurements read = read_tracker_measurements((dir / "export.csv").string(), model, format, &notes);
  ASSERT_EQ(read.size(), exact.size());
  ASSERT_EQ(read.position_sigma.size(), exact.size());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("Note"), std::string::npos);
  for (std::size_t k = 0; k < read.size(); ++k) {
    EXPECT_LE((so3::exp(read.rotation[k]) - so3::exp(exact.rotation[k])).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((read.position[k] - noisy.position[k]).norm(), 1e-9 * model.reach());
  }
  Measurements unweighted = read;
  unweighted.position_sigma.clear();
  const CalibrationResult weighted_fit = calibrate(*robot, read, {});
  const CalibrationResult plain_fit = calibrate(*robot, unweighted, {});
  const auto held = plan_poses(model, Measurement::Position, 80, ObservabilityIndex::O1, 7);
  auto error = [&](const Eigen::VectorXd& eps) {
    double sum = 0;
    for (const auto& q : held)
      sum += (robot->fk_errors(q, eps).translation() - robot->fk_errors(q, truth).translation()).squaredNorm();
    return std::sqrt(sum / held.size());
  };
  std::printf("per-row sigmas as weights: held-out error %.4g (weighted) vs %.4g (unweighted), reach %.3g\n",
              error(weighted_fit.errors), error(plain_fit.errors), model.reach());
  EXPECT_LT(error(weighted_fit.errors), 0.7 * error(plain_fit.errors));
}

}  // namespace

namespace {

// The real UR10 (Series A) with the T-Mac's orientation (6-D), even rows fit and
// odd rows held out; then the fit rows as two interleaved series, the second
// through a tracker deliberately moved, orientations moved with it.
TEST(SensorFramesRealData, Ur10SeriesAPosesHeldOut) {
  const auto d = ur10_series_a("ipa_ur10_pose.yaml");
  KINEGEN_REQUIRE_REAL_DATA(d, "../shared/data/realdata");
  const auto& robot = d->robot;
  const Measurements& all = d->all;
  ASSERT_EQ(all.kind, Measurement::Pose);
  const Eigen::Isometry3d moved = sensor_pose(M_PI / 2, {0.2, 1, 0.4}, {4000, -1500, 300});
  const Measurements &fit = d->fit, &held = d->held;
  const std::vector<Measurements> halves = two_series(fit, moved);
  const SeriesCalibration c = calibrate_with_sensor_frames(*robot, {fit}, {});
  const Measurements held_world = to_world(held, c.frames[0].world_from_sensor);
  const ErrorStatistics calibrated = position_errors(*robot, c.arm.errors, held_world);
  double rotation = 0;
  for (std::size_t k = 0; k < held_world.size(); ++k) {
    const Eigen::Matrix3d R = robot->fk_errors(held_world.q[k], c.arm.errors).linear();
    rotation += so3::log(R.transpose() * so3::exp(held_world.rotation[k])).squaredNorm();
  }
  rotation = std::sqrt(rotation / held_world.size());
  const SeriesCalibration two = calibrate_with_sensor_frames(*robot, halves, {});
  const ErrorStatistics held_two = position_errors(*robot, two.arm.errors, to_world(held, two.frames[0].world_from_sensor));
  const Eigen::Isometry3d recovered = two.frames[0].world_from_sensor.inverse() * two.frames[1].world_from_sensor;
  std::printf(
      "UR10 Series A, 6-D (tracker frame, even rows fit, odd held out): held-out position RMS %.4f mm, rotation "
      "RMS %.3g mrad; as two series with a moved tracker %.4f mm, move recovered within %.3g mm / %.3g rad\n",
      calibrated.rms, 1e3 * rotation, held_two.rms, (recovered.translation() - moved.inverse().translation()).norm(),
      so3::log(recovered.linear() * moved.linear()).norm());
  EXPECT_LT(calibrated.rms, 0.47);
  EXPECT_LT(rotation, 2e-3);
  EXPECT_LT(held_two.rms, 0.47);
  EXPECT_LT((recovered.translation() - moved.inverse().translation()).norm(), 0.5);
}

}  // namespace
