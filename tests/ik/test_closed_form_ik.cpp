// Closed-form IK beyond the spherical wrist (ClosedFormIk, FreeJointIk):
// three parallel axes (UR family and a UR-like arm), the general 6R
// elimination (random arms, skew6, a published 16-solution example), the chain
// seen from the tool, and 7-joint arms with a free joint.
#include <gtest/gtest.h>

#include <random>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/core/chain_views.hpp"
#include "kinegen/ik/closed_form.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"
#include "kinegen/registry/registry.hpp"
#include "sample_count.hpp"

namespace {

using kinegen::ChainModel;

// Robots of robots/ by name (compiled in), test arms by their file in tests/robots/.
std::unique_ptr<kinegen::Robot> robot_named(const std::string& name) {
  for (const char* file : {"skew6.yaml", "ur_like.yaml", "wam.yaml", "sixteen_solutions.yaml", "skew_urdf.urdf"}) {
    if (std::string(file).rfind(name + ".", 0) == 0)
      return kinegen::load_robot(KINEGEN_SOURCE_DIR "/tests/robots/" + std::string(file));
  }
  return kinegen::load_robot(name);
}

double angle_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double d = 0;
  for (int i = 0; i < a.size(); ++i) d = std::max(d, std::abs(std::remainder(a[i] - b[i], 2 * M_PI)));
  return d;
}

bool contains(const kinegen::IkResult& r, const Eigen::VectorXd& q, double tolerance = 1e-6) {
  for (const auto& s : r.solutions) {
    if (angle_distance(s.q, q) < tolerance) return true;
  }
  return false;
}

bool singular(const kinegen::Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::VectorXd sv = kinegen::linalg::singular_values(robot.jacobian(q));
  return sv[sv.size() - 1] < 1e-6 * sv[0];
}

struct RoundTrips {
  int nonsingular = 0, recovered = 0, most = 0, analytic = 0;
};

// Random configurations in the limits: the original among the solutions, every solution on the target.
RoundTrips round_trips(const kinegen::Robot& robot, const kinegen::ClosedFormIk& ik, int samples, std::uint64_t seed) {
  const ChainModel& model = robot.model();
  std::mt19937_64 rng(seed);
  RoundTrips t;
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
    const kinegen::IkResult r = ik.solve(robot, robot.fk(q), {});
    if (r.method == kinegen::IkSolveMethod::Analytic) ++t.analytic;
    t.most = std::max(t.most, static_cast<int>(r.solutions.size()));
    for (const auto& s : r.solutions) {
      EXPECT_LE(s.position_residual, 1e-9 * model.reach());
      EXPECT_LE(s.rotation_residual, 1e-9);
    }
    if (singular(robot, q)) continue;
    ++t.nonsingular;
    if (contains(r, q)) ++t.recovered;
  }
  return t;
}

// A numeric search from many random starts finds nothing the closed form lacks.
void numeric_finds_nothing_more(const kinegen::Robot& robot, const kinegen::ClosedFormIk& ik, int targets) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < targets; ++k) {
    const Eigen::Isometry3d target = robot.fk(kinegen::random_configuration(robot.model(), rng));
    const kinegen::IkResult closed = ik.solve(robot, target, {});
    kinegen::IkOptions many;
    many.seeds = 150;
    many.seed = k + 1;
    for (const auto& s : kinegen::numeric_ik(robot, target, many).solutions) {
      EXPECT_TRUE(contains(closed, s.q, 1e-5)) << "target " << k << ": numeric found " << s.q.transpose();
    }
  }
}

class ParallelAxes : public ::testing::TestWithParam<std::string> {};

TEST_P(ParallelAxes, RoundTripsRecoverTheConfigurationWithUpToEightSolutions) {
  const auto robot = robot_named(GetParam());
  std::string why;
  const auto ik = kinegen::ClosedFormIk::derive(robot->model(), &why);
  ASSERT_TRUE(ik.has_value()) << why;
  EXPECT_EQ(ik->method().name, "three parallel axes");
  // 20 000 here; the generated ik() of the same arms runs 100 000 (tests/generator/test_generated_ik.cpp).
  const RoundTrips t = round_trips(*robot, *ik, kinegen::testing::sample_count(20000), 42);
  EXPECT_GE(t.recovered, 0.9999 * t.nonsingular) << t.recovered << " of " << t.nonsingular;
  RecordProperty("recovered", t.recovered);
  RecordProperty("nonsingular", t.nonsingular);
  EXPECT_EQ(t.most, 8);
  numeric_finds_nothing_more(*robot, *ik, 20);
}

INSTANTIATE_TEST_SUITE_P(UrFamily, ParallelAxes, ::testing::Values("ur5", "ur5e", "ur_like"));

TEST(ParallelAxes, EightSolutionsForAGenericUr5PoseThroughSolveIk) {
  const auto robot = robot_named("ur5");
  Eigen::VectorXd q(6);
  q << 0.3, -1.1, 1.2, -0.7, 1.1, 0.4;
  const auto r = kinegen::solve_ik(*robot, robot->fk(q), {});
  EXPECT_EQ(r.method, kinegen::IkSolveMethod::Analytic);
  EXPECT_EQ(r.structure, "three parallel axes");
  EXPECT_EQ(r.solutions.size(), 8u);
  EXPECT_TRUE(contains(r, q));
}

TEST(ClosedForm, TheChainSeenFromTheToolGivesTheSameClosedForms) {
  // A Puma turned around has its spherical "wrist" at the base, a UR5 turned
  // around its parallel axes at 3, 4, 5: both are found, and solve the original chain.
  for (const char* name : {"puma560", "ur5"}) {
    const auto original = robot_named(name);
    const ChainModel reversed = kinegen::reversed_chain(original->model());
    const auto robot = kinegen::numeric_robot(reversed);
    std::string why;
    const auto ik = kinegen::ClosedFormIk::derive(reversed, &why);
    ASSERT_TRUE(ik.has_value()) << why;
    EXPECT_NE(ik->method().detail.find("from the tool"), std::string::npos) << ik->method().detail;
    const RoundTrips t = round_trips(*robot, *ik, kinegen::testing::sample_count(2000), 8);
    EXPECT_GE(t.recovered, 0.9999 * t.nonsingular) << name << ": " << t.recovered << " of " << t.nonsingular;
  }
}

// A random 6R arm: standard DH with every a, d, alpha and offset drawn.
ChainModel random_arm(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> length(-0.5, 0.5), angle(-M_PI, M_PI);
  ChainModel m;
  m.name = "random";
  for (int i = 0; i < 6; ++i) {
    kinegen::Joint j;
    j.offset = angle(rng);
    j.after = kinegen::translation(length(rng), 0, length(rng)) * kinegen::rot_x(angle(rng));
    j.lower = -M_PI;
    j.upper = M_PI;
    m.joints.push_back(j);
  }
  return m;
}

TEST(General6R, RandomArmsAndSkew6RecoverTheConfiguration) {
  std::mt19937_64 rng(2026);
  RoundTrips all;
  for (int arm = 0; arm < 20; ++arm) {
    const ChainModel model = random_arm(rng);
    const auto robot = kinegen::numeric_robot(model);
    std::string why;
    const auto ik = kinegen::ClosedFormIk::derive(model, &why);
    ASSERT_TRUE(ik.has_value()) << "arm " << arm << ": " << why;
    ASSERT_EQ(ik->method().name, "general 6R");
    const RoundTrips t = round_trips(*robot, *ik, kinegen::testing::sample_count(500), arm);
    all.nonsingular += t.nonsingular;
    all.recovered += t.recovered;
    all.analytic += t.analytic;
    EXPECT_LE(t.most, 16);
  }
  EXPECT_GE(all.recovered, 0.999 * all.nonsingular) << all.recovered << " of " << all.nonsingular;
  RecordProperty("random_arms_recovered", all.recovered);
  RecordProperty("random_arms_nonsingular", all.nonsingular);
  const auto skew6 = robot_named("skew6");
  const auto ik = kinegen::ClosedFormIk::derive(skew6->model(), nullptr);
  ASSERT_TRUE(ik.has_value());
  const RoundTrips t = round_trips(*skew6, *ik, kinegen::testing::sample_count(10000), 6);
  EXPECT_GE(t.recovered, 0.999 * t.nonsingular) << t.recovered << " of " << t.nonsingular;
  RecordProperty("skew6_recovered", t.recovered);
  RecordProperty("skew6_nonsingular", t.nonsingular);
  EXPECT_LE(t.most, 16);
  numeric_finds_nothing_more(*skew6, *ik, 20);
}

// Manocha and Canny (1994), Table III: the 16 real solutions (degrees) of
// their example pose for the arm of Table I (tests/robots/sixteen_solutions.yaml).
constexpr double kSixteen[16][6] = {
    {-96.28, -6.27, 179.96, 38.48, 52.55, -39.40},      {-120.78, 172.33, -179.07, 31.33, -146.71, 142.82},
    {88.67, -176.72, -176.72, -63.24, 157.19, 140.43},  {113.84, 5.30, -177.74, -55.92, -62.98, -43.37},
    {-178.12, 108.19, -147.73, -5.69, -164.67, 179.58}, {168.32, -103.89, 146.60, -17.24, -171.87, 98.16},
    {-12.94, -105.09, -114.97, 3.02, 7.41, -79.42},     {2.51, 108.07, 112.04, -10.52, 0.00, -0.10},
    {2.51, 108.07, -67.95, -169.47, 179.99, 179.89},    {-12.94, -105.09, 65.02, 176.97, 172.58, 100.57},
    {168.32, -103.89, -33.39, -162.75, -8.12, -81.83},  {-178.12, 108.19, 32.26, -174.30, -15.32, -0.41},
    {88.67, -176.72, 3.27, -116.75, 22.80, -39.56},     {-96.28, -6.27, -0.03, 141.51, 127.44, 140.59},
    {-120.78, 172.33, 0.92, 148.66, -33.28, -37.17},    {113.84, 5.30, 2.25, -124.07, -117.01, 136.62}};

TEST(General6R, ReproducesManochaCannysSixteenSolutions) {
  const auto robot = robot_named("sixteen_solutions");
  // The paper prints the pose to 4 digits; the pose of its first solution is that pose to 4e-4.
  Eigen::VectorXd first(6);
  for (int i = 0; i < 6; ++i) first[i] = kSixteen[0][i] * M_PI / 180;
  const Eigen::Isometry3d target = robot->fk(first);
  const Eigen::Vector3d printed(-1.1401, 0, 0);
  EXPECT_LT((target.translation() - printed).norm(), 1e-3);
  EXPECT_NEAR(target.linear()(0, 0), -0.7601, 1e-3);
  const auto r = kinegen::solve_ik(*robot, target, {});
  EXPECT_EQ(r.structure, "general 6R");
  ASSERT_EQ(r.solutions.size(), 16u);
  // Each published solution matches one found (the table rounds to 0.01 degree).
  for (const auto& row : kSixteen) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = row[i] * M_PI / 180;
    EXPECT_TRUE(contains(r, q, 0.1 * M_PI / 180)) << "Table III row " << (&row - kSixteen) + 1;
  }
}

TEST(ClosedForm, ChoosesTheMostSpecificMethodAndSaysWhy) {
  const auto method = [](const std::string& name) {
    const auto robot = robot_named(name);
    std::string why;
    const auto ik = kinegen::ClosedFormIk::derive(robot->model(), &why);
    return ik ? ik->method() : kinegen::IkMethod{"none", why, "", 0};
  };
  EXPECT_EQ(method("ta40").name, "spherical wrist");
  EXPECT_EQ(method("stanford").name, "spherical wrist");
  EXPECT_EQ(method("ur5").name, "three parallel axes");
  EXPECT_NE(method("ur5").passed.find("joint axes 4, 5 and 6 do not meet"), std::string::npos);
  EXPECT_EQ(method("skew6").name, "general 6R");
  EXPECT_EQ(method("skew6").max_solutions, 16);
  const kinegen::IkMethod prismatic = method("skew_urdf");  // prismatic joint 3, no spherical wrist
  EXPECT_EQ(prismatic.name, "none");
  EXPECT_NE(prismatic.detail.find("joint 3 is prismatic"), std::string::npos) << prismatic.detail;
  EXPECT_EQ(method("panda").name, "none");
}

class FreeJoint : public ::testing::TestWithParam<std::string> {};

TEST_P(FreeJoint, RoundTripsAtTheConfigurationsFreeValue) {
  const auto robot = robot_named(GetParam());
  const ChainModel& model = robot->model();
  std::string why;
  const auto ik = kinegen::FreeJointIk::derive(model, -1, &why);
  ASSERT_TRUE(ik.has_value()) << why;
  std::mt19937_64 rng(17);
  int nonsingular = 0, recovered = 0;
  for (int k = 0; k < kinegen::testing::sample_count(2000); ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
    const auto r = ik->solve(*robot, robot->fk(q), q[ik->free_joint()], {});
    for (const auto& s : r.solutions) {
      EXPECT_LE(s.position_residual, 1e-9 * model.reach());
      EXPECT_LE(s.rotation_residual, 1e-9);
      EXPECT_EQ(s.q[ik->free_joint()], q[ik->free_joint()]);
    }
    if (singular(*robot, q)) continue;
    ++nonsingular;
    if (contains(r, q)) ++recovered;
  }
  EXPECT_GE(recovered, 0.999 * nonsingular) << recovered << " of " << nonsingular;
  RecordProperty("recovered", recovered);
  RecordProperty("nonsingular", nonsingular);
  RecordProperty("free_joint", ik->free_joint() + 1);
  RecordProperty("method", ik->method().name);
}

INSTANTIATE_TEST_SUITE_P(SevenJoints, FreeJoint, ::testing::Values("panda", "wam"));

TEST(FreeJoint, ChoosesAJointThatLeavesASphericalWristAndHonoursADeclaredOne) {
  const auto panda = robot_named("panda");
  const auto chosen = kinegen::FreeJointIk::derive(panda->model(), -1, nullptr);
  ASSERT_TRUE(chosen.has_value());
  EXPECT_EQ(chosen->method().name, "spherical wrist");  // joint 7 held: axes 1, 2, 3 meet
  const auto wam = kinegen::FreeJointIk::derive(robot_named("wam")->model(), -1, nullptr);
  ASSERT_TRUE(wam.has_value());
  EXPECT_EQ(wam->method().name, "spherical wrist");
  const auto third = kinegen::FreeJointIk::derive(panda->model(), 2, nullptr);
  ASSERT_TRUE(third.has_value());
  EXPECT_EQ(third->free_joint(), 2);
  EXPECT_EQ(third->method().name, "general 6R");
  std::string why;
  EXPECT_FALSE(kinegen::FreeJointIk::derive(robot_named("ur5")->model(), -1, &why).has_value());
  EXPECT_NE(why.find("7 joints"), std::string::npos);
}

TEST(General6R, ASingularPencilIsDetectedAndTheChainFromTheToolTakesOver) {
  // Panda with joint 3 held: the elimination pairing joints 3-5 against 1-2
  // is singular for every target (axes meet), the reversed pairing is not.
  const ChainModel held = kinegen::with_joint_fixed(robot_named("panda")->model(), 2, 0.4);
  const auto general = kinegen::find_general_6r(*kinegen::axis_chain(held, nullptr), nullptr);
  ASSERT_TRUE(general.has_value());
  std::mt19937_64 rng(4);
  const Eigen::VectorXd q = kinegen::random_configuration(held, rng);
  const Eigen::Isometry3d target = general->chain.pose(general->chain.angles(q));
  const char* why = "";
  int candidates = 0;
  EXPECT_FALSE(kinegen::closed_form::general_6r_solve(
      *general, kinegen::closed_form::general_6r_right(general->chain, target), target, [&](const auto&) { ++candidates; }, &why));
  EXPECT_EQ(candidates, 0);
  EXPECT_NE(std::string(why).find("singular for every joint 3"), std::string::npos) << why;
  const auto ik = kinegen::ClosedFormIk::derive(held, nullptr);
  ASSERT_TRUE(ik.has_value());
  EXPECT_EQ(ik->method().name, "general 6R");
  EXPECT_NE(ik->method().detail.find("from the tool"), std::string::npos);
  const auto robot = kinegen::numeric_robot(held);
  const RoundTrips t = round_trips(*robot, *ik, kinegen::testing::sample_count(2000), 12);
  EXPECT_GE(t.recovered, 0.999 * t.nonsingular) << t.recovered << " of " << t.nonsingular;
}

TEST(FreeJoint, ScanFindsTheConfigurationAndTheNearestSolution) {
  const auto robot = robot_named("panda");
  const ChainModel& model = robot->model();
  const auto ik = kinegen::FreeJointIk::derive(model, -1, nullptr);
  ASSERT_TRUE(ik.has_value());
  std::mt19937_64 rng(23);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
    kinegen::IkOptions options;
    options.current = q;
    const auto scan = ik->scan(*robot, robot->fk(q), 64, options);
    ASSERT_EQ(scan.free_values.size(), 64u);
    ASSERT_EQ(scan.sample_of.size(), scan.solutions.size());
    ASSERT_GE(scan.nearest, 0);
    // The nearest solution lies within one sample step of q's free value (the
    // scan is the free joint's whole range), and close to q in every joint.
    const double step = scan.free_values[1] - scan.free_values[0];
    const auto& nearest = scan.solutions[scan.nearest];
    EXPECT_LE(std::abs(nearest.q[ik->free_joint()] - q[ik->free_joint()]), step);
    EXPECT_TRUE(nearest.within_limits);
    for (const auto& s : scan.solutions) {
      EXPECT_LE(s.position_residual, 1e-9 * model.reach());
      EXPECT_EQ(s.q[ik->free_joint()], scan.free_values[scan.sample_of[&s - scan.solutions.data()]]);
    }
  }
}

}  // namespace
