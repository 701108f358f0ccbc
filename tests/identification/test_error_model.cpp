// The generated error model of every compiled-in robot: fk_errors, the error
// Jacobians and the reduced identification matrices.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <kinegen/compiled_robots_extra.hpp>
#include <kinegen/compiled_robots_main.hpp>
#include <random>

#include "generated_robot_test.hpp"
#include "jet_pose.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/io/robot_file.hpp"

namespace {

using kinegen::ChainModel;

template <class G>
class ErrorModel : public kinegen::testing::GeneratedRobotTest<G> {
 protected:
  using Eps = typename G::template ErrorVector<double>;
  using kinegen::testing::GeneratedRobotTest<G>::reach;
  // Errors of a large hydraulic arm: about 1e-3 of the reach and 0.2 degree.
  Eps random_errors(std::mt19937_64& rng, double scale = 1.0) const {
    std::normal_distribution<double> n(0, 1);
    Eps e;
    for (int i = 0; i < G::kErrorParameters; ++i) {
      e[i] = scale * n(rng) * (kinegen::is_rotation_parameter(i) ? 0.0035 : 1e-3 * reach);
    }
    return e;
  }
  static bool is_rotation(int index) { return kinegen::is_rotation_parameter(index); }
};

using AllRobots = ::testing::Types<KINEGEN_ROBOT_TYPES_main, KINEGEN_ROBOT_TYPES_extra>;
TYPED_TEST_SUITE(ErrorModel, AllRobots);

TYPED_TEST(ErrorModel, FkErrorsMatchesNumericReferenceAndFkAtZero) {
  std::mt19937_64 rng(21);
  for (const auto& q : this->samples(300, 22)) {
    const auto nominal = TypeParam::fk(q);
    const auto zero = TypeParam::fk_errors(q, TestFixture::Eps::Zero().eval());
    ASSERT_LE((zero.translation - nominal.translation).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
    ASSERT_LE((zero.rotation - nominal.rotation).cwiseAbs().maxCoeff(), 1e-12);
    const auto eps = this->random_errors(rng);
    const auto pose = TypeParam::fk_errors(q, eps);
    const Eigen::Isometry3d reference = kinegen::numeric::fk_errors(this->model, q, eps);
    ASSERT_LE((pose.translation - reference.translation()).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
    ASSERT_LE((pose.rotation - reference.linear()).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_LE((pose.rotation.transpose() * pose.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TYPED_TEST(ErrorModel, ErrorJacobianMatchesNumericReference) {
  for (const auto& q : this->samples(500, 23)) {
    const Eigen::MatrixXd J = TypeParam::error_jacobian_pose(q);
    const Eigen::MatrixXd reference = kinegen::numeric::error_jacobian(this->model, q);
    ASSERT_LE((J - reference).topRows(3).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
    ASSERT_LE((J - reference).bottomRows(3).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::MatrixXd Jp = TypeParam::error_jacobian_position(q);
    ASSERT_LE((Jp - J.topRows(3)).cwiseAbs().maxCoeff(), 1e-14 * this->reach);  // same math, separate program
  }
}

TYPED_TEST(ErrorModel, ErrorJacobianMatchesCentralDifferencesOfFkErrors) {
  for (const auto& q : this->samples(20, 24)) {
    const Eigen::MatrixXd J = TypeParam::error_jacobian_pose(q);
    const Eigen::Matrix3d R = TypeParam::fk(q).rotation;
    for (int p = 0; p < TypeParam::kErrorParameters; ++p) {
      const double h = this->is_rotation(p) ? 1e-6 : 1e-6 * this->reach;
      typename TestFixture::Eps plus = TestFixture::Eps::Zero(), minus = TestFixture::Eps::Zero();
      plus[p] = h;
      minus[p] = -h;
      const auto a = TypeParam::fk_errors(q, plus), b = TypeParam::fk_errors(q, minus);
      const Eigen::Vector3d linear = (a.translation - b.translation) / (2 * h);
      const Eigen::Matrix3d W = (a.rotation - b.rotation) / (2 * h) * R.transpose();
      const Eigen::Vector3d angular = Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
      const double scale = this->is_rotation(p) ? this->reach : 1.0;  // length per radian vs length per length
      ASSERT_LE((J.col(p).head<3>() - linear).norm(), 1e-6 * scale) << kinegen::error_parameter_name(p);
      ASSERT_LE((J.col(p).tail<3>() - angular).norm(), 1e-6 * (this->is_rotation(p) ? 1.0 : 1.0 / this->reach))
          << kinegen::error_parameter_name(p);
    }
  }
}

TYPED_TEST(ErrorModel, JetDerivativesOfFkErrorsEqualErrorJacobian) {
  using Jet = ceres::Jet<double, TypeParam::kErrorParameters>;
  for (const auto& q : this->samples(10, 25)) {
    typename TypeParam::template JointVector<Jet> qj;
    for (int i = 0; i < TypeParam::kDof; ++i) qj[i] = Jet(q[i]);
    typename TypeParam::template ErrorVector<Jet> ej;
    for (int p = 0; p < TypeParam::kErrorParameters; ++p) ej[p] = Jet(0.0, p);
    const auto pose = TypeParam::fk_errors(qj, ej);
    const Eigen::MatrixXd J = TypeParam::error_jacobian_pose(q);
    for (int p = 0; p < TypeParam::kErrorParameters; ++p) {
      Eigen::Vector3d linear, angular;
      kinegen::testing::jet_twist(pose, p, linear, angular);
      ASSERT_LE((J.col(p).head<3>() - linear).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
      ASSERT_LE((J.col(p).tail<3>() - angular).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TYPED_TEST(ErrorModel, IdentificationMatricesAreTheKeptColumns) {
  const auto position = kinegen::analyze_identifiability(this->model, kinegen::Measurement::Position);
  const auto pose = kinegen::analyze_identifiability(this->model, kinegen::Measurement::Pose);
  ASSERT_EQ(position.kept.size(), static_cast<std::size_t>(TypeParam::kIdentifiablePosition));
  ASSERT_EQ(pose.kept.size(), static_cast<std::size_t>(TypeParam::kIdentifiablePose));
  for (int c = 0; c < TypeParam::kIdentifiablePosition; ++c) {
    ASSERT_EQ(position.kept[c], TypeParam::kIdentifiablePositionIndices[c]);
    ASSERT_EQ(kinegen::error_parameter_name(position.kept[c]), TypeParam::kIdentifiablePositionNames[c]);
  }
  for (int c = 0; c < TypeParam::kIdentifiablePose; ++c) ASSERT_EQ(pose.kept[c], TypeParam::kIdentifiablePoseIndices[c]);
  EXPECT_EQ(TypeParam::kEliminatedPosition.size() + TypeParam::kIdentifiablePosition,
            static_cast<std::size_t>(TypeParam::kErrorParameters));
  for (const auto& q : this->samples(200, 26)) {
    const Eigen::MatrixXd J = TypeParam::error_jacobian_pose(q);
    const Eigen::MatrixXd Gp = TypeParam::identification_matrix_position(q);
    const Eigen::MatrixXd G = TypeParam::identification_matrix_pose(q);
    for (int c = 0; c < TypeParam::kIdentifiablePosition; ++c) {
      ASSERT_LE((Gp.col(c) - J.col(TypeParam::kIdentifiablePositionIndices[c]).head(3)).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
    }
    for (int c = 0; c < TypeParam::kIdentifiablePose; ++c) {
      ASSERT_LE((G.col(c) - J.col(TypeParam::kIdentifiablePoseIndices[c])).cwiseAbs().maxCoeff(), 1e-12 * this->reach);
    }
  }
}

// The invariant: on configurations the analysis never saw, the kept columns have
// full column rank and their count is the rank of the full error Jacobian.
TYPED_TEST(ErrorModel, KeptColumnsHaveFullRankEqualToFullJacobianRank) {
  for (const kinegen::Measurement m : {kinegen::Measurement::Position, kinegen::Measurement::Pose}) {
    const auto report = kinegen::analyze_identifiability(this->model, m);
    std::vector<Eigen::VectorXd> qs;
    for (const auto& q : this->samples(150, 27)) qs.push_back(q);
    const Eigen::MatrixXd kept = kinegen::scaled_identification_matrix(this->model, report, qs);
    kinegen::IdentifiabilityReport everything = report;
    everything.kept.clear();
    for (int i = 0; i < TypeParam::kErrorParameters; ++i) everything.kept.push_back(i);
    const Eigen::MatrixXd full = kinegen::scaled_identification_matrix(this->model, everything, qs);
    EXPECT_EQ(kinegen::linalg::numeric_rank(kept, 1e-9), kept.cols()) << kinegen::to_string(m);
    EXPECT_EQ(kinegen::linalg::numeric_rank(full, 1e-9), kept.cols()) << kinegen::to_string(m);
  }
}

// "Absorbed" means: errors only in eliminated parameters change the measurement
// exactly as the kept parameters, shifted by the recorded coefficients, do.
TYPED_TEST(ErrorModel, EliminatedErrorsAreReproducedByKeptParameters) {
  for (const kinegen::Measurement m : {kinegen::Measurement::Position, kinegen::Measurement::Pose}) {
    const int rows = m == kinegen::Measurement::Position ? 3 : 6;
    const auto report = kinegen::analyze_identifiability(this->model, m);
    std::mt19937_64 rng(28);
    Eigen::VectorXd eliminated = Eigen::VectorXd::Zero(TypeParam::kErrorParameters);
    Eigen::VectorXd mapped = Eigen::VectorXd::Zero(TypeParam::kErrorParameters);
    const auto errors = this->random_errors(rng);
    for (const auto& p : report.parameters) {
      if (p.kept) continue;
      eliminated[p.index] = errors[p.index];
      for (const auto& [j, c] : p.in_kept) mapped[j] += c * errors[p.index];
    }
    for (const auto& q : this->samples(200, 29)) {
      const Eigen::MatrixXd J = TypeParam::error_jacobian_pose(q).topRows(rows);
      const Eigen::VectorXd a = J * eliminated, b = J * mapped;
      ASSERT_LE((a - b).head(3).cwiseAbs().maxCoeff(), 1e-9 * this->reach * (1 + eliminated.norm())) << kinegen::to_string(m);
      if (rows == 6) {
        ASSERT_LE((a - b).tail(3).cwiseAbs().maxCoeff(), 1e-9);
      }
    }
  }
}

}  // namespace
