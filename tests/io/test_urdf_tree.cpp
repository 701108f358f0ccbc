// A URDF loaded whole as a tree, and the chains and loops between its links:
// a loop chain's tool pose is link B in link A's frame for every joint value,
// a chain from a base link down to a tip is exactly what the chain reader
// gives, and each error frame of a loop says what it is in the tree.
#include <gtest/gtest.h>

#include <random>

#include "kinegen/core/error_model.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/robot.hpp"
#include "tree_values.hpp"

namespace {

using namespace kinegen;

std::string tree_file(const std::string& name) {
  return std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/" + name + ".urdf";
}

using kinegen::testing::chain_values;
using kinegen::testing::tree_values;

void expect_near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tolerance) << a.matrix() << "\nvs\n" << b.matrix();
}

TEST(UrdfTree, LoadsEveryLinkAndJointWithUnsupportedJointsMarked) {
  const TreeModel tree = load_urdf_tree(tree_file("mobile_manipulator"));
  EXPECT_EQ(tree.name, "mobile_manipulator");
  EXPECT_EQ(tree.links[tree.root()].name, "odom");
  const int odom = tree.joint("odom_joint"), finger = tree.joint("right_right_finger_joint");
  ASSERT_GE(odom, 0);
  ASSERT_GE(finger, 0);
  EXPECT_EQ(tree.joints[odom].kind, TreeJointKind::Unsupported);
  EXPECT_EQ(tree.joints[odom].unsupported, "floating");
  EXPECT_EQ(tree.joints[finger].kind, TreeJointKind::Unsupported);
  EXPECT_NE(tree.joints[finger].unsupported.find("right_left_finger_joint"), std::string::npos);
  EXPECT_EQ(tree.links[tree.common_ancestor(tree.link("camera_optical_frame"), tree.link("right_board"))].name,
            "torso_lift_link");
}

TEST(UrdfTree, ALoopIsLinkBInLinkAsFrameForEveryJointValue) {
  for (const auto& [robot, a, b, dof] : {std::tuple{"mobile_manipulator", "camera_optical_frame", "right_board", 9},
                                         std::tuple{"dual_arm_torso", "left_tool", "right_tool", 12},
                                         std::tuple{"dual_arm_torso", "chest_camera_optical", "left_board", 6},
                                         std::tuple{"humanoid_torso", "camera_optical_frame", "left_board", 9},
                                         std::tuple{"humanoid_torso", "right_board", "pelvis", 9}}) {
    SCOPED_TRACE(std::string(robot) + " " + a + " -> " + b);
    const TreeModel tree = load_urdf_tree(tree_file(robot));
    const TreeChain loop = tree_chain(tree, a, b);
    ASSERT_EQ(loop.chain.dof(), dof);
    ASSERT_EQ(loop.gaps.size(), static_cast<std::size_t>(dof + 1));
    EXPECT_EQ(loop.gaps.front().kind, GapKind::EndA);
    EXPECT_EQ(loop.gaps.back().kind, GapKind::EndB);
    const auto arm = numeric_robot(loop.chain);
    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd v = tree_values(tree, rng);
      const std::vector<Eigen::Isometry3d> poses = link_poses(tree, v);
      expect_near(arm->fk(chain_values(loop, v)), poses[loop.a].inverse() * poses[loop.b], 1e-12);
    }
  }
}

TEST(UrdfTree, AChainDownFromABaseLinkIsWhatTheChainReaderGives) {
  const std::string file = tree_file("mobile_manipulator");
  const TreeChain loop = tree_chain(load_urdf_tree(file), "torso_fixed_link", "right_board");
  const ChainModel chain = load_urdf_file(file, "torso_fixed_link", "right_board");
  ASSERT_EQ(loop.chain.dof(), chain.dof());
  for (int k = 0; k < chain.dof(); ++k) {
    EXPECT_EQ(loop.chain.joints[k].name, chain.joints[k].name);
    EXPECT_TRUE(loop.chain.joints[k].before.isApprox(chain.joints[k].before, 1e-15));
    EXPECT_TRUE(loop.chain.joints[k].after.isApprox(chain.joints[k].after, 1e-15));
    EXPECT_EQ(loop.chain.joints[k].axis, chain.joints[k].axis);
  }
  EXPECT_TRUE(loop.chain.tool.isApprox(chain.tool, 1e-15));
  EXPECT_EQ(loop.chain.description, chain.description);
}

TEST(UrdfTree, EachErrorFrameOfALoopSaysWhatItIsInTheTree) {
  const TreeModel tree = load_urdf_tree(tree_file("mobile_manipulator"));
  const TreeChain loop = tree_chain(tree, "camera_optical_frame", "right_board");
  auto name = [&](int t) { return t < 0 ? std::string("-") : tree.joints[t].name; };
  std::vector<std::string> seen;
  for (const ChainGap& g : loop.gaps) seen.push_back(std::string(to_string(g.kind)) + " " + name(g.joint) + " " + name(g.joint2));
  const std::vector<std::string> expected = {"end-a - -",
                                             "up head_2_joint -",
                                             "junction head_1_joint right_arm_1_joint",
                                             "down right_arm_2_joint -",
                                             "down right_arm_3_joint -",
                                             "down right_arm_4_joint -",
                                             "down right_arm_5_joint -",
                                             "down right_arm_6_joint -",
                                             "down right_arm_7_joint -",
                                             "end-b - -"};
  EXPECT_EQ(seen, expected);
  ASSERT_EQ(loop.shared.size(), 1u);
  EXPECT_EQ(name(loop.shared[0]), "torso_lift_joint");
  EXPECT_EQ(describe_way(tree, loop),
            "camera_optical_frame up to torso_lift_link (head_2_joint, head_1_joint), down to right_board (right_arm_1_joint, "
            "right_arm_2_joint, right_arm_3_joint, right_arm_4_joint, right_arm_5_joint, right_arm_6_joint, right_arm_7_joint)");
}

// A loop's errors written into the tree's origins (loop_origins) read back as
// the loop with those errors, for loops with a way up, a way down, both, and
// ends on the common ancestor itself.
TEST(UrdfTree, ALoopsErrorsFoldIntoTheTreesOriginsExactly) {
  for (const auto& [robot, a, b] :
       {std::tuple{"mobile_manipulator", "camera_optical_frame", "right_board"},
        std::tuple{"dual_arm_torso", "left_tool", "right_tool"},
        std::tuple{"dual_arm_torso", "chest_camera_optical", "left_board"},
        std::tuple{"dual_arm_torso", "torso_link", "right_board"}, std::tuple{"humanoid_torso", "right_board", "pelvis"},
        std::tuple{"humanoid_torso", "left_board", "chest_link"}}) {
    SCOPED_TRACE(std::string(robot) + " " + a + " -> " + b);
    TreeModel tree = load_urdf_tree(tree_file(robot));
    const TreeChain loop = tree_chain(tree, a, b);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0, 1);
    Eigen::VectorXd eps(error_parameter_count(loop.chain.dof()));
    for (int i = 0; i < eps.size(); ++i) eps[i] = n(rng) * (is_rotation_parameter(i) ? 0.01 : 0.003);
    for (const auto& [t, origin] : loop_origins(tree, loop, eps)) tree.joints[t].origin = origin;
    ChainModel expected = loop.chain;
    apply_errors(expected, eps);
    const auto calibrated = numeric_robot(tree_chain(tree, a, b).chain), truth = numeric_robot(expected);
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd q = random_configuration(loop.chain, rng);
      expect_near(calibrated->fk(q), truth->fk(q), 1e-12);
    }
  }
}

TEST(UrdfTree, RefusesLoopsThatAreNotThere) {
  const TreeModel tree = load_urdf_tree(tree_file("mobile_manipulator"));
  auto message = [&](const std::string& a, const std::string& b) {
    try {
      tree_chain(tree, a, b);
    } catch (const RobotFileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("camera_link", "no_such_link").find("link 'no_such_link': no link of that name"), std::string::npos);
  EXPECT_NE(message("camera_link", "camera_optical_frame").find("no moving joint on the way"), std::string::npos);
  EXPECT_NE(message("odom", "right_board").find("floating"), std::string::npos);
  EXPECT_NE(message("right_board", "right_right_finger").find("mimic"), std::string::npos);
  EXPECT_NE(message("right_board", "right_board").find("two different links"), std::string::npos);
}

}  // namespace
