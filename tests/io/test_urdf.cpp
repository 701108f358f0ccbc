// The URDF front end: reading (urdfdom), export, DH extraction, and errors.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "process.hpp"
#include "kinegen/io/dh_extraction.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace {

const std::string kSource = KINEGEN_SOURCE_DIR;

// Same kinematics: FK over random configurations, positions scaled by `scale`.
void expect_same_fk(const kinegen::ChainModel& a, const kinegen::ChainModel& b, double scale, int samples = 500) {
  std::mt19937_64 rng(3);
  ASSERT_EQ(a.dof(), b.dof());
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(a, rng);
    Eigen::VectorXd qb = q;
    for (int i = 0; i < a.dof(); ++i) {
      if (a.joints[i].type == kinegen::JointType::Prismatic) qb(i) = q(i) * scale;
    }
    const Eigen::Isometry3d ta = kinegen::numeric::fk(a, q), tb = kinegen::numeric::fk(b, qb);
    ASSERT_LT((ta.translation() * scale - tb.translation()).norm(), 1e-12 * b.reach()) << q.transpose();
    ASSERT_LT((ta.linear() - tb.linear()).norm(), 1e-12) << q.transpose();
  }
}

std::string urdf_with(const std::string& joints, const std::string& links = "") {
  return "<?xml version=\"1.0\"?>\n<robot name=\"t\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n  <link name=\"c\"/>\n" +
         links + joints + "</robot>\n";
}

const std::string kTwoJoints =
    "  <joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/>"
    "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
    "  <joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 1 0\"/>"
    "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";

void expect_urdf_error(const std::string& text, const std::string& fragment, const std::string& base = "a",
                       const std::string& tip = "c") {
  try {
    kinegen::parse_urdf_text(text, "bad.urdf", base, tip);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const kinegen::RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.urdf"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Urdf, ExportedTa40RegeneratesTheDhTa40) {
  const auto dh = kinegen::load_robot("ta40");
  const auto urdf = kinegen::load_robot("ta40_urdf");
  EXPECT_STREQ(urdf->backend(), "generated");
  // The committed file is what `kinegen urdf ta40 --name ta40_urdf` writes today.
  kinegen::ChainModel renamed = dh->model();
  renamed.name = "ta40_urdf";
  EXPECT_EQ(kinegen::urdf_text(renamed), urdf->model().source_text);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(dh->model(), rng);
    const Eigen::Isometry3d a = dh->fk(q), b = urdf->fk(q);  // generated code on both sides
    ASSERT_LT((a.translation() * 1e-3 - b.translation()).norm(), 1e-12 * urdf->model().reach());
    ASSERT_LT((a.linear() - b.linear()).norm(), 1e-12);
  }
}

TEST(Urdf, Ur5eMatchesItsPublishedGeometry) {
  const auto robot = kinegen::load_robot("ur5e");
  EXPECT_STREQ(robot->backend(), "generated");
  // Zero pose: tool0 at (a2 + a3, d4 + d6, d1 - d5) turned by base_link's 180 degrees.
  const Eigen::Isometry3d zero = robot->fk(Eigen::VectorXd::Zero(6));
  EXPECT_NEAR(zero.translation().x(), 0.8172, 1e-9);
  EXPECT_NEAR(zero.translation().y(), 0.2329, 1e-9);
  EXPECT_NEAR(zero.translation().z(), 0.0628, 1e-9);
  // The published DH table (Universal Robots), base_link = DH base turned by pi about z.
  const double d[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996}, a[6] = {0, -0.425, -0.3922, 0, 0, 0},
               alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q(i) = u(rng);
    Eigen::Isometry3d t(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
    for (int i = 0; i < 6; ++i) {
      t = t * Eigen::AngleAxisd(q(i), Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(a[i], 0, d[i]) *
          Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
    }
    const Eigen::Isometry3d g = robot->fk(q);
    // The URDF's 1.570796327 (not pi/2) leaves 1e-9-scale differences.
    ASSERT_LT((g.translation() - t.translation()).norm(), 1e-8);
    // tool0 and the DH frame 6 coincide in position; their axes are the DH's.
    ASSERT_LT((g.linear() - t.linear()).norm(), 1e-8);
  }
}

TEST(Urdf, ExportRoundTripsEveryCompiledRobot) {
  for (const std::string& name : kinegen::compiled_robot_names()) {
    const kinegen::ChainModel model = kinegen::load_robot(name)->model();
    const kinegen::ChainModel back = kinegen::parse_urdf_text(kinegen::urdf_text(model), name + ".urdf");
    SCOPED_TRACE(name);
    expect_same_fk(model, back, model.length_unit == kinegen::LengthUnit::Millimetre ? 1e-3 : 1.0);
  }
}

// A 7-joint arm's free joint (ik.free_joint in YAML) survives the URDF export
// as <kinegen free_joint="NAME"/> and is read back.
TEST(Urdf, FreeJointRoundTrips) {
  std::string text = test_support::text_of(KINEGEN_SOURCE_DIR "/robots/panda.yaml");
  text.replace(text.find("joints:\n"), 8, "ik: {free_joint: 3}\njoints:\n");
  const kinegen::ChainModel yaml = kinegen::parse_robot_text(text, "panda_free.yaml");
  ASSERT_EQ(yaml.ik_free_joint, 2);
  const std::string urdf = kinegen::urdf_text(yaml);
  EXPECT_NE(urdf.find("free_joint=\"" + yaml.joints[2].name + "\""), std::string::npos);
  EXPECT_EQ(kinegen::parse_urdf_text(urdf, "panda_free.urdf", "", "").ik_free_joint, 2);
}

TEST(Urdf, DhExtractionReproducesGeneralChains) {
  std::vector<kinegen::ChainModel> models;
  for (const std::string& name : kinegen::compiled_robot_names()) models.push_back(kinegen::load_robot(name)->model());
  models.push_back(kinegen::load_urdf_file(kSource + "/tests/robots/skew_urdf.urdf"));
  for (const auto& model : models) {
    SCOPED_TRACE(model.name);
    std::string why;
    const auto text = kinegen::dh_robot_text(model, &why);
    ASSERT_TRUE(text.has_value()) << why;
    const kinegen::ChainModel dh = kinegen::parse_robot_text(*text, model.name + "_dh.yaml");
    ASSERT_TRUE(dh.convention.has_value());
    expect_same_fk(model, dh, 1.0);
    // The modified (Craig) table of the same chain (kinegen export --format mdh).
    const auto mdh_text = kinegen::dh_robot_text(model, &why, kinegen::DhConvention::Modified);
    ASSERT_TRUE(mdh_text.has_value()) << why;
    const kinegen::ChainModel mdh = kinegen::parse_robot_text(*mdh_text, model.name + "_mdh.yaml");
    ASSERT_EQ(mdh.convention, kinegen::DhConvention::Modified);
    EXPECT_EQ(mdh.dh[0].a, 0.0);
    EXPECT_EQ(mdh.dh[0].alpha, 0.0);
    expect_same_fk(model, mdh, 1.0);
  }
}

TEST(Urdf, MalformedFilesGiveClearErrors) {
  expect_urdf_error("<robot name=\"t\"><link name=\"a\"></robot>", "malformed XML");
  expect_urdf_error("<robt/>", "no <robot> element");
  expect_urdf_error(urdf_with(kTwoJoints), "no link named 'zz'", "a", "zz");
  expect_urdf_error(urdf_with(kTwoJoints), "no link named 'zz'", "zz", "c");
  expect_urdf_error(urdf_with(kTwoJoints), "is not below link 'c'", "c", "a");
  expect_urdf_error(urdf_with(kTwoJoints), "name the chain", "", "");
  std::string mimic = kTwoJoints;
  mimic.replace(mimic.rfind("</joint>"), 8, "<mimic joint=\"j1\"/></joint>");
  expect_urdf_error(urdf_with(mimic), "joint 'j2': mimic joints are not supported");
  std::string floating = kTwoJoints;
  floating.replace(floating.find("type=\"revolute\""), 15, "type=\"floating\"");
  expect_urdf_error(urdf_with(floating), "joint 'j1': floating joints are not supported");
  std::string planar = kTwoJoints;
  planar.replace(planar.find("type=\"revolute\""), 15, "type=\"planar\"");
  expect_urdf_error(urdf_with(planar), "planar joints are not supported");
  std::string inverted = kTwoJoints;
  inverted.replace(inverted.find("lower=\"-1\" upper=\"1\""), 20, "lower=\"1\" upper=\"-1\"");
  expect_urdf_error(urdf_with(inverted), "lower 1 is not below upper -1");
  std::string missing_link = kTwoJoints;
  missing_link.replace(missing_link.find("<child link=\"c\"/>"), 17, "<child link=\"q\"/>");
  expect_urdf_error(urdf_with(missing_link), "urdfdom rejected the file");
  // A mimic joint outside the chosen chain (a gripper finger) does not matter.
  const std::string finger =
      "  <joint name=\"finger\" type=\"prismatic\"><parent link=\"b\"/><child link=\"f\"/><axis xyz=\"0 1 0\"/>"
      "<limit lower=\"0\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/><mimic joint=\"j1\"/></joint>\n";
  const std::string finger_link = "  <link name=\"f\"/>\n";
  EXPECT_EQ(kinegen::parse_urdf_text(urdf_with(kTwoJoints + finger, finger_link), "ok.urdf", "a", "c").dof(), 2);
  expect_urdf_error(urdf_with(mimic + finger, finger_link), "in the chain from 'a' to 'c'");
  // Line numbers for elements kinegen checks itself.
  try {
    kinegen::parse_urdf_text(urdf_with(mimic), "bad.urdf", "a", "c");
  } catch (const kinegen::RobotFileError& e) {
    EXPECT_EQ(e.line(), 7) << e.what();
  }
}
