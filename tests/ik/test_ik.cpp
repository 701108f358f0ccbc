// Inverse kinematics: analytic round trips, numeric IK, calibrated IK.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/registry/registry.hpp"
#include "sample_count.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/codegen/polynomial.hpp"

namespace {

double angle_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const kinegen::ChainModel& m) {
  double worst = 0;
  for (int i = 0; i < a.size(); ++i) {
    const double d = a[i] - b[i];
    worst = std::max(worst, m.joints[i].type == kinegen::JointType::Revolute ? std::abs(std::remainder(d, 2 * M_PI)) : std::abs(d));
  }
  return worst;
}

// Coefficients of (x - r0)(x - r1)... times `lead`, lowest degree first.
std::array<double, 5> from_roots(const std::vector<double>& roots, double lead = 1) {
  std::array<double, 5> c{lead, 0, 0, 0, 0};
  for (std::size_t k = 0; k < roots.size(); ++k) {
    for (std::size_t i = k + 1; i > 0; --i) c[i] = c[i - 1] - roots[k] * c[i];
    c[0] = -roots[k] * c[0];
  }
  return c;
}

bool has_root(const std::array<double, 4>& found, int count, double root, double tolerance) {
  for (int i = 0; i < count; ++i) {
    if (std::abs(found[i] - root) <= tolerance * (1 + std::abs(root))) return true;
  }
  return false;
}

TEST(Polynomial, FindsEveryRealRootOfRandomPolynomials) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> value(-5, 5);
  for (int trial = 0; trial < 20000; ++trial) {
    const int degree = 1 + trial % 4;
    std::vector<double> roots;
    for (int k = 0; k < degree; ++k) roots.push_back(value(rng));
    const std::array<double, 5> c = from_roots(roots, value(rng));
    std::array<double, 4> found;
    const int n = kinegen::real_roots(c, found);
    ASSERT_LE(n, degree);
    for (double r : roots) {
      // Close roots are ill-conditioned: the accuracy is sqrt(eps) relative to their gap.
      double gap = INFINITY;
      for (double o : roots)
        if (o != r) gap = std::min(gap, std::abs(o - r));
      if (gap < 1e-3) continue;
      ASSERT_TRUE(has_root(found, n, r, 1e-9)) << "trial " << trial << " root " << r;
    }
  }
}

TEST(Polynomial, ComplexPairsDoubleRootsAndDegreeDrops) {
  std::array<double, 4> found;
  // (x^2 + 1)(x - 2)(x + 0.5): two real roots.
  std::array<double, 5> c = from_roots({2, -0.5});
  const std::array<double, 5> complex_pair{c[0], c[1], c[2] + c[0], c[3] + c[1], c[2]};
  int n = kinegen::real_roots(complex_pair, found);
  EXPECT_EQ(n, 2);
  EXPECT_TRUE(has_root(found, n, 2, 1e-12));
  EXPECT_TRUE(has_root(found, n, -0.5, 1e-12));
  // (x - 1)^2 (x + 2)(x - 3): the double root is found.
  n = kinegen::real_roots(from_roots({1, 1, -2, 3}), found);
  EXPECT_TRUE(has_root(found, n, 1, 1e-7));
  EXPECT_TRUE(has_root(found, n, -2, 1e-12));
  EXPECT_TRUE(has_root(found, n, 3, 1e-12));
  // x^4 + 1: none.
  EXPECT_EQ(kinegen::real_roots({1, 0, 0, 0, 1}, found), 0);
  // A vanishing leading coefficient: the cubic's roots.
  c = from_roots({0.5, -1.5, 4});
  c[4] = 1e-14 * c[3];
  n = kinegen::real_roots(c, found);
  EXPECT_EQ(n, 3);
  EXPECT_TRUE(has_root(found, n, 4, 1e-9));
  // Biquadratic (x^2 - 4)(x^2 - 9) and the zero polynomial.
  n = kinegen::real_roots({36, 0, -13, 0, 1}, found);
  EXPECT_EQ(n, 4);
  EXPECT_TRUE(has_root(found, n, -3, 1e-12));
  EXPECT_EQ(kinegen::real_roots({0, 0, 0, 0, 0}, found), 0);
}

class AnalyticIk : public ::testing::TestWithParam<std::string> {};

TEST_P(AnalyticIk, RoundTripRecoversTheConfiguration) {
  const auto robot = kinegen::load_robot(GetParam());
  const auto& model = robot->model();
  std::string why;
  const auto ik = kinegen::SphericalWristIk::derive(model, &why);
  ASSERT_TRUE(ik.has_value()) << why;
  std::mt19937_64 rng(42);
  const int samples = kinegen::testing::sample_count(100000);
  int nonsingular = 0, recovered = 0, solutions = 0;
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
    const Eigen::Isometry3d target = robot->fk(q);
    const kinegen::IkResult r = ik->solve(*robot, target, {});
    for (const auto& s : r.solutions) {
      ASSERT_LE(s.position_residual, 1e-9 * model.reach());
      ASSERT_LE(s.rotation_residual, 1e-9);
    }
    solutions += static_cast<int>(r.solutions.size());
    const Eigen::VectorXd sv = kinegen::linalg::singular_values(robot->jacobian(q));
    if (sv[5] < 1e-6 * sv[0]) continue;  // singular configurations are not counted
    ++nonsingular;
    for (const auto& s : r.solutions) {
      if (angle_distance(s.q, q, model) < 1e-6) {
        ++recovered;
        break;
      }
    }
  }
  EXPECT_GE(recovered, 0.9999 * nonsingular) << recovered << " of " << nonsingular;
  RecordProperty("mean_solutions", std::to_string(static_cast<double>(solutions) / samples));
}

INSTANTIATE_TEST_SUITE_P(SphericalWrist, AnalyticIk, ::testing::Values("ta40", "puma560", "stanford"));

TEST(AnalyticIk, EightSolutionsForAGenericPuma560Pose) {
  const auto robot = kinegen::load_robot("puma560");
  Eigen::VectorXd q(6);
  q << 0.3, -0.4, 0.5, 0.6, 0.7, 0.8;
  const auto r = kinegen::solve_ik(*robot, robot->fk(q), {});
  EXPECT_EQ(r.method, kinegen::IkSolveMethod::Analytic);
  EXPECT_EQ(r.solutions.size(), 8u);
}

TEST(AnalyticIk, RefusesArmsWithoutASphericalWrist) {
  std::string why;
  EXPECT_FALSE(kinegen::SphericalWristIk::derive(kinegen::load_robot("ur5")->model(), &why));
  EXPECT_NE(why.find("spherical wrist"), std::string::npos) << why;
  EXPECT_FALSE(kinegen::SphericalWristIk::derive(kinegen::load_robot("panda")->model(), &why));
  EXPECT_NE(why.find("6 joints"), std::string::npos) << why;
}

TEST(AnalyticIk, WristSingularityKeepsJoint4) {
  const auto robot = kinegen::load_robot("ta40");
  Eigen::VectorXd q(6);
  q << 0.4, 0.3, -0.8, 0.9, 0.0, -0.5;  // joint 5 at 0: joints 4 and 6 aligned
  kinegen::IkOptions options;
  Eigen::VectorXd current = q;
  current[3] = 0.25;
  options.current = current;
  const auto r = kinegen::solve_ik(*robot, robot->fk(q), options);
  ASSERT_TRUE(r.reachable);
  bool kept = false;
  for (const auto& s : r.solutions) {
    if (s.wrist_singular && std::abs(s.q[3] - 0.25) < 1e-9) kept = true;
  }
  EXPECT_TRUE(kept);
}

class NumericIk : public ::testing::TestWithParam<std::string> {};

TEST_P(NumericIk, SolvesReachableTargetsFromRandomStarts) {
  const auto robot = kinegen::load_robot(GetParam());
  const auto& model = robot->model();
  std::mt19937_64 rng(7);
  const int samples = 300;  // not fewer under ASan: 99 % of 300 allows 3 misses, of 30 none
  int solved = 0;
  for (int k = 0; k < samples; ++k) {
    const Eigen::Isometry3d target = robot->fk(kinegen::random_configuration(model, rng));
    kinegen::IkOptions options;
    options.seed = k;
    const auto r = kinegen::numeric_ik(*robot, target, options);
    if (r.reachable) ++solved;
    for (const auto& s : r.solutions) {
      ASSERT_LE(s.position_residual, 1e-9 * model.reach());
      ASSERT_TRUE(s.within_limits);
    }
  }
  EXPECT_GE(solved, 0.99 * samples) << solved << " of " << samples;
}

INSTANTIATE_TEST_SUITE_P(EveryArm, NumericIk, ::testing::Values("ta40", "puma560", "ur5", "panda", "stanford"));

TEST(Ik, UnreachableTargetReportsDistance) {
  const auto robot = kinegen::load_robot("ta40");
  const Eigen::Isometry3d far = kinegen::target_from_point(Eigen::Vector3d(5000, 0, 0), Eigen::Vector3d::UnitX());
  const auto r = kinegen::solve_ik(*robot, far, {});
  EXPECT_FALSE(r.reachable);
  // The distance to the nearest tool position the arm reaches, found here another
  // way: the closest of 2000 random configurations, then steepest descent of
  // |p(q) - target|^2 along J^T (clamped to the limits, step halved on failure).
  const kinegen::ChainModel& model = robot->model();
  std::mt19937_64 rng(3);
  const Eigen::Vector3d t = far.translation();
  auto distance = [&](const Eigen::VectorXd& q) { return (robot->fk(q).translation() - t).norm(); };
  Eigen::VectorXd q = kinegen::random_configuration(model, rng);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::VectorXd c = kinegen::random_configuration(model, rng);
    if (distance(c) < distance(q)) q = c;
  }
  double step = 1e-7;
  for (int k = 0; k < 3000 && step > 1e-16; ++k) {
    const Eigen::VectorXd g = robot->jacobian(q).topRows(3).transpose() * (robot->fk(q).translation() - t);
    Eigen::VectorXd trial = q - step * g;
    for (int i = 0; i < model.dof(); ++i) trial[i] = std::clamp(trial[i], model.joints[i].lower, model.joints[i].upper);
    if (distance(trial) < distance(q)) {
      q = trial;
      step *= 1.5;
    } else {
      step /= 2;
    }
  }
  EXPECT_GT(r.distance_outside, 5000 - model.reach());  // no tool position is farther from the base than the reach
  EXPECT_NEAR(r.distance_outside, distance(q), 1e-4 * model.reach()) << "descent: " << distance(q);
}

TEST(Ik, PositionOnlyTargets) {
  const auto robot = kinegen::load_robot("ta40");
  kinegen::IkOptions options;
  options.position_only = true;
  const Eigen::Isometry3d target = kinegen::target_from_point(Eigen::Vector3d(900, 300, -400), Eigen::Vector3d::UnitZ());
  const auto r = kinegen::solve_ik(*robot, target, options);
  ASSERT_TRUE(r.reachable);
  EXPECT_LE(r.solutions[0].position_residual, 1e-9 * robot->model().reach());
  EXPECT_LE((target.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(Ik, CalibratedArmReachesTheTargetNominalMisses) {
  const auto robot = kinegen::load_robot("ta40");
  const auto& model = robot->model();
  std::mt19937_64 rng(3);
  const Eigen::VectorXd truth = kinegen::draw_errors(model, 1.0, 0.15 * M_PI / 180, rng);
  double nominal_miss = 0;
  int tested = 0;
  for (int k = 0; k < 200 && tested < 100; ++k) {
    const Eigen::VectorXd q0 = kinegen::random_configuration(model, rng);
    // Near a singularity (e.g. the arm stretched out) a target of the nominal arm
    // can lie outside the erroneous arm's workspace: not a failure of IK.
    Eigen::MatrixXd J = robot->jacobian(q0);
    J.topRows(3) /= model.reach();
    const Eigen::VectorXd sv = kinegen::linalg::singular_values(J);
    if (sv[5] < 1e-2 * sv[0]) continue;
    ++tested;
    const Eigen::Isometry3d target = robot->fk(q0);
    const auto nominal = kinegen::solve_ik(*robot, target, {});
    ASSERT_TRUE(nominal.reachable);
    const auto calibrated = kinegen::refine_for_errors(*robot, truth, target, nominal, {});
    ASSERT_TRUE(calibrated.reachable) << "target " << k;
    for (const auto& s : calibrated.solutions) {
      EXPECT_LE((robot->fk_errors(s.q, truth).translation() - target.translation()).norm(), 1e-9);  // mm
    }
    nominal_miss =
        std::max(nominal_miss, (robot->fk_errors(nominal.solutions[0].q, truth).translation() - target.translation()).norm());
  }
  EXPECT_EQ(tested, 100);
  EXPECT_GT(nominal_miss, 1.0);  // mm: the nominal IK misses the real arm by millimetres
  std::printf("calibrated IK: 100 targets within 1e-9 mm on the erroneous arm; nominal IK misses by up to %.2f mm\n", nominal_miss);
}

TEST(Ik, ChooserPrefersLimitsElbowUpAndCurrent) {
  const auto robot = kinegen::load_robot("ta40");
  Eigen::VectorXd q(6);
  q << 0.5, 0.4, -0.9, 0.3, 0.8, -0.2;
  const auto r = kinegen::solve_ik(*robot, robot->fk(q), {});
  const int k = kinegen::choose_solution(robot->model(), r, q);
  ASSERT_GE(k, 0);
  EXPECT_LT(angle_distance(r.solutions[k].q, q, robot->model()), 1e-6);
}

}  // namespace
