// IkSolver: built once per robot; degenerate arms (every target has a family
// of solutions) told by the Jacobian's generic rank and solved within the limits.
#include <gtest/gtest.h>

#include <random>

#include "kinegen/ik/ik.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

std::shared_ptr<const Robot> test_arm(const std::string& name) {
  return load_robot(std::string(KINEGEN_SOURCE_DIR) + "/tests/ik/files/" + name + ".yaml");
}

Eigen::Isometry3d pose(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = xyz;
  return T;
}

TEST(IkSolver, ArmsOfEveryStructureHaveTheFullGenericRank) {
  for (const char* name : {"ta40", "ur5", "puma560", "stanford", "panda"}) {
    const auto robot = load_robot(name);
    const IkSolver solver(*robot);
    EXPECT_EQ(solver.jacobian_rank(), std::min(robot->model().dof(), 6)) << name;
    EXPECT_EQ(solver.position_rank(), 3) << name;
    EXPECT_EQ(solver.family_dimension(false), 0) << name;
    EXPECT_EQ(solver.family_dimension(true), 0) << name;
  }
}

TEST(IkSolver, AnArmOfZeroLengthLinksIsDegenerateAndSolvedWithinItsLimits) {
  const auto robot = test_arm("zero6");
  const IkSolver solver(*robot);
  EXPECT_EQ(solver.jacobian_rank(), 3);
  EXPECT_EQ(solver.position_rank(), 0);
  EXPECT_EQ(solver.family_dimension(false), 3);
  const Eigen::Isometry3d target = pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.2, 0.3));
  const IkResult result = solver.solve(target, {});
  EXPECT_EQ(result.family_dimension, 3);
  EXPECT_NE(result.note.find("3-dimensional family"), std::string::npos) << result.note;
  ASSERT_GE(result.solutions.size(), 5u);  // samples of the family, not 2 of its points
  for (const IkSolution& s : result.solutions) {
    EXPECT_TRUE(s.within_limits) << s.q.transpose();
    EXPECT_LE(s.rotation_residual, 1e-9);
    EXPECT_LE((robot->fk(s.q).linear() - target.linear()).norm(), 1e-8);
  }
  EXPECT_TRUE(result.solutions[choose_solution(robot->model(), result, std::nullopt)].within_limits);
  // A position the arm cannot leave (its only point) and one it cannot reach.
  EXPECT_TRUE(solver.solve(target, IkOptions{.position_only = true}).reachable);
  const IkResult away = solver.solve(pose(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::Zero()), {});
  EXPECT_FALSE(away.reachable);
  EXPECT_NEAR(away.distance_outside, 0.1, 1e-6);
}

TEST(IkSolver, TwoCoincidentAxesLeaveAOneDimensionalFamily) {
  const auto robot = test_arm("coincident12");
  const IkSolver solver(*robot);
  EXPECT_EQ(solver.jacobian_rank(), 5);
  EXPECT_EQ(solver.family_dimension(false), 1);
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, -0.4, 0.5, 0.6, 0.7, -0.8).finished();
  const IkResult result = solver.solve(robot->fk(q), {});
  EXPECT_EQ(result.family_dimension, 1);
  ASSERT_TRUE(result.reachable);
  for (const IkSolution& s : result.solutions) {
    EXPECT_LE(s.position_residual, 1e-9 * robot->model().reach());
    EXPECT_TRUE(s.within_limits);
  }
  EXPECT_GE(result.solutions.size(), 2u);  // samples along the family
}

TEST(IkSolver, OneSolverGivesWhatSolveIkGivesForEveryTarget) {
  std::mt19937_64 rng(5);
  for (const char* name : {"ta40", "ur5", "panda"}) {
    const auto robot = load_robot(name);
    const IkSolver solver(*robot);
    IkOptions options;
    if (robot->model().dof() == 7) options.free_value = 0.4;
    for (int k = 0; k < 20; ++k) {
      Eigen::VectorXd q = random_configuration(robot->model(), rng);
      if (options.free_value) q[robot->model().ik_free_joint >= 0 ? robot->model().ik_free_joint : 6] = *options.free_value;
      const Eigen::Isometry3d target = robot->fk(q);
      const IkResult once = solver.solve(target, options), each = solve_ik(*robot, target, options);
      ASSERT_EQ(once.solutions.size(), each.solutions.size()) << name;
      for (std::size_t s = 0; s < once.solutions.size(); ++s) EXPECT_EQ(once.solutions[s].q, each.solutions[s].q) << name;
      EXPECT_EQ(once.method, each.method);
    }
  }
}

TEST(IkSolver, AFreeJointOnADegenerateArmIsRefused) {
  const auto robot = test_arm("zero6");
  IkOptions options;
  options.free_value = 0.1;
  EXPECT_THROW(IkSolver(*robot).solve(Eigen::Isometry3d::Identity(), options), std::invalid_argument);
}

}  // namespace
