// Calibration without an instrument, simulated with a known truth: a ball on
// the tool held in two sockets 50 mm apart (MUKCa's tool), 30 planned
// configurations each, with 0.02 mm of play; judged on two other socket
// placements anywhere in reach (random configurations there).
#include <gtest/gtest.h>

#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"
#include "simulated_sockets.hpp"

namespace {

using namespace kinegen;
using kinegen::testing::add_sockets;

class FixedPoints : public ::testing::TestWithParam<const char*> {};

TEST_P(FixedPoints, TwoSocketsFiftyMillimetresApartCalibrateTheArm) {
  const auto robot = load_robot(GetParam());
  const ChainModel& model = robot->model();
  const double mm = model.length_unit == LengthUnit::Millimetre ? 1 : 1e-3, play = 0.02 * mm;
  std::mt19937_64 rng(11);
  const Eigen::VectorXd truth = draw_errors(model, 5e-4 * model.reach(), 0.15 * M_PI / 180, rng);
  PointContacts fit, held_out;
  add_sockets(model, truth, "s", 30, play, true, rng, fit);  // planned: kinegen plan-poses --points
  add_sockets(model, truth, "a", 30, play, false, rng, held_out);
  add_sockets(model, truth, "b", 30, play, false, rng, held_out);
  const std::vector<KnownDistance> distance = {{"s0", "s1", 50 * mm}};
  // Least squares and the relevance prior (the CLI's default) alike.
  for (Prior prior : {Prior::None, Prior::Relevance}) {
    CalibrationOptions options;
    options.prior = prior;
    const PointCalibration c = calibrate_with_fixed_points(*robot, fit, distance, options);
    ASSERT_TRUE(c.arm.converged()) << c.arm.warnings.front();
    std::printf("%s, prior %s:\n", GetParam(), to_string(prior));
    // E_0 and whatever a rigid motion of the sockets imitates are not identified.
    for (int i = 0; i < kErrorsPerFrame; ++i) {
      EXPECT_FALSE(c.arm.identifiability.parameters[i].kept);
      EXPECT_FALSE(c.arm.identifiability.parameters[i].explanation.empty());
    }
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(truth.size());
    const std::vector<KnownDistance> held_distances = {{"a0", "a1", 50 * mm}, {"b0", "b1", 50 * mm}};
    const PointEvaluation before = evaluate_points(*robot, zero, held_out, held_distances);
    const PointEvaluation after = evaluate_points(*robot, c.arm.errors, held_out, held_distances);
    for (std::size_t p = 0; p < after.points.size(); ++p) {
      std::printf("%s held-out socket %s: spread %.4f -> %.4f mm\n", GetParam(), after.points[p].name.c_str(),
                  before.points[p].spread_rms / mm, after.points[p].spread_rms / mm);
      EXPECT_LE(after.points[p].spread_rms, 2 * play) << after.points[p].name;
    }
    for (std::size_t d = 0; d < after.distances.size(); ++d) {
      std::printf("%s held-out distance %s-%s: error %.4f -> %.4f mm\n", GetParam(), after.distances[d].a.c_str(),
                  after.distances[d].b.c_str(), before.distances[d].error / mm, after.distances[d].error / mm);
      EXPECT_LT(std::abs(after.distances[d].error), 2 * play);
    }
    std::printf("%s fit spread %.4f -> %.4f mm, %zu of %zu parameters identified\n", GetParam(), c.arm.rms_before / mm,
                c.arm.rms_after / mm, c.arm.identifiability.kept.size(), truth.size());
    EXPECT_LT(c.arm.rms_after, 1.5 * play);
    if (prior == Prior::Relevance) {
      EXPECT_EQ(c.arm.prior, Prior::Relevance);
      EXPECT_EQ(c.arm.prior_parameters, c.arm.identifiability.kept.size());
      EXPECT_GT(c.arm.effective_parameters, 0.5 * c.arm.prior_parameters);
      EXPECT_LE(c.arm.effective_parameters, c.arm.prior_parameters + 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, FixedPoints, ::testing::Values("ta40", "panda"));

// Known distances and robot files the contacts contradict (issue 38): a
// distance out of scale with the arm, one pair given twice, distances that
// disagree with each other, another arm's robot file. Each refused with what
// was expected and what was given.
TEST(FixedPoints, RefusesWhatTheContactsContradict) {
  const auto robot = load_robot("panda");
  const ChainModel& model = robot->model();
  std::mt19937_64 rng(5);
  const Eigen::VectorXd truth = draw_errors(model, 5e-4 * model.reach(), 0.15 * M_PI / 180, rng);
  PointContacts contacts;
  add_sockets(model, truth, "s", 20, 2e-5, true, rng, contacts);
  auto refusal = [&](const Robot& arm, const std::vector<KnownDistance>& d) {
    try {
      calibrate_with_fixed_points(arm, contacts, d, {});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string metres = refusal(*robot, {{"s0", "s1", 50}});  // mm for a robot file in metres
  EXPECT_NE(metres.find("expected a distance within 5 times that"), std::string::npos) << metres;
  EXPECT_NE(metres.find("(1000 times: mm for a robot file in m?)"), std::string::npos) << metres;
  EXPECT_NE(metres.find("twice its reach"), std::string::npos) << metres;
  const std::string folded = refusal(*robot, {{"s0", "s1", 1e-9}});
  // The sockets' nominal distance (about 0.05 m) depends on the build's rounding (the sampled contacts): not its digits.
  EXPECT_NE(folded.find("--distance s0,s1,1e-09: the nominal arm puts s0 and s1 0.0"), std::string::npos) << folded;
  EXPECT_NE(folded.find("expected a distance within 5 times that"), std::string::npos) << folded;
  const std::string twice = refusal(*robot, {{"s0", "s1", 0.05}, {"s1", "s0", 0.06}});
  EXPECT_NE(twice.find("the pair s0-s1 already has a distance (s0,s1,0.05)"), std::string::npos) << twice;
  EXPECT_EQ(refusal(*robot, {{"s0", "s1", 0.05}}), "accepted");
  // Two placements of the same 50 mm tool, one said to be 55 mm: no scale of the arm fits both.
  add_sockets(model, truth, "r", 20, 2e-5, true, rng, contacts);
  const std::string disagree = refusal(*robot, {{"s0", "s1", 0.05}, {"r0", "r1", 0.055}});
  EXPECT_NE(disagree.find("the fit is worse than the nominal arm"), std::string::npos) << disagree;
  // Another arm's robot file: the Panda with its fourth axis turned by 90 degrees. (A link 0.2 m longer is
  // not another arm: a length error acts linearly, and the calibration finds it.)
  ChainModel other = model;
  other.joints[3].before.linear() =
      other.joints[3].before.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).matrix();
  const std::string wrong = refusal(*numeric_robot(other), {{"s0", "s1", 0.05}, {"r0", "r1", 0.05}});
  EXPECT_NE(wrong.find("the robot file does not fit these contacts"), std::string::npos) << wrong;
}

TEST(FixedPoints, WithoutADistanceTheScaleIsNotIdentified) {
  const ChainModel model = load_robot("panda")->model();
  const IdentifiabilityReport with = analyze_point_identifiability(model, sample_point_layout(model, 2, 20, {{0, 1}}));
  const IdentifiabilityReport without = analyze_point_identifiability(model, sample_point_layout(model, 2, 20, {}));
  EXPECT_EQ(without.kept.size() + 1, with.kept.size());
  int scale = 0;
  for (const ErrorParameter& p : without.parameters) scale += p.explanation.find("scale") != std::string::npos;
  EXPECT_EQ(scale, 1);
}

TEST(FixedPoints, RefusesWhatCannotBeSolved) {
  const auto robot = load_robot("panda");
  std::mt19937_64 rng(3);
  PointContacts few;
  few.names = {"p", "q"};
  for (int k = 0; k < 6; ++k) few.q.push_back(random_configuration(robot->model(), rng)), few.point.push_back(k % 2);
  EXPECT_THROW(calibrate_with_fixed_points(*robot, few, {{"p", "zz", 0.05}}, {}), std::invalid_argument);
  try {
    calibrate_with_fixed_points(*robot, few, {}, {});
    ADD_FAILURE() << "6 contacts accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than the"), std::string::npos) << e.what();
  }
}

}  // namespace
