// The numeric reference against closed forms written by hand, so that the
// reference itself is checked by something other than the generator.
#include <gtest/gtest.h>

#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/io/robot_file.hpp"

namespace {

TEST(NumericReference, PlanarTwoLinkArmMatchesClosedForm) {
  const auto model = kinegen::parse_robot_text(R"(name: planar2
units: {length: m, angle: rad}
convention: standard_dh
joints:
  - {type: revolute, a: 0.7, d: 0, alpha: 0, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0.4, d: 0, alpha: 0, theta: 0, limits: [-3, 3]}
)",
                                               "planar2.yaml");
  for (double q1 : {-2.0, -0.3, 0.0, 1.1}) {
    for (double q2 : {-1.7, 0.0, 0.4, 2.9}) {
      const Eigen::Vector2d q(q1, q2);
      const Eigen::Vector3d p = kinegen::numeric::fk(model, q).translation();
      EXPECT_NEAR(p.x(), 0.7 * std::cos(q1) + 0.4 * std::cos(q1 + q2), 1e-15);
      EXPECT_NEAR(p.y(), 0.7 * std::sin(q1) + 0.4 * std::sin(q1 + q2), 1e-15);
      EXPECT_NEAR(p.z(), 0, 1e-15);
      const Eigen::MatrixXd J = kinegen::numeric::jacobian(model, q);
      EXPECT_NEAR(J(0, 0), -0.7 * std::sin(q1) - 0.4 * std::sin(q1 + q2), 1e-15);
      EXPECT_NEAR(J(1, 0), 0.7 * std::cos(q1) + 0.4 * std::cos(q1 + q2), 1e-15);
      EXPECT_NEAR(J(0, 1), -0.4 * std::sin(q1 + q2), 1e-15);
      EXPECT_NEAR(J(1, 1), 0.4 * std::cos(q1 + q2), 1e-15);
      EXPECT_NEAR(J(5, 0), 1, 0);
      EXPECT_NEAR(J(5, 1), 1, 0);
    }
  }
}

TEST(NumericReference, StandardAndModifiedDhDescribeTheSameArm) {
  // A 3R arm written in both conventions: standard row i (a_i, alpha_i) moves to
  // modified row i+1; the last standard a/alpha become the tool transform.
  const auto standard = kinegen::parse_robot_text(R"(name: arm_std
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0.1, d: 0.3, alpha: 90, theta: 0, limits: [-180, 180]}
  - {type: revolute, a: 0.5, d: 0, alpha: 0, theta: 0, limits: [-180, 180]}
  - {type: revolute, a: 0.2, d: 0.05, alpha: -90, theta: 0, limits: [-180, 180]}
)",
                                                  "std.yaml");
  const auto modified = kinegen::parse_robot_text(R"(name: arm_mdh
units: {length: m, angle: deg}
convention: modified_dh
tool: {xyz: [0.2, 0, 0], rpy: [-90, 0, 0]}
joints:
  - {type: revolute, a: 0, d: 0.3, alpha: 0, theta: 0, limits: [-180, 180]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-180, 180]}
  - {type: revolute, a: 0.5, d: 0.05, alpha: 0, theta: 0, limits: [-180, 180]}
)",
                                                  "mdh.yaml");
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, -1.2, 2.0), Eigen::Vector3d(-2.5, 0.7, -0.4)}) {
    EXPECT_LE((kinegen::numeric::fk(standard, q).matrix() - kinegen::numeric::fk(modified, q).matrix()).cwiseAbs().maxCoeff(),
              1e-15);
  }
}

TEST(NumericReference, ExactSinCosFoldsQuadrantalAngles) {
  for (int k = -8; k <= 8; ++k) {
    const kinegen::SinCos sc = kinegen::exact_sincos(k * M_PI / 2);
    EXPECT_TRUE(sc.quadrantal);
    EXPECT_TRUE(sc.s == 0 || sc.s == 1 || sc.s == -1);
    EXPECT_TRUE(sc.c == 0 || sc.c == 1 || sc.c == -1);
    EXPECT_NEAR(sc.s, std::sin(k * M_PI / 2), 1e-15);
    EXPECT_NEAR(sc.c, std::cos(k * M_PI / 2), 1e-15);
  }
  EXPECT_FALSE(kinegen::exact_sincos(0.3).quadrantal);
  EXPECT_FALSE(kinegen::exact_sincos(M_PI / 2 + 1e-9).quadrantal);
}

}  // namespace
