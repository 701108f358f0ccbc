// UR's calibration file (issue 26 item 2): ur_description's UR10 file read as a
// robot (its forward kinematics those of the UR10 DH table, base_link turned by
// pi), written back unchanged, and a calibrated arm written with E_0..E_5 in the
// joint origins and E_6 (the tool's offset) said and left out; what the format
// cannot hold refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/ur_kinematics.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"
#include "real_data.hpp"

namespace {

const std::string kUr10 = KINEGEN_SOURCE_DIR "/../shared/data/realdata/ipa_ur10_landgraf/nominal/ur10_default_kinematics.yaml";

double worst_difference(const kinegen::ChainModel& a, const kinegen::ChainModel& b, const Eigen::VectorXd& b_errors,
                        double b_scale = 1) {
  std::mt19937_64 rng(5);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(a, rng);
    Eigen::Isometry3d expected = kinegen::numeric::fk_errors(b, q, b_errors);
    expected.translation() *= b_scale;
    const Eigen::Isometry3d got = kinegen::numeric::fk(a, q);
    worst = std::max({worst, (got.translation() - expected.translation()).norm() / a.reach(),
                      Eigen::AngleAxisd(got.linear().transpose() * expected.linear()).angle()});
  }
  return worst;
}

Eigen::VectorXd zero_errors(const kinegen::ChainModel& m) {
  return Eigen::VectorXd::Zero(kinegen::error_parameter_count(m.dof()));
}

TEST(UrFile, ReadsUrDescriptionsFileAsTheUr10) {
  KINEGEN_REQUIRE_REAL_DATA(std::filesystem::exists(kUr10), kUr10);
  const kinegen::ChainModel ur = kinegen::load_robot_file(kUr10);
  EXPECT_EQ(ur.dof(), 6);
  EXPECT_EQ(ur.joints[0].name, "shoulder_pan_joint");
  EXPECT_EQ(ur.length_unit, kinegen::LengthUnit::Metre);
  // The UR10 DH table (mm) with ROS's base_link: Rz(pi) in front. The file's
  // pi/2 is written 1.570796327, 2e-10 rad off.
  kinegen::ChainModel dh = kinegen::load_robot_file(KINEGEN_SOURCE_DIR "/examples/python/ur10.yaml");
  dh.tool = Eigen::Isometry3d::Identity();
  dh.base = kinegen::xyz_rpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, M_PI));
  EXPECT_LT(worst_difference(ur, dh, zero_errors(dh), 1e-3), 1e-9);
  // Written back: the same arm and the controller's hash.
  std::string why;
  const auto text = kinegen::ur_kinematics_text(ur, {}, {}, &why);
  ASSERT_TRUE(text) << why;
  EXPECT_NE(text->find("  hash: calib_17227329492635474227\n"), std::string::npos);
  EXPECT_NE(text->find("  forearm:\n    x: -0.612\n"), std::string::npos) << *text;
  EXPECT_LT(worst_difference(kinegen::parse_robot_text(*text, "back.yaml"), ur, zero_errors(ur)), 1e-15);
}

TEST(UrFile, CalibratedArmRoundTripsWithoutTheToolOffset) {
  const auto ur5 = kinegen::load_robot("ur5");
  const kinegen::ChainModel& model = ur5->model();
  std::mt19937_64 rng(9);
  const Eigen::VectorXd eps = kinegen::draw_errors(model, 1e-3 * model.reach(), 0.2 * M_PI / 180, rng);
  std::string why;
  std::vector<std::string> notes;
  const auto text = kinegen::ur_kinematics_text(model, eps, {"calib_42", false}, &why, &notes);
  ASSERT_TRUE(text) << why;
  EXPECT_NE(text->find("  hash: calib_42\n"), std::string::npos);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("E_6 (after the last joint: the tool's offset from tool0"), std::string::npos) << notes[0];
  Eigen::VectorXd arm = eps;
  arm.tail<6>().setZero();
  kinegen::ChainModel back = kinegen::parse_robot_text(*text, "calibrated_ur.yaml");
  // The table is in the controller's base; the file read back is in ROS's base_link, pi about z from it.
  back.base = kinegen::xyz_rpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -M_PI)) * back.base;
  EXPECT_LT(worst_difference(back, model, arm), 1e-9);
  EXPECT_GT(worst_difference(back, model, eps), 1e-5);  // E_6 is not in the file
  // Without a UR source the hash is kinegen's geometry hash, as UR's calib_<digits>.
  const auto plain = kinegen::ur_kinematics_text(model, {}, {}, &why);
  ASSERT_TRUE(plain) << why;
  EXPECT_NE(plain->find("  hash: calib_"), std::string::npos);
  EXPECT_NO_THROW(kinegen::parse_robot_text(*plain, "plain_ur.yaml"));
}

// Issue 38: kinegen's UR5 DH table is in the controller's base, and UR's file
// starts at base_link_inertia, which is that frame: written from the table, the
// file is ur_description's own UR5 file, origin by origin (shoulder yaw 0, not
// pi; each shift along a joint's axis in that joint's origin, as ur_calibration
// writes it and ur_description's meshes expect), and it says which frame it took.
TEST(UrFile, TheUr5DhTableIsWrittenAsUrDescriptionsFile) {
  const std::string ur5_file = KINEGEN_SOURCE_DIR "/../shared/data/realdata/jacobi_ur5_wam/nominal/ur5_default_kinematics.yaml";
  KINEGEN_REQUIRE_REAL_DATA(std::filesystem::exists(ur5_file), ur5_file);
  const kinegen::ChainModel dh = kinegen::load_robot("ur5")->model();
  EXPECT_EQ(kinegen::default_ur_world_frame(dh), kinegen::UrWorldFrame::Base);
  std::string why;
  const auto text = kinegen::ur_kinematics_text(dh, {}, {"calib_1", false}, &why);
  ASSERT_TRUE(text) << why;
  EXPECT_NE(text->find("The arm's world frame was taken as the controller's base"), std::string::npos) << *text;
  EXPECT_NE(text->find("  shoulder:\n    x: 0\n    y: 0\n    z: 0.089159\n    roll: 0\n    pitch: 0\n    yaw: 0\n"), std::string::npos)
      << *text;
  const kinegen::ChainModel written = kinegen::parse_robot_text(*text, "written.yaml");
  const kinegen::ChainModel theirs = kinegen::load_robot_file(ur5_file);
  for (int i = 0; i < 6; ++i) {
    const double d = (written.joints[i].before.matrix() - theirs.joints[i].before.matrix()).cwiseAbs().maxCoeff();
    EXPECT_LT(d, 1e-9) << "joint " << i + 1 << "'s origin differs by " << d;  // their pi/2 is 1.570796327
  }
  EXPECT_LT(worst_difference(written, theirs, zero_errors(theirs)), 1e-9);
  // The same table taken as in base_link (--ur-frame base_link): turned by pi, as asked and said.
  const auto turned = kinegen::ur_kinematics_text(dh, {}, {"calib_1", false, kinegen::UrWorldFrame::BaseLink}, &why);
  ASSERT_TRUE(turned) << why;
  EXPECT_NE(turned->find("taken as ROS's base_link"), std::string::npos);
  EXPECT_NE(turned->find("    yaw: 3.14159"), std::string::npos) << *turned;
  // A URDF of ur_description (chain from base_link) is in base_link: its file has shoulder yaw 0 too.
  const kinegen::ChainModel urdf = kinegen::load_robot_file(KINEGEN_SOURCE_DIR "/tests/io/files/ur5e_full.urdf");
  EXPECT_EQ(kinegen::default_ur_world_frame(urdf), kinegen::UrWorldFrame::BaseLink);
  const auto from_urdf = kinegen::ur_kinematics_text(urdf, {}, {}, &why);
  ASSERT_TRUE(from_urdf) << why;
  EXPECT_NE(from_urdf->find("  shoulder:\n    x: 0\n    y: 0\n    z: 0.1625\n    roll: 0\n    pitch: 0\n    yaw: 0\n"),
            std::string::npos)
      << *from_urdf;
}

TEST(UrFile, WhatTheFormatCannotHoldIsRefused) {
  std::string why;
  EXPECT_FALSE(kinegen::ur_kinematics_text(kinegen::load_robot("panda")->model(), {}, {}, &why));
  EXPECT_NE(why.find("UR's format has 6 joints; panda has 7"), std::string::npos) << why;
  EXPECT_FALSE(kinegen::ur_kinematics_text(kinegen::load_robot("stanford")->model(), {}, {}, &why));
  EXPECT_NE(why.find("joint 3 is prismatic"), std::string::npos) << why;
  // A tip 0.1 m off joint 6's axis: refused, or dropped and said.
  kinegen::ChainModel off = kinegen::load_robot("ur5")->model();
  off.tool.translation() = Eigen::Vector3d(0.1, 0, 0);
  EXPECT_FALSE(kinegen::ur_kinematics_text(off, {}, {}, &why));
  EXPECT_NE(why.find("the robot's tip is 0.1 m off joint 6's axis"), std::string::npos) << why;
  std::vector<std::string> notes;
  const auto dropped = kinegen::ur_kinematics_text(off, {}, {"", true}, &why, &notes);
  ASSERT_TRUE(dropped) << why;
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("left out: a tool transform of (0.1, 0, 0) m"), std::string::npos) << notes[0];
}

}  // namespace
