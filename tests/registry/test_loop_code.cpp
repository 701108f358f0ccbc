// A tree robot's loop compiled in (the main group's loop of the mobile
// manipulator, kinegen_add_robot's LOOP; CMakeLists.txt): its generated pose
// and error Jacobian against the tree itself (link poses, with the errors
// folded into the joints' origins by loop_origins: no chain code involved),
// the registry choosing it for that loop of that file only, and the check
// failing for a loop whose way up is not inverted.
#include <gtest/gtest.h>

#include <kinegen/compiled_robots_main.hpp>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/loop.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/check.hpp"
#include "kinegen/kinematics/generated_robot.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"
#include "tree_values.hpp"

namespace {

using namespace kinegen;
using Loop = generated::MobileManipulatorCameraOpticalFrameToRightBoard;

const std::string kTree = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf";

struct Fixture {
  TreeModel tree = load_urdf_tree(kTree);
  TreeChain loop = tree_chain(tree, "camera_optical_frame", "right_board");
};

using kinegen::testing::chain_values;
using kinegen::testing::tree_values;

// Link B in link A's frame, in the tree with the loop's errors eps folded into its origins.
Eigen::Isometry3d tree_loop_pose(const Fixture& f, const Eigen::VectorXd& tree_q, const Eigen::VectorXd& eps) {
  const TreeModel folded = with_origins(f.tree, loop_origins(f.tree, f.loop, eps));
  const std::vector<Eigen::Isometry3d> poses = link_poses(folded, tree_q);
  return poses[f.loop.a].inverse() * poses[f.loop.b];
}

double largest(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(GeneratedLoop, ThePoseIsLinkBInLinkAOfTheTree) {
  const Fixture f;
  ASSERT_EQ(Loop::kDof, f.loop.chain.dof());
  EXPECT_TRUE(Loop::kLoop);
  EXPECT_EQ(Loop::kBaseLink, "camera_optical_frame");
  EXPECT_EQ(Loop::kTipLink, "right_board");
  std::mt19937_64 rng(5);
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(error_parameter_count(Loop::kDof));
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd tree_q = tree_values(f.tree, rng);
    const Eigen::Matrix<double, Loop::kDof, 1> q = chain_values(f.loop, tree_q);
    EXPECT_LT(largest(to_isometry(Loop::fk(q)).matrix() - tree_loop_pose(f, tree_q, none).matrix()), 1e-12);
  }
}

// The generated error model is the tree's: fk_errors places B in A as the tree with those errors in its
// joints' origins does, and the error Jacobian is its derivative (central differences through the tree).
TEST(GeneratedLoop, TheErrorJacobianIsTheTreesWithErrorsInItsOrigins) {
  const Fixture f;
  const auto robot = load_robot(kTree, "camera_optical_frame", "right_board", true);
  ASSERT_STREQ(robot->backend(), "generated");
  std::mt19937_64 rng(6);
  std::normal_distribution<double> small(0, 1e-3);
  const int n = error_parameter_count(Loop::kDof);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd tree_q = tree_values(f.tree, rng), q = chain_values(f.loop, tree_q);
    Eigen::VectorXd eps(n);
    for (int i = 0; i < n; ++i) eps[i] = small(rng);
    EXPECT_LT(largest(robot->fk_errors(q, eps).matrix() - tree_loop_pose(f, tree_q, eps).matrix()), 1e-12);
    const Eigen::MatrixXd J = robot->error_jacobian(q);
    ASSERT_EQ(J.cols(), n);
    EXPECT_LT(largest(J - numeric::error_jacobian(f.loop.chain, q)), 1e-12);
    // Column i: the pose error (translation, world-frame rotation vector) of a step in parameter i, through the tree.
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd plus = Eigen::VectorXd::Zero(n), minus = plus;
      plus[i] = h;
      minus[i] = -h;
      const Eigen::Isometry3d a = tree_loop_pose(f, tree_q, plus), b = tree_loop_pose(f, tree_q, minus);
      const Eigen::AngleAxisd turn(a.linear() * b.linear().transpose());
      Eigen::Matrix<double, 6, 1> d;
      d << (a.translation() - b.translation()) / (2 * h), turn.axis() * turn.angle() / (2 * h);
      EXPECT_LT((J.col(i) - d).cwiseAbs().maxCoeff(), 1e-6) << "parameter " << i << " at sample " << k;
    }
  }
}

TEST(GeneratedLoop, TheRegistryGivesItForThatLoopOfThatFileOnly) {
  const Fixture f;
  EXPECT_STREQ(robot_for(f.loop.chain)->backend(), "generated");
  EXPECT_STREQ(load_robot(kTree, "right_board", "camera_optical_frame", true)->backend(), "numeric");  // the loop reversed
  EXPECT_STREQ(load_robot(kTree, "head_2_link", "right_board", true)->backend(), "numeric");           // another loop
  EXPECT_STREQ(load_robot(kTree, "torso_lift_link", "right_board")->backend(), "numeric");             // a chain of the tree
  // By name: its model is the loop of the source its header embeds.
  const auto named = load_robot(std::string(Loop::kName));
  EXPECT_STREQ(named->backend(), "generated");
  EXPECT_TRUE(named->model().urdf_loop);
  EXPECT_EQ(named->model().urdf_base, "camera_optical_frame");
  EXPECT_EQ(named->model().dof(), 9);
}

// The check holds the generated code to the numeric reference of the model it is given: a model of the loop
// whose joints on A's side turn about +axis (the way up not inverted) is caught, the loop's own model passes.
TEST(GeneratedLoop, TheCheckFailsForALoopWhoseWayUpIsNotInverted) {
  const Fixture f;
  EXPECT_TRUE(check_against_reference(GeneratedRobot<Loop>(f.loop.chain), 200, 3).pass);
  ChainModel wrong = f.loop.chain;
  for (int k = 0; k < wrong.dof(); ++k) {
    if (f.loop.up[k]) wrong.joints[k].axis = -wrong.joints[k].axis;
  }
  const CheckReport r = check_against_reference(GeneratedRobot<Loop>(wrong), 200, 3);
  EXPECT_FALSE(r.pass);
  ASSERT_FALSE(r.functions.empty());
  EXPECT_EQ(r.functions.front().function, "fk");
  EXPECT_GT(r.functions.front().max_abs_unitless, 1e-3);
}

// The loop's calibration on the generated code (what calibrate --loop runs for this file) is the one on the
// numeric reference: the same errors, to the solver's rounding.
TEST(GeneratedLoop, TheLoopCalibrationOnGeneratedCodeIsTheNumericOnes) {
  const Fixture f;
  const auto generated = robot_for(f.loop.chain), numeric = numeric_robot(f.loop.chain);
  ASSERT_STREQ(generated->backend(), "generated");
  std::mt19937_64 rng(9);
  const Eigen::VectorXd truth = draw_errors(f.loop.chain, 1e-3, 0.25 * M_PI / 180, rng);
  std::vector<Eigen::VectorXd> q;
  for (int i = 0; i < 30; ++i) q.push_back(random_configuration(f.loop.chain, rng));
  SimulationOptions sim;
  sim.kind = Measurement::Pose;
  sim.noise = 0.5e-3;
  sim.rotation_noise = 0.1 * M_PI / 180;
  const Measurements poses = simulate_measurements(*numeric, truth, q, sim, rng);
  CalibrationOptions options;
  options.pose_weights = PoseWeights::Estimated;
  const LoopCalibration a = calibrate_loop(*generated, poses, options), b = calibrate_loop(*numeric, poses, options);
  EXPECT_LT((a.chain.errors - b.chain.errors).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(a.calibrated.position_rms, b.calibrated.position_rms, 1e-12);
  EXPECT_LT(a.calibrated.position_rms, 0.5 * a.nominal.position_rms);
}

}  // namespace
