// Published values: Corke's Robotics Toolbox for the Puma 560, and the Panda's
// reference pose. Each value is printed to 4 decimals in the source, so the
// tolerance is half a unit of the last printed digit (plus rounding of the
// comparison itself).
#include <gtest/gtest.h>

#include "panda/panda.hpp"
#include "puma560/puma560.hpp"

namespace {

using kinegen::generated::Panda;
using kinegen::generated::Puma560;

TEST(PublishedValues, Puma560AtQz) {
  const auto pose = Puma560::fk<double>(Puma560::JointVector<double>::Zero());
  EXPECT_LE((pose.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(pose.translation.x(), 0.4521, 5e-5);
  EXPECT_NEAR(pose.translation.y(), -0.15005, 5e-6);
  EXPECT_NEAR(pose.translation.z(), 0.4318, 5e-5);
}

TEST(PublishedValues, Puma560AtQr) {
  Puma560::JointVector<double> q;
  q << 0, M_PI / 2, -M_PI / 2, 0, 0, 0;
  const auto pose = Puma560::fk(q);
  EXPECT_NEAR(pose.translation.x(), 0.0203, 5e-5);
  EXPECT_NEAR(pose.translation.y(), -0.15005, 5e-6);
  EXPECT_NEAR(pose.translation.z(), 0.8636, 5e-5);
}

TEST(PublishedValues, Puma560JacobianFirstRow) {
  Puma560::JointVector<double> q;
  q << 0, M_PI / 4, -M_PI, 1, M_PI / 4, 0;
  const auto J = Puma560::jacobian(q);
  const double expected[6] = {0.1501, 0.0144, 0.3197, 0, 0, 0};
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(J(0, c), expected[c], 5e-5 + 1e-12) << "column " << c + 1;
}

TEST(PublishedValues, PandaAtOneToSeven) {
  Panda::JointVector<double> q;
  q << 1, 2, 3, 4, 5, 6, 7;
  const auto pose = Panda::fk(q);
  Eigen::Matrix3d R;
  R << -0.8583, 0.1178, 0.4994, 0.1980, 0.9739, 0.1106, -0.4734, 0.1938, -0.8593;
  EXPECT_LE((pose.rotation - R).cwiseAbs().maxCoeff(), 5e-5);
  EXPECT_LE((pose.translation - Eigen::Vector3d(0.1372, 0.3246, 0.4436)).cwiseAbs().maxCoeff(), 5e-5);
}

}  // namespace
