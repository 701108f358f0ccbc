// Generated code of calibrated files with joint terms (tests/generator/terms/,
// codegen/joint_terms.hpp): every function against the run-time robot with the
// same terms (with_joint_terms over the numeric reference), the Jacobian also
// against central differences of the generated fk, and ik() round trips,
// every solution on the target and the commanded configuration among them.
#include <gtest/gtest.h>

#include <kinegen/compiled_robots_terms.hpp>
#include <cmath>

#include "generated_robot_test.hpp"
#include "sample_count.hpp"
#include "kinegen/codegen/pose.hpp"
#include "kinegen/ik/check_ik.hpp"
#include "kinegen/kinematics/check.hpp"
#include "kinegen/kinematics/generated_robot.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace {

using kinegen::to_isometry;
using kinegen::testing::joint_distance;

template <class G>
class GeneratedJointTerms : public kinegen::testing::GeneratedRobotTest<G> {
 protected:
  const std::unique_ptr<kinegen::Robot> reference =
      kinegen::with_joint_terms(kinegen::numeric_robot(this->model), this->model.joint_terms);
};

using TermsRobots = ::testing::Types<KINEGEN_ROBOT_TYPES_terms>;
TYPED_TEST_SUITE(GeneratedJointTerms, TermsRobots);

double pose_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double reach) {
  return std::max((a.translation() - b.translation()).cwiseAbs().maxCoeff() / reach,
                  (a.linear() - b.linear()).cwiseAbs().maxCoeff());
}

// The terms are not negligible: the tool moves by far more than any tolerance below.
TYPED_TEST(GeneratedJointTerms, TheTermsMoveTheTool) {
  using G = TypeParam;
  static_assert(G::kJointTerms && !G::GeometricArm::kJointTerms);
  double largest = 0;
  for (const auto& q : this->samples(50, 3)) {
    const auto geometric = to_isometry(G::GeometricArm::template fk<double>(q));
    largest = std::max(largest, pose_difference(geometric, to_isometry(G::template fk<double>(q)), this->reach));
  }
  EXPECT_GT(largest, 1e-4);
}

// fk, frames, link transforms and the error Jacobian equal the run-time robot's
// (kinegen fk CAL) to 1e-12 of the reach; the Jacobian, whose run-time chain rule is a
// central difference, to 1e-10.
TYPED_TEST(GeneratedJointTerms, EveryFunctionEqualsTheRunTimeRobot) {
  using G = TypeParam;
  double fk = 0, frames = 0, links = 0, jacobian = 0, error_jacobian = 0;
  for (const auto& q : this->samples(kinegen::testing::sample_count(300), 11)) {
    const Eigen::VectorXd qd = q;
    fk = std::max(fk, pose_difference(to_isometry(G::template fk<double>(q)), this->reference->fk(qd), this->reach));
    const auto generated_frames = G::template frames<double>(q);
    const auto reference_frames = this->reference->frames(qd);
    for (int k = 0; k <= G::kDof; ++k) {
      frames = std::max(frames, pose_difference(to_isometry(generated_frames[k]), reference_frames[k], this->reach));
    }
    const auto generated_links = G::template link_transforms<double>(q);
    const auto reference_links = this->reference->link_transforms(qd);
    for (int k = 0; k < G::kDof; ++k) {
      links = std::max(links, pose_difference(to_isometry(generated_links[k]), reference_links[k], this->reach));
    }
    const Eigen::MatrixXd dJ = Eigen::MatrixXd(G::template jacobian<double>(q)) - this->reference->jacobian(qd);
    jacobian = std::max({jacobian, dJ.topRows(3).cwiseAbs().maxCoeff() / this->reach, dJ.bottomRows(3).cwiseAbs().maxCoeff()});
    const Eigen::MatrixXd dE = Eigen::MatrixXd(G::template error_jacobian_pose<double>(q)) - this->reference->error_jacobian(qd);
    error_jacobian =
        std::max({error_jacobian, dE.topRows(3).cwiseAbs().maxCoeff() / this->reach, dE.bottomRows(3).cwiseAbs().maxCoeff()});
  }
  EXPECT_LE(fk, 1e-12);
  EXPECT_LE(frames, 1e-12);
  EXPECT_LE(links, 1e-12);
  EXPECT_LE(jacobian, 1e-10);
  EXPECT_LE(error_jacobian, 1e-12);
}

// The generated Jacobian (analytic d delta / dq) against central differences of the generated fk.
TYPED_TEST(GeneratedJointTerms, JacobianIsTheDerivativeOfFk) {
  using G = TypeParam;
  double worst = 0;
  for (const auto& q : this->samples(kinegen::testing::sample_count(40), 5)) {
    const auto J = G::template jacobian<double>(q);
    const Eigen::Isometry3d T = to_isometry(G::template fk<double>(q));
    for (int j = 0; j < G::kDof; ++j) {
      auto plus = q, minus = q;
      const double h = 1e-6;
      plus[j] += h;
      minus[j] -= h;
      const Eigen::Isometry3d a = to_isometry(G::template fk<double>(plus)), b = to_isometry(G::template fk<double>(minus));
      const Eigen::Vector3d dp = (a.translation() - b.translation()) / (2 * h);
      const Eigen::Matrix3d W = (a.linear() - b.linear()) / (2 * h) * T.linear().transpose();
      const Eigen::Vector3d dw(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
      worst = std::max({worst, (J.col(j).template head<3>() - dp).cwiseAbs().maxCoeff() / this->reach,
                        (J.col(j).template tail<3>() - dw / 2).cwiseAbs().maxCoeff()});
    }
  }
  EXPECT_LE(worst, 1e-7);
}

// commanded_joints inverts q + delta(q), and the batch kernels (SIMD lanes) apply the terms too.
TYPED_TEST(GeneratedJointTerms, CommandedJointsAndBatchesAgree) {
  using G = TypeParam;
  const kinegen::GeneratedRobot<G> robot(this->model);
  const auto qs = this->samples(37, 8);
  for (const auto& q : qs) {
    typename G::template JointVector<double> back;
    ASSERT_TRUE(G::commanded_joints(G::template effective_joints<double>(q), back));
    EXPECT_LE((back - q).cwiseAbs().maxCoeff(), 1e-13);
  }
  std::vector<double> flat;
  for (const auto& q : qs) flat.insert(flat.end(), q.data(), q.data() + G::kDof);
  std::vector<double> poses(16 * qs.size()), jacobians(6 * G::kDof * qs.size());
  robot.fk_many(flat.data(), qs.size(), poses.data());
  robot.jacobian_many(flat.data(), qs.size(), jacobians.data());
  for (std::size_t k = 0; k < qs.size(); ++k) {
    const Eigen::Matrix4d T = to_isometry(G::template fk<double>(qs[k])).matrix();
    const Eigen::Matrix<double, 6, G::kDof> J = G::template jacobian<double>(qs[k]);
    EXPECT_LE((Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(poses.data() + 16 * k) - T).cwiseAbs().maxCoeff(),
              1e-12 * this->reach);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < G::kDof; ++c) EXPECT_NEAR(jacobians[6 * G::kDof * k + G::kDof * r + c], J(r, c), 1e-12 * this->reach);
    }
  }
}

// ik(): every solution reaches the target through the terms (generated fk and the
// run-time robot's), the count is the geometric arm's at that target (each geometric
// solution has one commanded one), and the commanded configuration is among them
// wherever the geometric arm's closed form finds the effective one (the general 6R
// elimination misses about 1 in 1000 near its singular cases, GeneratedIk.*).
TYPED_TEST(GeneratedJointTerms, IkSolvesTheArmWithItsTerms) {
  using G = TypeParam;
  static_assert(G::kAnalyticIk);
  int missed = 0, geometric_found = 0;
  double residual = 0;
  const int count = kinegen::testing::sample_count(400);
  for (const auto& q : this->samples(count, 21)) {
    const auto target = G::template fk<double>(q);
    const auto solutions = G::ik(target, q);
    const auto effective = G::template effective_joints<double>(q);
    const auto geometric = G::GeometricArm::ik(target, effective);
    EXPECT_EQ(solutions.count, geometric.count);
    bool found = false, found_geometric = false;
    for (const auto& s : geometric) found_geometric = found_geometric || joint_distance<G>(s.q, effective) < 1e-7;
    for (const auto& s : solutions) {
      residual = std::max(residual, pose_difference(this->reference->fk(s.q), to_isometry(target), this->reach));
      EXPECT_LE(s.position_residual, 1e-9 * this->reach);
      found = found || joint_distance<G>(s.q, q) < 1e-7;
    }
    geometric_found += found_geometric;
    missed += found_geometric && !found;
  }
  EXPECT_LE(residual, 1e-9);
  EXPECT_EQ(missed, 0);
  EXPECT_GE(geometric_found, 0.99 * count);
}

// `kinegen check`'s checks (check_against_reference, check_ik) pass on the generated code.
TYPED_TEST(GeneratedJointTerms, CheckAgainstTheReferencePasses) {
  const kinegen::GeneratedRobot<TypeParam> robot(this->model);
  const kinegen::CheckReport report = kinegen::check_against_reference(robot, kinegen::testing::sample_count(100), 4);
  for (const auto& f : report.functions)
    EXPECT_TRUE(f.pass) << f.function << " " << f.max_rel_length << " " << f.max_abs_unitless;
  const kinegen::FunctionAgreement ik = kinegen::check_ik(robot, kinegen::testing::sample_count(100), 4);
  EXPECT_TRUE(ik.pass) << ik.note << " missed " << ik.missed << " mismatches " << ik.mismatches << " " << ik.max_rel_length;
}

}  // namespace
