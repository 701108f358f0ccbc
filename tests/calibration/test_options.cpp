// CalibrationOptions checked before any work, every enum both ways, and how a
// solve ended (Termination) reported instead of a bool.
#include <gtest/gtest.h>

#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

std::string why_not(const CalibrationOptions& o, CalibrationKind kind = CalibrationKind::Instrument) {
  std::string why;
  return o.validate(&why, kind) ? "" : why;
}

Measurements campaign(const Robot& robot, int poses, double noise) {
  std::mt19937_64 rng(11);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < poses; ++k) qs.push_back(random_configuration(robot.model(), rng));
  const Eigen::VectorXd truth = draw_errors(robot.model(), 1e-3 * robot.model().reach(), 0.3 * M_PI / 180, rng);
  SimulationOptions s;
  s.noise = noise;
  return simulate_measurements(robot, truth, qs, s, rng);
}

TEST(CalibrationOptions, ValidateNamesEveryValueOutOfRangeAndEveryImpossibleCombination) {
  EXPECT_EQ(why_not({}), "");
  CalibrationOptions o;
  o.max_iterations = 0;
  EXPECT_NE(why_not(o).find("max_iterations: expected 1 or more, got 0"), std::string::npos);
  o = {};
  o.folds = 1;
  EXPECT_NE(why_not(o).find("folds"), std::string::npos);
  o = {};
  o.minimum_gain = std::nan("");
  EXPECT_NE(why_not(o).find("minimum_gain"), std::string::npos);
  o = {};
  o.terms = JointTermSet::Compliance;
  o.loss = RobustLoss::Huber;
  EXPECT_NE(why_not(o).find("joint terms (compliance) need the Levenberg-Marquardt method and no robust loss, got method lm "
                            "and loss huber"),
            std::string::npos);
  o = {};
  o.method = CalibrationMethod::Linear;
  o.loss = RobustLoss::Cauchy;
  EXPECT_NE(why_not(o).find("the linear iteration has no robust loss"), std::string::npos);
  o = {};
  o.method = CalibrationMethod::Linear;
  EXPECT_EQ(why_not(o), "");
  EXPECT_NE(why_not(o, CalibrationKind::SensorFrames).find("more than the arm"), std::string::npos);
  o = {};
  o.loss = RobustLoss::Huber;  // sensor frames take a robust loss; fixed points do not
  EXPECT_EQ(why_not(o, CalibrationKind::SensorFrames), "");
  EXPECT_NE(why_not(o, CalibrationKind::FixedPoints).find("more than the arm"), std::string::npos);
}

TEST(CalibrationOptions, AnInvalidCombinationIsRefusedBeforeTheSolve) {
  const auto robot = load_robot("ta40");
  // Two rows: too few for any solve, so the options' message shows they were checked first.
  const Measurements m = campaign(*robot, 2, 0.05);
  CalibrationOptions o;
  o.terms = JointTermSet::Auto;
  o.method = CalibrationMethod::Linear;
  try {
    calibrate(*robot, m, o);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("calibration options: joint terms (auto)"), std::string::npos) << e.what();
  }
  o = {};
  EXPECT_THROW(calibrate(*robot, m, o), std::invalid_argument);  // valid options: now the rows are too few
}

TEST(CalibrationOptions, SolvesWithMoreThanTheArmNoLongerIgnoreMethodAndLoss) {
  const auto robot = load_robot("ta40");
  const Measurements m = campaign(*robot, 60, 0.05);
  CalibrationOptions linear;
  linear.method = CalibrationMethod::Linear;
  EXPECT_THROW(calibrate_with_sensor_frames(*robot, {m, m}, linear), std::invalid_argument);
  CalibrationOptions huber;
  huber.loss = RobustLoss::Huber;
  // A sensor frame's solve takes a robust loss (its robust rounds: CrossValidation.TheRobustLossIsChosenInSensorFrames...),
  // but not with joint terms.
  EXPECT_NO_THROW(calibrate_with_sensor_frames(*robot, {m}, huber));
  CalibrationOptions huber_terms = huber;
  huber_terms.terms = JointTermSet::Compliance;
  EXPECT_THROW(calibrate_with_sensor_frames(*robot, {m}, huber_terms), std::invalid_argument);
  PointContacts c;
  c.names = {"a"};
  for (int k = 0; k < 30; ++k) c.q.push_back(m.q[k]), c.point.push_back(0), c.line.push_back(0);
  EXPECT_THROW(calibrate_with_fixed_points(*robot, c, {}, huber), std::invalid_argument);
}

TEST(CalibrationOptions, TheRelevancePriorIsForFixedPointsAndLoopsOnly) {
  CalibrationOptions o;
  o.prior = Prior::Relevance;
  std::string why;
  EXPECT_TRUE(o.validate(&why, CalibrationKind::FixedPoints));
  EXPECT_TRUE(o.validate(&why, CalibrationKind::Loop));
  for (CalibrationKind k : {CalibrationKind::Instrument, CalibrationKind::SensorFrames, CalibrationKind::Cameras}) {
    EXPECT_FALSE(o.validate(&why, k));
    EXPECT_EQ(why, "the relevance prior is for fixed-point and loop calibrations only");
  }
  o.loss = RobustLoss::Cauchy;
  EXPECT_FALSE(o.validate(&why, CalibrationKind::FixedPoints));
  o.loss = RobustLoss::None;
  const auto robot = load_robot("ta40");
  const Measurements m = campaign(*robot, 60, 0.05);
  EXPECT_THROW(calibrate(*robot, m, o), std::invalid_argument);
  try {
    calibrate_with_sensor_frames(*robot, {m}, o);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensor frames: the relevance prior is for fixed-point and loop calibrations only"),
              std::string::npos)
        << e.what();
  }
}

TEST(CalibrationEnums, EveryValueRoundTripsThroughItsWord) {
  for (auto v : {CalibrationMethod::Linear, CalibrationMethod::LevenbergMarquardt}) {
    EXPECT_EQ(calibration_method_from_string(to_string(v)), v);
  }
  for (auto v : {RobustLoss::None, RobustLoss::Huber, RobustLoss::Cauchy}) EXPECT_EQ(robust_loss_from_string(to_string(v)), v);
  for (auto v : {JointTermSet::None, JointTermSet::Compliance, JointTermSet::Harmonics, JointTermSet::All, JointTermSet::Auto}) {
    EXPECT_EQ(joint_term_set_from_string(to_string(v)), v);
  }
  for (auto v : {PoseWeights::Reach, PoseWeights::Estimated}) EXPECT_EQ(pose_weights_from_string(to_string(v)), v);
  for (auto v : {Prior::None, Prior::Relevance}) EXPECT_EQ(prior_from_string(to_string(v)), v);
  for (auto v :
       {CalibrationKind::Instrument, CalibrationKind::SensorFrames, CalibrationKind::FixedPoints, CalibrationKind::Cameras}) {
    EXPECT_EQ(calibration_kind_from_string(to_string(v)), v);
  }
  for (auto v : {Termination::Converged, Termination::IterationLimit, Termination::Failure}) {
    EXPECT_EQ(termination_from_string(to_string(v)), v);
  }
  EXPECT_EQ(std::string(to_string(CalibrationMethod::LevenbergMarquardt)), "lm");
  EXPECT_EQ(std::string(to_string(JointTermSet::All)), "all");
  EXPECT_FALSE(robust_loss_from_string("Huber"));
  EXPECT_FALSE(calibration_method_from_string(""));
}

TEST(CalibrationTermination, AnIterationLimitIsReportedWithTheSolversMessage) {
  const auto robot = load_robot("ta40");
  const Measurements m = campaign(*robot, 60, 0.01);
  CalibrationOptions o;
  o.max_iterations = 1;
  const CalibrationResult r = calibrate(*robot, m, o);
  EXPECT_EQ(r.termination, Termination::IterationLimit);
  EXPECT_FALSE(r.converged());
  EXPECT_FALSE(r.termination_message.empty());
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("did not converge"), std::string::npos);
  o.max_iterations = 50;
  const CalibrationResult done = calibrate(*robot, m, o);
  EXPECT_EQ(done.termination, Termination::Converged);
  EXPECT_TRUE(done.termination_message.empty());
}

}  // namespace
