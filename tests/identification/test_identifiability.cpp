// Which error parameters are identifiable: the seed's TA-40 counts, the
// 4R + 2P + 6 count, the rules' coefficients, bad input and observability.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "kinegen/codegen/linalg.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/io/robot_file.hpp"

namespace {

using kinegen::Measurement;

const kinegen::ErrorParameter& parameter(const kinegen::IdentifiabilityReport& r, const std::string& name) {
  for (const auto& p : r.parameters) {
    if (p.name == name) return p;
  }
  throw std::logic_error("no parameter " + name);
}

double coefficient(const kinegen::ErrorParameter& p, const std::string& absorber) {
  for (const auto& [j, c] : p.absorbed_by) {
    if (kinegen::error_parameter_name(j) == absorber) return c;
  }
  return 0;
}

TEST(Identifiability, Ta40PositionKeepsTheSeeds25) {
  const auto model = kinegen::load_robot("ta40")->model();
  const auto r = kinegen::analyze_identifiability(model, Measurement::Position);
  EXPECT_EQ(r.kept.size(), 25u);
  EXPECT_EQ(r.full_rank, 25);
  // NOTES.md: eps_z and eps_r of frames 0..5, the rotations of E6, eps_p5 and eps_s5.
  std::set<std::string> expected;
  for (int k = 0; k <= 5; ++k) {
    expected.insert("eps_z" + std::to_string(k));
    expected.insert("eps_r" + std::to_string(k));
  }
  for (const char* n : {"eps_p6", "eps_r6", "eps_s6", "eps_p5", "eps_s5"}) expected.insert(n);
  std::set<std::string> eliminated;
  for (const auto& p : r.parameters) {
    if (!p.kept) eliminated.insert(p.name);
  }
  EXPECT_EQ(eliminated, expected);
  for (const auto& p : r.parameters) {
    if (!p.kept) {
      EXPECT_NE(p.rule, "numeric-dependency") << p.name << ": every TA-40 elimination has an analytic rule";
    }
  }
  // Eq. 4.4.4 with d6 = 360 mm: eps_x5* = eps_x5 + d6 eps_s5, eps_y5* = eps_y5 - d6 eps_p5.
  EXPECT_NEAR(coefficient(parameter(r, "eps_s5"), "eps_x5"), 360.0, 1e-9);
  EXPECT_NEAR(coefficient(parameter(r, "eps_p5"), "eps_y5"), -360.0, 1e-9);
  EXPECT_EQ(parameter(r, "eps_s5").rule, "tool-on-last-axes");
  EXPECT_EQ(parameter(r, "eps_r6").absorption, "no effect");
  // Meggiolaro & Dubowsky for a revolute joint: eps_r0 moves through a1 = 115 mm.
  EXPECT_NEAR(coefficient(parameter(r, "eps_r0"), "eps_z1"), -115.0, 1e-9);
  EXPECT_NEAR(coefficient(parameter(r, "eps_r0"), "eps_s1"), 1.0, 1e-12);
}

TEST(Identifiability, Ta40PoseKeeps30) {
  const auto r = kinegen::analyze_identifiability(kinegen::load_robot("ta40")->model(), Measurement::Pose);
  EXPECT_EQ(r.kept.size(), 30u);
  EXPECT_TRUE(std::isfinite(r.condition_number));
}

// Full pose: 4R + 2P + 6 for every robot; position only: three fewer when the
// tool point is off the last joint's axis.
TEST(Identifiability, CountsFollowFourRPlusTwoPPlusSix) {
  const std::string dir = std::string(KINEGEN_SOURCE_DIR) + "/";
  for (const std::string& name : std::vector<std::string>{"ta40", "puma560", "stanford", "ur5", "panda", "tests/robots/skew6.yaml",
                                                          "tests/robots/scara_offsets.yaml", "tests/robots/mdh_prismatic.yaml"}) {
    const auto robot = kinegen::load_robot(name.find('/') == std::string::npos ? name : dir + name);
    const auto& model = robot->model();
    int revolute = 0, prismatic = 0;
    for (const auto& j : model.joints) (j.type == kinegen::JointType::Revolute ? revolute : prismatic)++;
    const auto pose = kinegen::analyze_identifiability(model, Measurement::Pose);
    EXPECT_EQ(static_cast<int>(pose.kept.size()), 4 * revolute + 2 * prismatic + 6) << name;
    const auto position = kinegen::analyze_identifiability(model, Measurement::Position);
    EXPECT_EQ(position.full_rank, static_cast<int>(position.kept.size())) << name;
    if (name.find("skew6") != std::string::npos || name.find("scara") != std::string::npos ||
        name.find("mdh_prismatic") != std::string::npos) {
      EXPECT_EQ(position.kept.size(), pose.kept.size() - 3) << name << ": tool point off the last axis";
    }
  }
}

TEST(Identifiability, PumaWristCentreCascadesAnalytically) {
  // Tool at the wrist centre: rotations of E3, E4, E5 act as translations (or not at all).
  const auto r = kinegen::analyze_identifiability(kinegen::load_robot("puma560")->model(), Measurement::Position);
  EXPECT_EQ(r.kept.size(), 21u);
  for (const char* n : {"eps_p3", "eps_s3", "eps_p4", "eps_s4", "eps_p5", "eps_s5"}) {
    EXPECT_EQ(parameter(r, n).rule, "tool-on-last-axes") << n;
  }
  EXPECT_NEAR(coefficient(parameter(r, "eps_s3"), "eps_x3"), 0.4318, 1e-12);  // d4
}

TEST(Identifiability, DegenerateLimitsAreAClearError) {
  const auto model = kinegen::parse_robot_text(R"(name: locked
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0.5, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.4, d: 0, alpha: 0, theta: 0, limits: [30, 30]}
)",
                                               "locked.yaml");
  try {
    kinegen::analyze_identifiability(model, Measurement::Position);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no motion"), std::string::npos) << e.what();
  }
}

TEST(Observability, IndicesFollowFromSingularValues) {
  const auto model = kinegen::load_robot("ta40")->model();
  const auto r = kinegen::analyze_identifiability(model, Measurement::Position);
  std::mt19937_64 rng(5);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 60; ++k) qs.push_back(kinegen::random_configuration(model, rng));
  const Eigen::MatrixXd A = kinegen::scaled_identification_matrix(model, r, qs);
  ASSERT_EQ(A.rows(), 180);
  ASSERT_EQ(A.cols(), 25);
  const auto o = kinegen::observability(A, 60);
  const Eigen::VectorXd s = kinegen::linalg::singular_values(A);
  EXPECT_NEAR(o.o2, s[24] / s[0], 1e-15);
  EXPECT_NEAR(o.o3, s[24], 1e-15);
  EXPECT_NEAR(o.o4, s[24] * s[24] / s[0], 1e-15);
  EXPECT_GT(o.o1, o.o3 / std::sqrt(60.0));  // the geometric mean exceeds the smallest value
  EXPECT_LE(o.o5, s[24] * s[24]);
  // Doubling a pose set by repeating it scales singular values by sqrt(2):
  // O1 (normalized by sqrt(L)) is unchanged, O3 grows by sqrt(2).
  std::vector<Eigen::VectorXd> twice = qs;
  twice.insert(twice.end(), qs.begin(), qs.end());
  const auto o2 = kinegen::observability(kinegen::scaled_identification_matrix(model, r, twice), 120);
  EXPECT_NEAR(o2.o1, o.o1, 1e-12 * o.o1);
  EXPECT_NEAR(o2.o3, o.o3 * std::sqrt(2.0), 1e-12);
  // A degenerate set (one configuration repeated) is far less observable.
  const std::vector<Eigen::VectorXd> same(60, qs[0]);
  EXPECT_LT(kinegen::observability(kinegen::scaled_identification_matrix(model, r, same), 60).o3, 1e-6 * o.o3);
}

}  // namespace
