// Pose measurements whose rotation noise is far from the reach weighting's
// assumption (1 rad weighs like the reach): PoseWeights::Estimated finds both
// noise levels from the residuals and, weighting by them, predicts the true
// arm better than the reach weighting, in the world frame and in a sensor frame.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

struct Noisy {
  std::unique_ptr<Robot> robot;
  Eigen::VectorXd truth;
  Measurements m;
  double position_noise, rotation_noise;
};

// A Puma 560 with hidden errors, 150 planned poses; position noise 1e-4 of the
// reach, rotation noise 3e-3 rad (30 times what the reach weighting assumes).
Noisy campaign() {
  Noisy c{load_robot("puma560"), {}, {}, 0, 3e-3};
  const ChainModel& model = c.robot->model();
  c.position_noise = 1e-4 * model.reach();
  std::mt19937_64 rng(21);
  c.truth = draw_errors(model, 5e-4 * model.reach(), 0.003, rng);
  SimulationOptions sim;
  sim.kind = Measurement::Pose;
  c.m = simulate_measurements(*c.robot, c.truth, plan_poses(model, Measurement::Pose, 150, ObservabilityIndex::O1, 4), sim, rng);
  std::normal_distribution<double> n(0, 1);
  for (std::size_t k = 0; k < c.m.size(); ++k) {
    c.m.position[k] += c.position_noise * Eigen::Vector3d(n(rng), n(rng), n(rng));
    const Eigen::Vector3d turn = c.rotation_noise * Eigen::Vector3d(n(rng), n(rng), n(rng));
    c.m.rotation[k] = so3::log(so3::exp(turn) * so3::exp(c.m.rotation[k]));
  }
  return c;
}

// RMS tool-position distance between the calibrated and the true arm over random configurations.
double prediction_error(const Noisy& c, const Eigen::VectorXd& estimate) {
  std::mt19937_64 rng(5);
  double sum = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd q = random_configuration(c.robot->model(), rng);
    sum += (c.robot->fk_errors(q, estimate).translation() - c.robot->fk_errors(q, c.truth).translation()).squaredNorm();
  }
  return std::sqrt(sum / 300);
}

TEST(PoseWeights, EstimatedLevelsMatchTheNoiseAndPredictBetterThanTheReach) {
  const Noisy c = campaign();
  CalibrationOptions options;
  const CalibrationResult reach = calibrate(*c.robot, c.m, options);
  options.pose_weights = PoseWeights::Estimated;
  const CalibrationResult estimated = calibrate(*c.robot, c.m, options);
  std::printf("levels %.4g (true %.4g) and %.4g rad (true %.4g); prediction error reach %.4g, estimated %.4g\n",
              estimated.estimated_position_sigma, c.position_noise, estimated.estimated_rotation_sigma, c.rotation_noise,
              prediction_error(c, reach.errors), prediction_error(c, estimated.errors));
  EXPECT_EQ(reach.estimated_position_sigma, 0.0);
  // The levels are corrected by the degrees of freedom the fit takes from each
  // kind (without the correction the position level was 7 % under the noise);
  // least squares takes one per parameter.
  EXPECT_NEAR(estimated.estimated_position_sigma, c.position_noise, 0.06 * c.position_noise);
  EXPECT_NEAR(estimated.estimated_rotation_sigma, c.rotation_noise, 0.06 * c.rotation_noise);
  EXPECT_NEAR(estimated.fit_dof.sum(), static_cast<double>(estimated.identifiability.kept.size()), 1e-6);
  EXPECT_GT(estimated.fit_dof.minCoeff(), 0.0);
  EXPECT_LT(prediction_error(c, estimated.errors), 0.7 * prediction_error(c, reach.errors));
}

TEST(PoseWeights, EstimatedInASensorFrameAndNotWhereSigmasAreGiven) {
  const Noisy c = campaign();
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();  // the tracker: half a turn, 3 reach-lengths away
  S.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d(0.3, -0.2, 1).normalized()).toRotationMatrix();
  S.translation() = 3 * c.robot->model().reach() * Eigen::Vector3d(1, -0.5, 0.2);
  const Measurements seen = to_world(c.m, S.inverse());
  CalibrationOptions options;
  const SeriesCalibration reach = calibrate_with_sensor_frames(*c.robot, {seen}, options);
  options.pose_weights = PoseWeights::Estimated;
  const SeriesCalibration estimated = calibrate_with_sensor_frames(*c.robot, {seen}, options);
  // Compare in the world: the frame absorbs E_0, so predict through each solution's own frame.
  auto error = [&](const SeriesCalibration& r) {
    std::mt19937_64 rng(5);
    double sum = 0;
    const Eigen::Isometry3d to_truth = S * r.frames[0].world_from_sensor.inverse();
    for (int k = 0; k < 300; ++k) {
      const Eigen::VectorXd q = random_configuration(c.robot->model(), rng);
      sum +=
          (to_truth * c.robot->fk_errors(q, r.arm.errors).translation() - c.robot->fk_errors(q, c.truth).translation()).squaredNorm();
    }
    return std::sqrt(sum / 300);
  };
  std::printf("sensor frame: levels %.4g and %.4g rad; prediction error reach %.4g, estimated %.4g\n",
              estimated.arm.estimated_position_sigma, estimated.arm.estimated_rotation_sigma, error(reach), error(estimated));
  EXPECT_NEAR(estimated.arm.estimated_rotation_sigma, c.rotation_noise, 0.15 * c.rotation_noise);
  EXPECT_LT(error(estimated), 0.7 * error(reach));
  // Rows with their own standard deviations keep them: estimating weights would do nothing, so it is
  // refused (issue 38: no option is ignored), and the reach weighting uses the given sigmas.
  Measurements with_sigmas = seen;
  with_sigmas.position_sigma.assign(seen.size(), Eigen::Vector3d::Constant(c.position_noise));
  with_sigmas.rotation_sigma.assign(seen.size(), Eigen::Vector3d::Constant(c.rotation_noise));
  with_sigmas.sigma_reference = c.position_noise;
  try {
    calibrate_with_sensor_frames(*c.robot, {with_sigmas}, options);
    ADD_FAILURE() << "estimated weights on rows with sigmas were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pose_weights: estimated is for rows without standard deviations"), std::string::npos)
        << e.what();
  }
  options.pose_weights = PoseWeights::Reach;
  const SeriesCalibration given = calibrate_with_sensor_frames(*c.robot, {with_sigmas}, options);
  EXPECT_EQ(given.arm.estimated_position_sigma, 0.0);
  EXPECT_LT(error(given), 0.7 * error(reach));
}

}  // namespace
