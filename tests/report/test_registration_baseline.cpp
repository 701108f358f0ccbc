// validate's registration row (the nominal joints with the base, or the sensor
// frames or fixed points, and the tool point fitted alone on the calibration's
// own training rows) for every calibration that stores one: a calibrated URDF,
// sensor frames (through the registration's own frames) and fixed points. Each
// row is that fit evaluated on the validated rows, never one fitted on them:
// on the training rows it is the registration level's own residual, on held-out
// rows the training fit's figure, which a fit on the held-out rows beats.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "../calibration/simulated_sockets.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/sensor_frame_file.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/report/calibration_runs.hpp"
#include "kinegen/report/validation.hpp"
#include "process.hpp"

namespace {

using namespace kinegen;
namespace fs = std::filesystem;
using test_support::temp_dir;

// `count` measurements of the arm with errors `truth` at random configurations, written to `path`.
Measurements measured(const Robot& robot, const Eigen::VectorXd& truth, int count, std::mt19937_64& rng, const fs::path& path) {
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < count; ++k) qs.push_back(random_configuration(robot.model(), rng));
  SimulationOptions options;
  options.noise = 0;
  const Measurements m = simulate_measurements(robot, truth, qs, options, rng);
  write_measurements(path.string(), robot.model(), m);
  return m;
}

CalibrationOptions registration_level() {
  CalibrationOptions o;
  o.parameters = ParameterLevel::Registration;
  return o;
}

// The registration row of these rows against calibration `cal` (a file), in the world frame or a sensor's.
report::ValidationSummary validated(const Robot& robot, const fs::path& cal, const fs::path& rows, bool sensor,
                                    const fs::path& frames = {}) {
  const auto calibrated = load_robot(cal.string());
  return report::validate_measurements(robot, *calibrated,
                                       {rows.string(), "", frames.string(), "", cal.string(), 0, sensor, "measurements"});
}

TEST(RegistrationBaseline, ACalibratedUrdfStoresItAndValidateScoresIt) {
  const fs::path dir = temp_dir("registration_urdf");
  const auto robot = load_robot(std::string(KINEGEN_SOURCE_DIR) + "/robots/ur5e.urdf");
  std::mt19937_64 rng(3);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 5e-4 * robot->model().reach(), 0.15 * M_PI / 180, rng);
  const Measurements train = measured(*robot, truth, 60, rng, dir / "train.csv");
  const Measurements held = measured(*robot, truth, 40, rng, dir / "held.csv");
  report::MeasurementCalibration in;
  in.files = {(dir / "train.csv").string()};
  in.out = (dir / "cal.urdf").string();
  report::calibrate_measurements(*robot, in);
  EXPECT_NE(test_support::text_of(dir / "cal.urdf").find("<kinegen_registration mount_a=\""), std::string::npos);
  const CalibrationResult level = calibrate(*robot, train, registration_level());
  // On the training rows: the registration level's own fit.
  const report::ValidationSummary on_train = validated(*robot, dir / "cal.urdf", dir / "train.csv", false);
  ASSERT_TRUE(on_train.all.registration.has_value()) << on_train.remark;
  EXPECT_NEAR(on_train.all.registration->rms, level.rms_after, 1e-9 * level.rms_after);
  // On held-out rows: the training fit there, which a fit on the held-out rows themselves beats.
  const report::ValidationSummary on_held = validated(*robot, dir / "cal.urdf", dir / "held.csv", false);
  ASSERT_TRUE(on_held.all.registration.has_value());
  const double trained = position_errors(*robot, level.errors, held).rms;
  EXPECT_NEAR(on_held.all.registration->rms, trained, 1e-9 * trained);
  EXPECT_GT(on_held.all.registration->rms, 1.01 * calibrate(*robot, held, registration_level()).rms_after);
  EXPECT_LT(on_held.all.calibrated.rms, 0.01 * on_held.all.registration->rms);
  // Calibrating the calibrated URDF again writes none: its registration would be on the folded origins.
  const auto calibrated = load_robot((dir / "cal.urdf").string());
  in.out = (dir / "again.urdf").string();
  report::calibrate_measurements(*calibrated, in);
  EXPECT_EQ(test_support::text_of(dir / "again.urdf").find("<kinegen_registration"), std::string::npos);
  EXPECT_FALSE(registration_of(load_robot((dir / "again.urdf").string())->model()).has_value());
}

TEST(RegistrationBaseline, SensorFramesStoreTheRegistrationsOwnFrames) {
  const fs::path dir = temp_dir("registration_sensor");
  const auto robot = load_robot("ur5");
  std::mt19937_64 rng(4);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 5e-4 * robot->model().reach(), 0.15 * M_PI / 180, rng);
  const std::vector<Measurements> series = {measured(*robot, truth, 50, rng, dir / "a.csv"),
                                            measured(*robot, truth, 50, rng, dir / "b.csv")};
  const Measurements held = measured(*robot, truth, 40, rng, dir / "held.csv");
  report::MeasurementCalibration in;
  in.files = {(dir / "a.csv").string(), (dir / "b.csv").string()};
  in.sensor = true;
  in.out = (dir / "cal.yaml").string();
  in.frames_out = (dir / "frames.yaml").string();
  report::calibrate_measurements(*robot, in);
  const SeriesCalibration level = calibrate_with_sensor_frames(*robot, series, registration_level());
  const std::vector<Eigen::Isometry3d> frames = read_registration_frames((dir / "frames.yaml").string());
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_LT((frames[1].matrix() - level.frames[1].world_from_sensor.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  // Series b's rows through the registration's own frame of b: its residual there.
  const auto calibrated = load_robot((dir / "cal.yaml").string());
  const report::ValidationSummary on_b = report::validate_measurements(
      *robot, *calibrated, {(dir / "b.csv").string(), "", (dir / "frames.yaml").string(), "", in.out, 1, true});
  ASSERT_TRUE(on_b.all.registration.has_value()) << on_b.remark;
  EXPECT_NEAR(on_b.all.registration->rms, level.frames[1].rms_after, 1e-9 * level.frames[1].rms_after);
  // A new set-up: the frame registered on the held-out rows as the calibrated arm's is, the tool point the training fit's.
  const report::ValidationSummary on_held = validated(*robot, dir / "cal.yaml", dir / "held.csv", true);
  ASSERT_TRUE(on_held.all.registration.has_value()) << on_held.remark;
  const Eigen::VectorXd& reg = level.arm.errors;
  const double trained = position_errors(*robot, reg, to_world(held, register_series(*robot, reg, held))).rms;
  EXPECT_NEAR(on_held.all.registration->rms, trained, 1e-9 * trained);
  const SeriesCalibration fitted_on_held = calibrate_with_sensor_frames(*robot, {held}, registration_level());
  EXPECT_GT(on_held.all.registration->rms, 1.001 * fitted_on_held.arm.rms_after);
  EXPECT_LT(on_held.all.calibrated.rms, 0.01 * on_held.all.registration->rms);
  const std::string text = report::validation_text(on_held);
  for (const char* row : {"  nominal ", "  registration ", "  calibrated "}) EXPECT_NE(text.find(row), std::string::npos) << text;
  EXPECT_TRUE(report::validation_json(on_held).contains("registration"));
}

TEST(RegistrationBaseline, FixedPointsStoreTheToolPointAlone) {
  const fs::path dir = temp_dir("registration_points");
  const auto robot = load_robot("ta40");
  const ChainModel& model = robot->model();
  std::mt19937_64 rng(11);
  const Eigen::VectorXd truth = draw_errors(model, 5e-4 * model.reach(), 0.15 * M_PI / 180, rng);
  PointContacts train, held;
  for (const char* tag : {"s", "a"}) kinegen::testing::add_sockets(model, truth, tag, 20, 0.02, true, rng, train);
  kinegen::testing::add_sockets(model, truth, "b", 20, 0.02, true, rng, held);
  write_point_contacts((dir / "train.csv").string(), model, train);
  write_point_contacts((dir / "held.csv").string(), model, held);
  const std::vector<KnownDistance> distances = {{"s0", "s1", 50}, {"a0", "a1", 50}}, held_distance = {{"b0", "b1", 50}};
  report::FixedPointCalibration in{(dir / "train.csv").string(), distances, {}, (dir / "cal.yaml").string(), "", "--distance "};
  report::calibrate_fixed_points(*robot, in);
  // The baseline the calibration fitted (the tool point alone, on these contacts), stored even where the
  // registration level is refused as a calibration (here: worse than nominal on a known distance).
  const PointCalibration fit = calibrate_with_fixed_points(*robot, read_point_contacts(in.points, model), distances, {});
  EXPECT_THROW(calibrate_with_fixed_points(*robot, read_point_contacts(in.points, model), distances, registration_level()),
               std::invalid_argument);
  ASSERT_EQ(fit.registration_points.size(), 4u);
  const Eigen::VectorXd& baseline = fit.arm.registration;
  const auto calibrated = load_robot(in.out);
  const report::FixedPointValidation on_train = report::validate_fixed_points(*robot, *calibrated, in.points, distances);
  ASSERT_TRUE(on_train.registration.has_value());
  const double spread = evaluate_points(*robot, baseline, on_train.contacts, distances).spread_rms;
  EXPECT_NEAR(on_train.registration->spread_rms, spread, 1e-9 * spread);
  const report::FixedPointValidation on_held =
      report::validate_fixed_points(*robot, *calibrated, (dir / "held.csv").string(), held_distance);
  ASSERT_TRUE(on_held.registration.has_value());
  const double trained = evaluate_points(*robot, baseline, on_held.contacts, held_distance).spread_rms;
  EXPECT_NEAR(on_held.registration->spread_rms, trained, 1e-9 * trained);  // the training fit, evaluated there
  EXPECT_GT(std::abs(on_held.registration->spread_rms - on_held.nominal.spread_rms), 1e-3 * on_held.nominal.spread_rms);
  EXPECT_LT(on_held.calibrated.spread_rms, on_held.registration->spread_rms);
  const auto j = report::fixed_point_validation_json(on_held);
  EXPECT_TRUE(j.contains("registration"));
  const std::string text = report::fixed_point_validation_text(on_held);
  EXPECT_NE(text.find("registration"), std::string::npos) << text;
}

}  // namespace
