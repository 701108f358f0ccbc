// Calibration levels and masks (issue 41): --parameters registration |
// joint-offsets | geometric | LIST and --fix, on simulated arms whose true
// errors are hidden from the solver; the registration baseline a calibration
// stores for validate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

bool contains(const std::vector<int>& v, int c) { return std::find(v.begin(), v.end(), c) != v.end(); }

std::vector<Eigen::VectorXd> random_poses(const ChainModel& model, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < n; ++k) qs.push_back(random_configuration(model, rng));
  return qs;
}

Measurements measure(const Robot& robot, const Eigen::VectorXd& truth, const std::vector<Eigen::VectorXd>& qs, double noise,
                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  SimulationOptions o;
  o.noise = noise;
  return simulate_measurements(robot, truth, qs, o, rng);
}

// 60 rows of an arm with drawn errors in every frame (seed: the errors; seed + 1, + 2: the poses, the noise).
Measurements drawn_campaign(const Robot& robot, std::uint64_t seed) {
  const ChainModel& model = robot.model();
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd truth = draw_errors(model, 5e-4 * model.reach(), 0.15 * M_PI / 180, rng);
  return measure(robot, truth, random_poses(model, 60, seed + 1), 1e-5, seed + 2);
}

// The true arm of the joint-offsets level: a base, a tool point and a zero offset per joint.
Eigen::VectorXd offsets_base_and_tool(const ChainModel& model, double offset, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd drawn = draw_errors(model, 5e-4 * model.reach(), 0.2 * M_PI / 180, rng);
  Eigen::VectorXd truth = Eigen::VectorXd::Zero(drawn.size());
  for (int c : registration_parameters(model, Measurement::Position)) truth[c] = drawn[c];
  for (const auto& p : joint_offset_parameters(model)) truth[p->index] += offset;
  return truth;
}

// Each joint's offset parameter moves the arm exactly as the joint's own zero
// would: DH tables (E_{i-1}'s r), modified DH with a prismatic joint, URDF joints.
TEST(ParameterLevels, EachJointsZeroOffsetIsOneExactParameter) {
  const std::string src = KINEGEN_SOURCE_DIR;
  for (const std::string name : {std::string("ur5"), std::string("ta40"), src + "/tests/robots/abb_irb120.urdf",
                                 src + "/tests/robots/mdh_prismatic.yaml", src + "/tests/robots/mobile_arm.urdf"}) {
    const auto robot = load_robot(name);
    const ChainModel& model = robot->model();
    const auto offsets = joint_offset_parameters(model);
    ASSERT_EQ(static_cast<int>(offsets.size()), model.dof());
    std::mt19937_64 rng(5);
    for (int i = 0; i < model.dof(); ++i) {
      ASSERT_TRUE(offsets[i]) << name << " joint " << i + 1;
      const double v = model.joints[i].type == JointType::Revolute ? 0.03 : 0.01 * model.reach();
      const Eigen::VectorXd q = random_configuration(model, rng);
      Eigen::VectorXd eps = Eigen::VectorXd::Zero(error_parameter_count(model.dof())), moved = q;
      eps[offsets[i]->index] = v;
      moved[i] += offsets[i]->sign * v;
      const double d = (robot->fk_errors(q, eps).matrix() - robot->fk(moved).matrix()).cwiseAbs().maxCoeff();
      EXPECT_LT(d, 1e-12 * std::max(1.0, model.reach()))
          << name << " joint " << i + 1 << " " << error_parameter_name(offsets[i]->index);
    }
  }
}

// Data with offset errors only (and a base and tool): the joint-offsets level
// reaches the noise and the true arm; the registration level cannot.
TEST(ParameterLevels, JointOffsetLevelOnOffsetErrorsReachesTheNoise) {
  const auto robot = load_robot("ur5");
  const ChainModel& model = robot->model();
  const Eigen::VectorXd truth = offsets_base_and_tool(model, 2e-3, 1);
  const double noise = 1e-5 * model.reach();
  const Measurements m = measure(*robot, truth, random_poses(model, 80, 2), noise, 3);
  CalibrationOptions o;
  o.parameters = ParameterLevel::JointOffsets;
  const CalibrationResult r = calibrate(*robot, m, o);
  EXPECT_EQ(r.choice.level, "joint-offsets");
  // At the noise: as low as the full model's fit of the same rows (which has more parameters), give or take 10 %.
  const CalibrationResult full = calibrate(*robot, m, CalibrationOptions{});
  EXPECT_LT(r.rms_after, 1.1 * full.rms_after);
  EXPECT_LT(r.rms_after, 1.3 * std::sqrt(3.0) * noise);
  for (int c = 0; c < r.errors.size(); ++c) {
    if (!contains(r.identifiability.kept, c)) EXPECT_EQ(r.errors[c], 0) << error_parameter_name(c);
  }
  double held = 0;
  const auto qs = random_poses(model, 50, 9);
  for (const auto& q : qs)
    held += (robot->fk_errors(q, r.errors).translation() - robot->fk_errors(q, truth).translation()).squaredNorm();
  EXPECT_LT(std::sqrt(held / qs.size()), 2 * noise);
  o.parameters = ParameterLevel::Registration;
  const CalibrationResult registered = calibrate(*robot, m, o);
  EXPECT_GT(registered.rms_after, 20 * noise);
  std::printf(
      "ur5, offsets 2 mrad, noise %.3g: joint-offsets %.4g (%zu parameters), geometric %.4g (%zu), registration %.4g (%zu)\n",
      noise, r.rms_after, r.identifiability.kept.size(), full.rms_after, full.identifiability.kept.size(), registered.rms_after,
      registered.identifiability.kept.size());
}

// The registration level fits the base and the tool point alone: the written
// file leaves every joint at nominal; geometric stores this baseline too.
TEST(ParameterLevels, RegistrationLevelLeavesTheJointsAtNominal) {
  const auto robot = load_robot("ur5");
  const ChainModel& model = robot->model();
  const Measurements m = drawn_campaign(*robot, 4);
  CalibrationOptions o;
  o.parameters = ParameterLevel::Registration;
  const CalibrationResult r = calibrate(*robot, m, o);
  const std::vector<int> registration = registration_parameters(model, Measurement::Position);
  for (int c : r.identifiability.kept) EXPECT_TRUE(contains(registration, c)) << error_parameter_name(c);
  const ChainModel written = parse_robot_text(calibrated_robot_text(model, r.errors, {}, "test", r.registration), "cal.yaml");
  ASSERT_EQ(written.errors.size(), r.errors.size());
  for (int c = 0; c < written.errors.size(); ++c) {
    if (!contains(registration, c)) EXPECT_EQ(written.errors[c], 0) << error_parameter_name(c);
  }
  EXPECT_GT(written.errors.norm(), 0);
  // The full model's calibration stores the same registration, fitted on its own rows.
  const CalibrationResult full = calibrate(*robot, m, CalibrationOptions{});
  ASSERT_EQ(full.registration.size(), r.errors.size());
  EXPECT_LT((full.registration - r.errors).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(full.rms_after, r.rms_after);
  const auto stored =
      registration_of(parse_robot_text(calibrated_robot_text(model, full.errors, {}, "test", full.registration), "cal.yaml"));
  ASSERT_TRUE(stored && stored->size() == full.registration.size());
  EXPECT_LT((*stored - full.registration).cwiseAbs().maxCoeff(), 1e-12);
}

// --fix holds a parameter at its start value: it is not solved for, its
// elimination says why, and the analysis lists it among what the set cannot reach.
TEST(ParameterLevels, FixHoldsParametersAtTheirStartValues) {
  const auto robot = load_robot("ur5");
  const Measurements m = drawn_campaign(*robot, 7);
  const CalibrationResult free = calibrate(*robot, m, CalibrationOptions{});
  ASSERT_GE(free.identifiability.kept.size(), 3u);
  const int a = free.identifiability.kept[1], b = free.identifiability.kept[2];
  CalibrationOptions o;
  o.fixed = {error_parameter_name(a), error_parameter_name(b)};
  const CalibrationResult r = calibrate(*robot, m, o);
  EXPECT_EQ(r.errors[a], 0);
  EXPECT_EQ(r.errors[b], 0);
  EXPECT_NE(free.errors[a], 0);
  EXPECT_EQ(r.identifiability.parameters[a].rule, "fixed");
  EXPECT_EQ(r.identifiability.kept.size(), free.identifiability.kept.size() - 2);
  EXPECT_TRUE(contains(r.choice.unreached, a) && contains(r.choice.unreached, b));
  EXPECT_EQ(r.choice.identifiable_in_full, static_cast<int>(free.identifiability.kept.size()));
  EXPECT_GT(r.rms_after, free.rms_after);
  // A list: the named parameters alone.
  CalibrationOptions list;
  list.parameters = ParameterLevel::List;
  list.parameter_names = {"eps_x0", "eps_y0", "eps_z0"};
  const CalibrationResult x = calibrate(*robot, m, list);
  EXPECT_EQ(x.identifiability.kept, (std::vector<int>{0, 1, 2}));
}

TEST(ParameterLevels, NamesAndLevelsAreChecked) {
  const auto robot = load_robot("ur5");
  const ChainModel& model = robot->model();
  CalibrationOptions o;
  std::string why;
  o.parameters = ParameterLevel::List;
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.find("parameters: a list names at least one"), std::string::npos) << why;
  o.parameter_names = {"eps_x1", "eps_q2"};
  EXPECT_FALSE(o.validate(&why));
  EXPECT_NE(why.find("parameters: 'eps_q2' is not an error parameter"), std::string::npos) << why;
  o.parameter_names = {"eps_x7"};  // a 6-joint arm has E_0 .. E_6
  EXPECT_TRUE(o.validate(&why)) << why;
  try {
    parameter_choice(model, Measurement::Position, o);
    ADD_FAILURE() << "eps_x7 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameters: 'eps_x7' is not an error parameter of ur5 (eps_x0 to eps_s6"), std::string::npos)
        << e.what();
  }
  CalibrationOptions fix;
  fix.fixed = {"x1"};
  EXPECT_FALSE(fix.validate(&why));
  EXPECT_EQ(why.rfind("fix: 'x1'", 0), 0u) << why;
  CalibrationOptions cameras;
  cameras.parameters = ParameterLevel::Registration;
  EXPECT_TRUE(cameras.validate(&why, CalibrationKind::Instrument));
  EXPECT_FALSE(cameras.validate(&why, CalibrationKind::Cameras));
  EXPECT_NE(why.find("a camera calibration has no registration level"), std::string::npos) << why;
  for (ParameterLevel l :
       {ParameterLevel::Registration, ParameterLevel::JointOffsets, ParameterLevel::Geometric, ParameterLevel::List}) {
    EXPECT_EQ(parameter_level_from_string(to_string(l)), l);
  }
  EXPECT_FALSE(parameter_level_from_string("offsets"));
}

}  // namespace
