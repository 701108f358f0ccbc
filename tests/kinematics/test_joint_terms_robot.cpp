// with_joint_terms (kinematics/joint_terms.hpp): a robot whose joints move to
// q + delta(q) (compliance under gravity and first harmonics). Its FK is the
// numeric reference's at the effective joints, its Jacobian the derivative of
// that FK, and every IK path (the generated analytic IK, the run-time closed
// form, the numeric search) returns commanded joints that reach the target.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "kinegen/codegen/so3.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

// A TA-40 that sags (about 1 mrad at full reach) and has gear eccentricity (0.1 mrad).
kinegen::JointTerms sag_and_eccentricity(int n) {
  kinegen::JointTerms t;
  t.compliance = Eigen::VectorXd::Constant(n, 2e-7);
  t.sine = Eigen::VectorXd::Constant(n, 1e-4);
  t.cosine = Eigen::VectorXd::LinSpaced(n, -1e-4, 1e-4);
  return t;
}

double joint_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).unaryExpr([](double d) { return std::abs(std::remainder(d, 2 * M_PI)); }).maxCoeff();
}

TEST(JointTermsRobot, EvaluatesAtTheEffectiveJointsWithTheirDerivative) {
  const auto robot = kinegen::with_joint_terms(kinegen::load_robot("ta40"), sag_and_eccentricity(6));
  const kinegen::ChainModel& model = robot->model();
  ASSERT_FALSE(model.joint_terms.empty());
  std::mt19937_64 rng(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
    const Eigen::VectorXd effective = kinegen::effective_joints(model, model.joint_terms, q);
    EXPECT_GT((effective - q).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_LT((robot->fk(q).matrix() - kinegen::numeric::fk(model, effective).matrix()).cwiseAbs().maxCoeff(),
              1e-12 * model.reach());
    const Eigen::MatrixXd J = robot->jacobian(q);
    for (int j = 0; j < model.dof(); ++j) {
      Eigen::VectorXd plus = q, minus = q;
      plus[j] += 1e-5;
      minus[j] -= 1e-5;
      const Eigen::Matrix<double, 6, 1> d = kinegen::pose_error(robot->fk(minus), robot->fk(plus)) / 2e-5;
      EXPECT_LT((J.col(j) - d).norm(), 1e-6 * model.reach()) << "joint " << j + 1;
    }
    const auto back = kinegen::commanded_joints(model, model.joint_terms, effective);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - q).cwiseAbs().maxCoeff(), 1e-13);
  }
}

// The generated analytic IK through the terms: every solution reaches the
// target, and the configuration that made it is among them.
TEST(JointTermsRobot, AnalyticIkReturnsCommandedJoints) {
  const auto robot = kinegen::with_joint_terms(kinegen::load_robot("ta40"), sag_and_eccentricity(6));
  const kinegen::ChainModel& model = robot->model();
  std::mt19937_64 rng(8);
  int recovered = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
    const Eigen::Isometry3d target = robot->fk(q);
    const auto solutions = robot->analytic_ik(target, q, 1e-9);
    ASSERT_TRUE(solutions.has_value());
    bool found = false;
    for (const auto& s : *solutions) {
      EXPECT_LE(s.position_residual, 1e-9 * model.reach());
      EXPECT_LE((robot->fk(s.q).translation() - target.translation()).norm(), 1e-9 * model.reach());
      found = found || joint_distance(s.q, q) < 1e-8;
    }
    recovered += found;
  }
  EXPECT_GE(recovered, 198);
}

// solve_ik on a robot file's model with terms and no generated code: the
// run-time closed form (candidates at the effective joints, Newton on the robot).
TEST(JointTermsRobot, SolveIkRecoversTheConfigurationWithoutGeneratedCode) {
  kinegen::ChainModel model = kinegen::load_robot("ur5")->model();
  const auto robot = kinegen::with_joint_terms(kinegen::numeric_robot(model), sag_and_eccentricity(6));
  std::mt19937_64 rng(12);
  int recovered = 0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(robot->model(), rng);
    const kinegen::IkResult r = kinegen::solve_ik(*robot, robot->fk(q), {});
    bool found = false;
    for (const auto& s : r.solutions) {
      EXPECT_LE(s.position_residual, 1e-9 * model.reach());
      found = found || joint_distance(s.q, q) < 1e-8;
    }
    recovered += found;
  }
  EXPECT_GE(recovered, 99);
}

TEST(JointTermsRobot, NoTermsGiveTheRobotBackAndWrongSizesAreRefused) {
  auto plain = kinegen::load_robot("ta40");
  const kinegen::Robot* address = plain.get();
  EXPECT_EQ(kinegen::with_joint_terms(std::move(plain), {}).get(), address);
  kinegen::JointTerms short_terms;
  short_terms.compliance = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(kinegen::with_joint_terms(kinegen::load_robot("ta40"), short_terms), std::invalid_argument);
}

}  // namespace

// Terms of about 0.03 rad (a UR5 that sags by degrees): the run-time closed form
// solves the geometric arm and maps every solution back (IkSolver); polishing its
// candidates on the arm with its terms missed 3 of 60 such targets. A 7-joint arm
// with a held free joint (ignored by the terms before: "unreachable") gets Newton
// steps on the arm with its terms from the geometric solutions at the held value
// and at the held value plus each solution's delta (58 of 60 targets from the
// first alone): every target the arm without terms recovers.
TEST(JointTermsRobot, LargeTermsAndAHeldFreeJointKeepTheirTargets) {
  kinegen::JointTerms large;
  large.compliance = (Eigen::VectorXd(6) << 0, 0.01, 0.01, 0.01, 0, 0).finished();
  large.sine = Eigen::VectorXd::Constant(6, 2e-3);
  kinegen::ChainModel ur5 = kinegen::load_robot("ur5")->model();
  const auto robot = kinegen::with_joint_terms(kinegen::numeric_robot(ur5), large);
  kinegen::JointTerms panda_terms = sag_and_eccentricity(7);
  panda_terms.compliance *= 5e3;  // metres: about 1 mrad
  const auto panda = kinegen::with_joint_terms(kinegen::numeric_robot(kinegen::load_robot("panda")->model()), panda_terms);
  std::mt19937_64 rng(12);
  int held_found = 0, geometric_found = 0;
  const auto geometric_panda = kinegen::numeric_robot(panda->model());
  for (int k = 0; k < 60; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(robot->model(), rng);
    const kinegen::IkResult r = kinegen::solve_ik(*robot, robot->fk(q), {});
    bool found = false;
    for (const auto& s : r.solutions) {
      EXPECT_LE(s.position_residual, 1e-9 * robot->model().reach());
      found = found || joint_distance(s.q, q) < 1e-7;
    }
    EXPECT_TRUE(found) << "target " << k << ": " << r.solutions.size() << " solutions, " << r.note;
    const Eigen::VectorXd p = kinegen::random_configuration(panda->model(), rng);
    kinegen::IkOptions held;
    held.free_value = p[2];
    held.free_joint = 2;
    const kinegen::IkResult f = kinegen::solve_ik(*panda, panda->fk(p), held);
    bool found_held = false;
    for (const auto& s : f.solutions) {
      EXPECT_NEAR(s.q[2], p[2], 1e-12);
      EXPECT_LE(s.position_residual, 1e-9 * panda->model().reach());
      found_held = found_held || joint_distance(s.q, p) < 1e-7;
    }
    held_found += found_held;
    // The same held joint on the arm without terms, at its own configuration p.
    const kinegen::IkResult g = kinegen::solve_ik(*geometric_panda, geometric_panda->fk(p), held);
    bool found_geometric = false;
    for (const auto& s : g.solutions) found_geometric = found_geometric || joint_distance(s.q, p) < 1e-7;
    geometric_found += found_geometric;
  }
  std::cout << "held free joint: configuration found for " << held_found << " of 60 targets with terms, " << geometric_found
            << " without\n";
  EXPECT_GE(held_found, geometric_found);
}
