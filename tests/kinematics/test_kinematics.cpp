// Every compiled-in robot (robots/ and tests/robots/): generated code against
// the numeric reference, central differences, ceres::Jet, the batch path and KDL.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kinegen/compiled_robots_extra.hpp>
#include <kinegen/compiled_robots_main.hpp>
#include <fstream>
#include <random>

#include "generated_robot_test.hpp"
#include "jet_pose.hpp"
#include "kdl_chain.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/io/robot_file.hpp"

namespace {

using kinegen::ChainModel;

template <class G>
using GeneratedRobot = kinegen::testing::GeneratedRobotTest<G>;

using AllRobots = ::testing::Types<KINEGEN_ROBOT_TYPES_main, KINEGEN_ROBOT_TYPES_extra>;
TYPED_TEST_SUITE(GeneratedRobot, AllRobots);

using kinegen::to_isometry;

TYPED_TEST(GeneratedRobot, ModelMatchesGeneratedConstants) {
  ASSERT_EQ(this->model.dof(), TypeParam::kDof);
  for (int i = 0; i < TypeParam::kDof; ++i) {
    EXPECT_EQ(TypeParam::kJointTypes[i], this->model.joints[i].type);
    EXPECT_EQ(TypeParam::kLowerLimits[i], this->model.joints[i].lower);
    EXPECT_EQ(TypeParam::kUpperLimits[i], this->model.joints[i].upper);
  }
}

TYPED_TEST(GeneratedRobot, FkAndFramesMatchNumericReference) {
  for (const auto& q : this->samples(2000, 11)) {
    const Eigen::Isometry3d reference = kinegen::numeric::fk(this->model, q);
    const auto pose = TypeParam::fk(q);
    ASSERT_LE((pose.translation - reference.translation()).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
    ASSERT_LE((pose.rotation - reference.linear()).cwiseAbs().maxCoeff(), 1e-12);
    const auto frames = TypeParam::frames(q);
    const auto reference_frames = kinegen::numeric::frames(this->model, q);
    ASSERT_EQ(frames.size(), reference_frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      ASSERT_LE((frames[i].translation - reference_frames[i].translation()).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
      ASSERT_LE((frames[i].rotation - reference_frames[i].linear()).cwiseAbs().maxCoeff(), 1e-12);
    }
    // The tool pose is the last link frame times the tool transform.
    ASSERT_LE(((to_isometry(frames.back()) * this->model.tool).matrix() - to_isometry(pose).matrix()).cwiseAbs().maxCoeff(),
              1e-12 * this->reach);
  }
}

TYPED_TEST(GeneratedRobot, JacobianMatchesNumericReference) {
  for (const auto& q : this->samples(2000, 12)) {
    const Eigen::MatrixXd reference = kinegen::numeric::jacobian(this->model, q);
    const Eigen::MatrixXd J = TypeParam::jacobian(q);
    ASSERT_LE((J - reference).topRows(3).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
    ASSERT_LE((J - reference).bottomRows(3).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TYPED_TEST(GeneratedRobot, JacobianMatchesCentralDifferencesOfFk) {
  for (const auto& q : this->samples(200, 13)) {
    const Eigen::MatrixXd J = TypeParam::jacobian(q);
    for (int i = 0; i < TypeParam::kDof; ++i) {
      const double h = 1e-6 * (this->model.joints[i].type == kinegen::JointType::Prismatic ? this->reach : 1.0);
      auto plus = q, minus = q;
      plus[i] += h;
      minus[i] -= h;
      const auto a = TypeParam::fk(plus), b = TypeParam::fk(minus), c = TypeParam::fk(q);
      const Eigen::Vector3d linear = (a.translation - b.translation) / (2 * h);
      // Angular velocity from dR/dq R^T = [w]x.
      const Eigen::Matrix3d W = (a.rotation - b.rotation) / (2 * h) * c.rotation.transpose();
      const Eigen::Vector3d angular(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
      const double column_scale = this->model.joints[i].type == kinegen::JointType::Prismatic ? 1.0 : this->reach;
      ASSERT_LE((J.col(i).head<3>() - linear).norm(), 1e-6 * column_scale) << "joint " << i + 1;
      ASSERT_LE((J.col(i).tail<3>() - angular / 2).norm(), 1e-6) << "joint " << i + 1;
    }
  }
}

TYPED_TEST(GeneratedRobot, JetDerivativesEqualJacobian) {
  using Jet = ceres::Jet<double, TypeParam::kDof>;
  for (const auto& q : this->samples(200, 14)) {
    typename TypeParam::template JointVector<Jet> qj;
    for (int i = 0; i < TypeParam::kDof; ++i) qj[i] = Jet(q[i], i);
    const kinegen::Pose<Jet> pose = TypeParam::fk(qj);
    const Eigen::MatrixXd J = TypeParam::jacobian(q);
    for (int i = 0; i < TypeParam::kDof; ++i) {
      Eigen::Vector3d linear, angular;
      Eigen::Matrix3d W;
      kinegen::testing::jet_twist(pose, i, linear, angular, &W);
      ASSERT_LE((J.col(i).head<3>() - linear).cwiseAbs().maxCoeff(), 1e-12 * this->reach) << "joint " << i + 1;
      ASSERT_LE((J.col(i).tail<3>() - angular).cwiseAbs().maxCoeff(), 1e-12) << "joint " << i + 1;
      ASSERT_LE((W + W.transpose()).cwiseAbs().maxCoeff(), 1e-12);  // dR R^T is skew-symmetric
    }
  }
}

TYPED_TEST(GeneratedRobot, BatchPathEqualsScalarPath) {
  constexpr int W = kinegen::kNativeBatchWidth;
  using B = kinegen::Batch<W>;
  const auto qs = this->samples(W * 50, 15);
  for (std::size_t start = 0; start < qs.size(); start += W) {
    typename TypeParam::template JointVector<B> qb;
    for (int i = 0; i < TypeParam::kDof; ++i)
      for (int lane = 0; lane < W; ++lane) qb[i].lane(lane) = qs[start + lane][i];
    const auto pose = TypeParam::fk(qb);
    const auto J = TypeParam::jacobian(qb);
    for (int lane = 0; lane < W; ++lane) {
      const auto scalar = TypeParam::fk(qs[start + lane]);
      const auto Js = TypeParam::jacobian(qs[start + lane]);
      for (int r = 0; r < 3; ++r) {
        ASSERT_NEAR(pose.translation[r][lane], scalar.translation[r], 1e-14 * this->reach);
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(pose.rotation(r, c)[lane], scalar.rotation(r, c), 1e-14);
      }
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < TypeParam::kDof; ++c) ASSERT_NEAR(J(r, c)[lane], Js(r, c), 1e-14 * (r < 3 ? this->reach : 1.0));
    }
  }
}

// KDL built independently: from the DH table (Frame::DH), or for a URDF robot
// by kdl_parser from the same file.
TYPED_TEST(GeneratedRobot, AgreesWithKdlBuiltFromTheSourceFile) {
  if (this->model.errors.size()) {
    GTEST_SKIP() << "calibrated arm: its chain is no longer the DH table (checked against the numeric reference)";
  }
  const KDL::Chain chain = kinegen::testing::kdl_reference_chain(this->model);
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), TypeParam::kDof);
  KDL::ChainFkSolverPos_recursive fk_solver(chain);
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::JntArray jq(TypeParam::kDof);
  KDL::Frame frame;
  KDL::Jacobian jac(TypeParam::kDof);
  for (const auto& q : this->samples(1000, 16)) {
    jq.data = q;
    ASSERT_GE(fk_solver.JntToCart(jq, frame), 0);
    ASSERT_GE(jac_solver.JntToJac(jq, jac), 0);
    const auto pose = TypeParam::fk(q);
    const Eigen::MatrixXd J = TypeParam::jacobian(q);
    for (int r = 0; r < 3; ++r) {
      ASSERT_NEAR(pose.translation[r], frame.p(r), 1e-12 * this->reach);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(pose.rotation(r, c), frame.M(r, c), 1e-12);
    }
    ASSERT_LE((J.topRows(3) - jac.data.topRows(3)).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
    ASSERT_LE((J.bottomRows(3) - jac.data.bottomRows(3)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// The runtime's choice of backend: a compiled-in robot's own file is answered by
// generated code, an edited copy by the numeric reference.
TEST(RobotBackend, CompiledInFileUsesGeneratedCodeAndEditedFileUsesNumeric) {
  const auto by_name = kinegen::load_robot("ta40");
  EXPECT_STREQ(by_name->backend(), "generated");
  const auto by_file = kinegen::load_robot(std::string(KINEGEN_SOURCE_DIR) + "/robots/ta40.yaml");
  EXPECT_STREQ(by_file->backend(), "generated");

  const std::string edited = std::string(::testing::TempDir()) + "/ta40_edited.yaml";
  std::string text = by_file->model().source_text;
  text.replace(text.find("a: 753"), 6, "a: 750");
  { std::ofstream(edited) << text; }
  const auto numeric = kinegen::load_robot(edited);
  EXPECT_STREQ(numeric->backend(), "numeric");
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  EXPECT_NEAR(by_name->fk(q).translation().x() - numeric->fk(q).translation().x(), 3.0, 1e-9);
  EXPECT_THROW(kinegen::load_robot("no_such_robot"), kinegen::UnknownRobot);
}

}  // namespace
