// The real UR10 of the IPA dataset (Series A, development data; even rows fit,
// odd rows held out, in the tracker's frame, nothing registered by hand) with
// the non-geometric joint terms that cross-validation on the fit rows keeps,
// identified with the tracker frames and the geometric errors in one solve:
// positions only (also as two series seen by a deliberately moved tracker),
// and 6-D poses with the rows weighted by their residual levels.
#include <gtest/gtest.h>

#include <cstdio>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "ur10_series_a.hpp"
#include "real_data.hpp"

namespace {

using namespace kinegen;
using kinegen::testing::sensor_pose;
using kinegen::testing::two_series;
using kinegen::testing::ur10_series_a;

// Held-out position RMS of a calibration in sensor frames, the held-out rows
// taken in the first series' frame.
double held_out_rms(const Robot& robot, const SeriesCalibration& c, const Measurements& held) {
  return position_errors(robot, c.arm.errors, to_world(held, c.frames[0].world_from_sensor), c.arm.joint_terms).rms;
}

void print_selection(const char* what, const SeriesCalibration& c, double held) {
  for (const auto& t : c.arm.term_selection) {
    std::printf("  %s: terms %-22s cross-validated RMS %.4f mm%s\n", what, t.name.c_str(), t.cv_rms, t.chosen ? " (kept)" : "");
  }
  std::printf("%s: held-out RMS %.4f mm\n", what, held);
}

// The move of the second series' tracker, as recovered: frame 1 relative to frame 0.
double recovered_move_error(const SeriesCalibration& c, const Eigen::Isometry3d& moved) {
  const Eigen::Isometry3d recovered = c.frames[0].world_from_sensor.inverse() * c.frames[1].world_from_sensor;
  return (recovered.translation() - moved.inverse().translation()).norm();
}

// The fit rows as two series, the second seen by a tracker deliberately moved
// (a quarter turn about a tilted axis, 4 m away): the same goal, and the move recovered. The terms are the set
// the one series' cross-validation chose (the selection itself is the test above; here the frames are).
void expect_two_series_meet_the_goal(const kinegen::testing::Ur10SeriesA& d, const SeriesCalibration& one) {
  CalibrationOptions options;
  for (const auto& t : one.arm.term_selection) {
    if (t.chosen) options.terms = joint_term_set_from_string(t.name).value();
  }
  ASSERT_NE(options.terms, JointTermSet::Auto);
  const Eigen::Isometry3d moved = sensor_pose(M_PI / 2, {0.2, 1, 0.4}, {4000, -1500, 300});
  const SeriesCalibration two = calibrate_with_sensor_frames(*d.robot, two_series(d.fit, moved), options);
  const double held_two = held_out_rms(*d.robot, two, d.held);
  std::printf("  as two series, the second tracker moved, terms %s: held-out RMS %.4f mm\n", to_string(options.terms), held_two);
  EXPECT_LT(held_two, 0.42);
  EXPECT_LT(recovered_move_error(two, moved), 0.5);
}

TEST(RealArmTerms, Ur10SeriesAPositionsMeetTheGoal) {
  const auto d = ur10_series_a("ipa_ur10_position.yaml");
  KINEGEN_REQUIRE_REAL_DATA(d, "../shared/data/realdata");
  const Robot& robot = *d->robot;
  const double geometric = held_out_rms(robot, calibrate_with_sensor_frames(robot, {d->fit}, {}), d->held);
  CalibrationOptions options;
  options.terms = JointTermSet::Auto;
  const SeriesCalibration c = calibrate_with_sensor_frames(robot, {d->fit}, options);
  const double with_terms = held_out_rms(robot, c, d->held);
  print_selection("UR10 Series A, positions", c, with_terms);
  std::printf("  geometric only: %.4f mm\n", geometric);
  EXPECT_FALSE(c.arm.joint_terms.empty());
  EXPECT_LT(with_terms, 0.42);  // the "Real arms" issue's goal
  EXPECT_LT(with_terms, 0.97 * geometric);

  expect_two_series_meet_the_goal(*d, c);
}

TEST(RealArmTerms, Ur10SeriesAPosesWithEstimatedWeightsMeetTheGoal) {
  const auto d = ur10_series_a("ipa_ur10_pose.yaml");
  KINEGEN_REQUIRE_REAL_DATA(d, "../shared/data/realdata");
  const Robot& robot = *d->robot;
  ASSERT_EQ(d->fit.kind, Measurement::Pose);
  CalibrationOptions options;
  options.terms = JointTermSet::Auto;
  options.pose_weights = PoseWeights::Estimated;
  const SeriesCalibration c = calibrate_with_sensor_frames(robot, {d->fit}, options);
  const double held = held_out_rms(robot, c, d->held);
  print_selection("UR10 Series A, 6-D", c, held);
  std::printf("  rows weighted by residual levels %.4g mm and %.4g rad per coordinate\n", c.arm.estimated_position_sigma,
              c.arm.estimated_rotation_sigma);
  // The levels are the fit's own residuals: position about a quarter mm, rotation about half a mrad.
  EXPECT_GT(c.arm.estimated_position_sigma, 0.1);
  EXPECT_LT(c.arm.estimated_position_sigma, 0.4);
  EXPECT_GT(c.arm.estimated_rotation_sigma, 1e-4);
  EXPECT_LT(c.arm.estimated_rotation_sigma, 2e-3);
  EXPECT_LT(held, 0.42);
  // The moved tracker's second series is the positions test's (the 6-D frames of several series: SensorFrames.*).
}

}  // namespace
