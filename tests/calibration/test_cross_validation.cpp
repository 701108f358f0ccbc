// Cross-validation across sessions (calibrate --cross-validate sessions) on
// simulated arms with a known truth: sessions of one arm that every level
// predicts (the full model best), sessions in which a fit extrapolates worse
// than the nominal arm (said, and not recommended), fixed points at several
// placements, and what it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/io/measurement_series.hpp"
#include "kinegen/registry/registry.hpp"
#include "simulated_sockets.hpp"

namespace {

using namespace kinegen;

// `count` measurements of the true arm at random configurations, or (spread > 0)
// within `spread` rad of one random configuration: a session that sees one corner of the workspace;
// a fraction `outliers` of the rows off by `outlier_size` x the noise.
Measurements session(const Robot& robot, const Eigen::VectorXd& truth, int count, double noise, double spread,
                     std::mt19937_64& rng, double outliers = 0, double outlier_size = 40) {
  const ChainModel& model = robot.model();
  const Eigen::VectorXd centre = random_configuration(model, rng);
  std::uniform_real_distribution<double> within(-spread, spread);
  std::vector<Eigen::VectorXd> qs;
  while (static_cast<int>(qs.size()) < count) {
    if (spread <= 0) {
      qs.push_back(random_configuration(model, rng));
      continue;
    }
    Eigen::VectorXd q = centre;
    for (int i = 0; i < q.size(); ++i) q[i] = std::clamp(q[i] + within(rng), model.joints[i].lower, model.joints[i].upper);
    qs.push_back(q);
  }
  SimulationOptions options;
  options.noise = noise;
  options.outlier_fraction = outliers;
  options.outlier_size = outlier_size * noise;
  return simulate_measurements(robot, truth, qs, options, rng);
}

const LevelScores& level(const SessionCrossValidation& cv, const std::string& name) {
  for (const LevelScores& l : cv.levels) {
    if (l.level == name) return l;
  }
  throw std::runtime_error("no level " + name);
}

bool warns(const SessionCrossValidation& cv, const std::string& fragment) {
  for (const std::string& w : cv.warnings) {
    if (w.find(fragment) != std::string::npos) return true;
  }
  return false;
}

TEST(CrossValidation, SessionsOfOneArmRecommendTheFullModel) {
  const auto robot = load_robot("ta40");
  std::mt19937_64 rng(5);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 5e-4 * robot->model().reach(), 0.15 * M_PI / 180, rng);
  std::vector<Measurements> sessions;
  for (int s = 0; s < 3; ++s) sessions.push_back(session(*robot, truth, 60, 0.05, 0, rng));
  for (SessionFrame frame : {SessionFrame::World, SessionFrame::Sensor}) {
    const SessionCrossValidation cv = cross_validate_sessions(*robot, sessions, {"a", "b", "c"}, {}, frame);
    ASSERT_EQ(cv.levels.size(), 3u);  // no "as-given" row: the options ask for a level
    EXPECT_EQ(cv.sessions, (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(cv.rows, (std::vector<std::size_t>{60, 60, 60}));
    const LevelScores& geometric = level(cv, "geometric");
    EXPECT_TRUE(geometric.holds);
    EXPECT_LT(geometric.mean_rms, 0.15);  // the noise: 0.05 mm per coordinate, 0.087 mm in 3-D
    EXPECT_LT(geometric.mean_rms, 0.1 * level(cv, "joint-offsets").mean_rms);
    for (std::size_t s = 0; s < 3; ++s) EXPECT_LT(geometric.sessions[s].error.rms, 0.05 * cv.nominal[s].error.rms);
    EXPECT_EQ(cv.recommended, "geometric");
    EXPECT_FALSE(warns(cv, "geometric level"));
  }
  // Options that ask for more than a level get their own row.
  CalibrationOptions fixed;
  fixed.fixed = {"eps_x1"};
  const SessionCrossValidation given = cross_validate_sessions(*robot, sessions, {"a", "b", "c"}, fixed, SessionFrame::World);
  ASSERT_EQ(given.levels.size(), 4u);
  EXPECT_EQ(given.levels[3].level, "as-given");
  EXPECT_NE(given.levels[3].description.find("eps_x1 fixed"), std::string::npos);
}

// The nominal arm is the true one and each session sees one corner of the
// workspace through 2 mm of noise: every fit takes up noise that does not
// extrapolate, the full model most. The warning says so, and the full model
// is not recommended.
TEST(CrossValidation, ALevelWorseThanNominalOutOfSessionIsSaidAndNotRecommended) {
  const auto robot = load_robot("ta40");
  std::mt19937_64 rng(7);
  const Eigen::VectorXd truth = Eigen::VectorXd::Zero(error_parameter_count(robot->model().dof()));
  std::vector<Measurements> sessions;
  for (int s = 0; s < 3; ++s) sessions.push_back(session(*robot, truth, 40, 2.0, 0.4, rng));
  const SessionCrossValidation cv = cross_validate_sessions(*robot, sessions, {"a", "b", "c"}, {}, SessionFrame::World);
  const LevelScores& geometric = level(cv, "geometric");
  EXPECT_FALSE(geometric.holds);
  EXPECT_GT(geometric.mean_rms, 1.2 * (cv.nominal[0].error.rms + cv.nominal[1].error.rms + cv.nominal[2].error.rms) / 3);
  EXPECT_TRUE(warns(cv, "the geometric level is worse than nominal on held-out session(s)")) << cv.warnings.size();
  EXPECT_NE(cv.recommended, "geometric");
  for (const LevelScores& l : cv.levels) {
    if (l.level == cv.recommended) EXPECT_TRUE(l.holds);
  }
  if (cv.recommended == "nominal") EXPECT_TRUE(warns(cv, "no level holds"));
}

TEST(CrossValidation, FixedPointsAreHeldOutOnePlacementAtATime) {
  const auto robot = load_robot("ta40");
  const ChainModel& model = robot->model();
  std::mt19937_64 rng(11);
  const Eigen::VectorXd truth = draw_errors(model, 5e-4 * model.reach(), 0.15 * M_PI / 180, rng);
  PointContacts contacts;
  for (const char* tag : {"s", "a", "b"}) kinegen::testing::add_sockets(model, truth, tag, 20, 0.02, true, rng, contacts);
  const std::vector<KnownDistance> distances = {{"s0", "s1", 50}, {"a0", "a1", 50}, {"b0", "b1", 50}};
  CalibrationOptions options;
  options.prior = Prior::Relevance;
  const SessionCrossValidation cv = cross_validate_placements(*robot, contacts, distances, options);
  EXPECT_EQ(cv.sessions, (std::vector<std::string>{"s0+s1", "a0+a1", "b0+b1"}));
  EXPECT_EQ(cv.what, "spread about each point's mean");
  const LevelScores& geometric = level(cv, "geometric");
  EXPECT_TRUE(geometric.holds);
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_LT(geometric.sessions[s].error.rms, 0.1 * cv.nominal[s].error.rms) << cv.sessions[s];
    EXPECT_GE(geometric.sessions[s].distance_error, 0);
    EXPECT_LT(geometric.sessions[s].distance_error, cv.nominal[s].distance_error + 0.05);
  }
  EXPECT_EQ(cv.recommended, "geometric");
}

// --terms auto with three sensor series or more chooses the terms with each series held out in turn: a
// TA-40 that sags (compliance 2e-7, 4e-7 on joint 3) keeps compliance, a rigid one no terms.
TEST(CrossValidation, TermsOfThreeSensorSeriesAreChosenWithEachSeriesHeldOut) {
  const auto robot = load_robot("ta40");
  std::mt19937_64 rng(9);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 5e-4 * robot->model().reach(), 0.15 * M_PI / 180, rng);
  for (const double sag : {2e-7, 0.0}) {
    std::vector<Measurements> series;
    for (int s = 0; s < 3; ++s) {
      SimulationOptions sim;
      sim.noise = 0.02;
      sim.terms.compliance = Eigen::VectorXd::Constant(robot->model().dof(), sag);
      if (sag > 0) sim.terms.compliance[2] = 2 * sag;
      std::vector<Eigen::VectorXd> qs;
      for (int k = 0; k < 50; ++k) qs.push_back(random_configuration(robot->model(), rng));
      series.push_back(simulate_measurements(*robot, truth, qs, sim, rng));
    }
    CalibrationOptions options;
    options.terms = JointTermSet::Auto;
    const SeriesCalibration c = calibrate_with_sensor_frames(*robot, series, options);
    ASSERT_EQ(c.arm.term_selection.size(), 4u);
    std::string chosen;
    for (const TermCandidate& t : c.arm.term_selection) {
      if (t.chosen) chosen = t.name;
    }
    EXPECT_EQ(chosen, sag > 0 ? "compliance" : "none") << "sag " << sag;
    if (sag > 0) EXPECT_LT(c.arm.term_selection[1].cv_rms, 0.5 * c.arm.term_selection[0].cv_rms);
  }
}

TEST(CrossValidation, PlacementsAreThePointsADistanceJoinsAndOneIsRefused) {
  PointContacts c;
  c.names = {"a0", "b0", "a1", "c0"};
  const std::vector<std::vector<int>> groups = point_placements(c, {{"a1", "a0", 50}});
  EXPECT_EQ(groups, (std::vector<std::vector<int>>{{0, 2}, {1}, {3}}));
  EXPECT_EQ(point_placements(c, {{"a0", "b0", 1}, {"b0", "a1", 1}, {"c0", "a1", 1}}).size(), 1u);
  const auto robot = load_robot("ta40");
  try {
    cross_validate_sessions(*robot, {Measurements{}}, {"only"}, {}, SessionFrame::World);
    FAIL() << "one session was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cross-validate: sessions: holding each session out needs 2 sessions or more"),
              std::string::npos);
  }
  CalibrationOptions linear;
  linear.method = CalibrationMethod::Linear;
  linear.loss = RobustLoss::Huber;
  EXPECT_THROW(cross_validate_sessions(*robot, {Measurements{}, Measurements{}}, {"a", "b"}, linear, SessionFrame::World),
               std::invalid_argument);
}

}  // namespace

namespace {

// Three markers on a UR5's tool in three sessions (each in its own sensor frame when `sensor`): each session held out,
// each point scored and all together; the levels differ (the tool-point calibration takes the parameter level).
void several_points_per_pose(bool sensor) {
  const auto robot = kinegen::load_robot("ur5");
  const kinegen::ChainModel& model = robot->model();
  std::mt19937_64 rng(21);
  const Eigen::VectorXd truth = kinegen::draw_errors(model, 1e-3 * model.reach(), 0.003, rng);
  const Eigen::Vector3d t = model.tool.translation();
  const std::vector<Eigen::Vector3d> markers = {t + Eigen::Vector3d(0.05, 0, 0.02), t + Eigen::Vector3d(0, 0.06, 0.03),
                                                t + Eigen::Vector3d(-0.04, -0.03, 0.06)};
  std::vector<std::vector<kinegen::Measurements>> sessions;
  for (int s = 0; s < 3; ++s) {
    std::vector<Eigen::VectorXd> qs;
    for (int k = 0; k < 40; ++k) qs.push_back(kinegen::random_configuration(model, rng));
    std::vector<kinegen::Measurements> rows = kinegen::simulate_tool_points(*robot, truth, markers, qs, 1e-4, 0.2, rng);
    if (sensor) {
      Eigen::Isometry3d sensor_from_world = Eigen::Isometry3d::Identity();
      sensor_from_world.translation() = Eigen::Vector3d(1.0 + s, -0.5, 0.3 * s);
      sensor_from_world.linear() = Eigen::AngleAxisd(0.9 * s + 0.3, Eigen::Vector3d(0.3, 0.1, 1).normalized()).toRotationMatrix();
      for (kinegen::Measurements& m : rows) m = kinegen::to_world(m, sensor_from_world);
    }
    sessions.push_back(rows);
  }
  const kinegen::SessionFrame frame = sensor ? kinegen::SessionFrame::Sensor : kinegen::SessionFrame::World;
  const kinegen::SessionCrossValidation cv = kinegen::cross_validate_point_sessions(*robot, sessions, {"a", "b", "c"}, {}, frame);
  ASSERT_EQ(cv.levels.size(), 3u);
  const kinegen::LevelScores& geometric = level(cv, "geometric");
  EXPECT_TRUE(geometric.holds);
  EXPECT_LT(geometric.mean_rms, 3e-4);  // the noise: 1e-4 m per coordinate, 1.7e-4 m in 3-D
  EXPECT_LT(3 * geometric.mean_rms, level(cv, "registration").mean_rms);
  EXPECT_EQ(cv.recommended, "geometric");
  for (std::size_t s = 0; s < 3; ++s) {
    ASSERT_EQ(geometric.sessions[s].points.size(), 3u);
    ASSERT_EQ(cv.nominal[s].points.size(), 3u);
    EXPECT_LT(geometric.sessions[s].error.rms, 0.2 * cv.nominal[s].error.rms);
    // All together is the points' rows pooled: its mean square is theirs weighted by their rows.
    double squares = 0;
    std::size_t rows = 0;
    for (std::size_t p = 0; p < 3; ++p) {
      squares += std::pow(geometric.sessions[s].points[p].rms, 2) * sessions[s][p].size();
      rows += sessions[s][p].size();
    }
    EXPECT_EQ(cv.rows[s], rows);
    EXPECT_NEAR(std::sqrt(squares / rows), geometric.sessions[s].error.rms, 1e-12);
  }
  // One session is refused, as with one point per pose.
  EXPECT_THROW(kinegen::cross_validate_point_sessions(*robot, {sessions[0]}, {"a"}, {}, frame), std::invalid_argument);
}

}  // namespace

TEST(CrossValidation, SeveralPointsPerPoseAreScoredEachAndTogetherInTheWorldFrame) { several_points_per_pose(false); }

TEST(CrossValidation, SeveralPointsPerPoseAreScoredEachAndTogetherInSensorFrames) { several_points_per_pose(true); }

// calibrate --loss auto: each session held out in turn, every loss fitted on the others. Gaussian rows keep least
// squares (a robust loss gains nothing there); sessions with 10 % gross outliers choose a robust loss, whose fit on
// the other sessions predicts each held-out one better. Each figure is the fold's own calibration scored on the held-out rows.
TEST(CrossValidation, TheRobustLossIsChosenWithEachSessionHeldOut) {
  const auto robot = load_robot("ur5");
  std::mt19937_64 rng(8);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 1e-3 * robot->model().reach(), 0.002, rng);
  for (const double outliers : {0.0, 0.1}) {
    std::vector<Measurements> sessions;
    for (int s = 0; s < 3; ++s) sessions.push_back(session(*robot, truth, 50, 1e-4, 0, rng, outliers));
    const LossSelection losses = choose_loss_by_sessions(*robot, sessions, {"a", "b", "c"}, {});
    ASSERT_EQ(losses.candidates.size(), 3u);
    EXPECT_EQ(to_string(losses.candidates[1].loss), std::string("huber"));
    for (const LossCandidate& c : losses.candidates) {
      EXPECT_EQ(c.chosen, c.loss == losses.chosen);
      ASSERT_EQ(c.sessions.size(), 3u);
      EXPECT_TRUE(std::isfinite(c.mean_rms));
    }
    const LossCandidate& chosen =
        *std::find_if(losses.candidates.begin(), losses.candidates.end(), [](const auto& c) { return c.chosen; });
    CalibrationOptions o;
    o.loss = chosen.loss;
    o.registration_baseline = false;
    const CalibrationResult fold = calibrate(*robot, joined_series({sessions[1], sessions[2]}), o);
    EXPECT_NEAR(chosen.sessions[0].error.rms, position_errors(*robot, fold.errors, sessions[0]).rms, 1e-12);
    if (outliers == 0) {
      EXPECT_EQ(losses.chosen, RobustLoss::None);
    } else {
      EXPECT_NE(losses.chosen, RobustLoss::None);
      EXPECT_LT(chosen.mean_rms, 0.99 * losses.candidates[0].mean_rms);
    }
  }
  EXPECT_THROW(choose_loss_by_sessions(*robot, {session(*robot, truth, 50, 1e-4, 0, rng)}, {"a"}, {}), std::invalid_argument);
}

// calibrate --frame sensor --loss auto: three sessions, each in its own sensor frame, one with a few rows off by 20x
// the noise. Each session held out in turn: its frame is registered with the arm fitted on the other two (its own rows
// fit nothing of the arm), so a robust loss, which ignores the outliers in training, predicts the clean sessions better
// and is chosen; the same sessions without outliers keep least squares.
TEST(CrossValidation, TheRobustLossIsChosenInSensorFramesWithEachSessionHeldOut) {
  const auto robot = load_robot("ur5");
  std::mt19937_64 rng(11);
  const Eigen::VectorXd truth = draw_errors(robot->model(), 1e-3 * robot->model().reach(), 0.002, rng);
  for (const double outliers : {0.0, 0.15}) {
    std::vector<Measurements> sessions;
    for (int s = 0; s < 3; ++s) {
      Eigen::Isometry3d sensor_from_world = Eigen::Isometry3d::Identity();
      sensor_from_world.translation() = Eigen::Vector3d(1.0 + s, -0.5, 0.3 * s);
      sensor_from_world.linear() = Eigen::AngleAxisd(0.9 * s + 0.3, Eigen::Vector3d(0.3, 0.1, 1).normalized()).toRotationMatrix();
      sessions.push_back(to_world(session(*robot, truth, 30, 1e-4, 0, rng, s == 0 ? outliers : 0, 20), sensor_from_world));
    }
    const LossSelection losses = choose_loss_by_sessions(*robot, sessions, {"a", "b", "c"}, {}, SessionFrame::Sensor);
    ASSERT_EQ(losses.candidates.size(), 3u);
    for (const LossCandidate& c : losses.candidates) ASSERT_TRUE(std::isfinite(c.mean_rms)) << to_string(c.loss);
    const LossCandidate& chosen =
        *std::find_if(losses.candidates.begin(), losses.candidates.end(), [](const auto& c) { return c.chosen; });
    // Session b's figure: the arm fitted on a and c alone, b's frame registered with it.
    CalibrationOptions o;
    o.loss = chosen.loss;
    o.registration_baseline = false;
    const SeriesCalibration fold = calibrate_with_sensor_frames(*robot, {sessions[0], sessions[2]}, o);
    const Eigen::Isometry3d frame = register_series(*robot, fold.arm.errors, sessions[1]);
    EXPECT_NEAR(chosen.sessions[1].error.rms, position_errors(*robot, fold.arm.errors, to_world(sessions[1], frame)).rms, 1e-12);
    if (outliers == 0) {
      EXPECT_EQ(losses.chosen, RobustLoss::None);
      continue;
    }
    EXPECT_NE(losses.chosen, RobustLoss::None);
    for (int s : {1, 2}) EXPECT_LT(chosen.sessions[s].error.rms, 0.9 * losses.candidates[0].sessions[s].error.rms) << s;
  }
}
