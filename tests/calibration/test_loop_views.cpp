// What a head camera sees of the board in the hand (loop_views.hpp): a target
// outside the field of view, behind the camera, out of focus, facing away or
// on a posture in self-collision is refused, a seen one accepted; the draws
// and the plan of a loop keep only seen postures, and the plan is better
// conditioned than as many random seen postures.
#include <gtest/gtest.h>

#include <random>

#include "kinegen/calibration/loop_views.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace {

using namespace kinegen;
constexpr double kDeg = M_PI / 180;

struct HeadCamera {
  TreeModel tree = load_urdf_tree(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf");
  TreeChain loop = tree_chain(tree, "camera_optical_frame", "right_board");
  ViewLimits limits;
  HeadCamera() { limits.normal = -Eigen::Vector3d::UnitZ(); }  // the board's seen face: its -z
  LoopView view() const { return LoopView(tree, loop, limits, rest_posture(tree, {})); }
};

// The target at p in the camera's frame, its seen face (-z) turned by `tilt` about x away from facing the camera.
Eigen::Isometry3d target_at(const Eigen::Vector3d& p, double tilt) {
  // The board's -z along the line of sight back to the camera, then tilted.
  const Eigen::Quaterniond facing = Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitZ(), -p.normalized());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()) * facing).toRotationMatrix();
  T.translation() = p;
  return T;
}

TEST(LoopViews, EachLimitRefusesWhatItShould) {
  HeadCamera h;
  const LoopView view = h.view();  // 60 x 45 degrees, 0.3 to 1.5 m, facing within 60 degrees
  EXPECT_EQ(view.sees(target_at({0.1, -0.05, 0.8}, 0)), ViewRefusal::None);
  EXPECT_EQ(view.sees(target_at({0.1, -0.05, 0.8}, 50 * kDeg)), ViewRefusal::None);
  EXPECT_EQ(view.sees(target_at({0.6, 0, 0.8}, 0)), ViewRefusal::OutOfView);  // 36.9 deg across x: beyond 30
  EXPECT_EQ(view.sees(target_at({0.4, 0, 0.8}, 0)), ViewRefusal::None);       // 26.6 deg
  EXPECT_EQ(view.sees(target_at({0, 0.4, 0.8}, 0)), ViewRefusal::OutOfView);  // 26.6 deg across y: beyond 22.5
  EXPECT_EQ(view.sees(target_at({0, 0, -0.8}, 0)), ViewRefusal::OutOfView);   // behind the camera
  EXPECT_EQ(view.sees(target_at({0, 0, 2.0}, 0)), ViewRefusal::OutOfRange);   // too far
  EXPECT_EQ(view.sees(target_at({0, 0, 0.2}, 0)), ViewRefusal::OutOfRange);   // too near
  EXPECT_EQ(view.sees(target_at({0.1, -0.05, 0.8}, 70 * kDeg)), ViewRefusal::NotFacing);
  EXPECT_EQ(view.sees(target_at({0.1, -0.05, 0.8}, 180 * kDeg)), ViewRefusal::NotFacing);  // its back
  h.limits.cone = true;  // a cone of 60 degrees: 36.9 deg off the axis is out, 26.6 in, whichever the side
  EXPECT_EQ(h.view().sees(target_at({0, 0.6, 0.8}, 0)), ViewRefusal::OutOfView);
  EXPECT_EQ(h.view().sees(target_at({0, 0.4, 0.8}, 0)), ViewRefusal::None);
}

TEST(LoopViews, TheCollisionTestRefusesLinksThatMeet) {
  HeadCamera h;
  const LoopView view = h.view();
  EXPECT_GT(view.collision().tested_pairs(), 10u);
  const std::vector<Eigen::Isometry3d> rest = link_poses(h.tree, view.rest());
  EXPECT_FALSE(view.collision().collision(rest));
  // The hand moved into the head: the bodies of the two meet.
  std::vector<Eigen::Isometry3d> moved = rest;
  const int hand = h.tree.link("right_gripper_link"), head = h.tree.link("head_2_link");
  const Eigen::Isometry3d shift = rest[head] * rest[hand].inverse();
  for (std::size_t l = 0; l < moved.size(); ++l) {
    for (int up = static_cast<int>(l); up >= 0 && h.tree.links[up].parent_joint >= 0;
         up = h.tree.joints[h.tree.links[up].parent_joint].parent) {
      if (up == hand) moved[l] = shift * rest[l];
    }
  }
  const auto hit = view.collision().collision(moved);
  ASSERT_TRUE(hit);
  // Uniform postures of the loop: the test refuses some, and only postures whose target is seen reach it.
  std::mt19937_64 rng(7);
  int refused = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::VectorXd q = random_configuration(h.loop.chain, rng);
    const ViewRefusal seen = view.sees(view.target(q)), checked = view.check(q);
    if (seen != ViewRefusal::None) {
      EXPECT_EQ(checked, seen);
    } else if (checked == ViewRefusal::Collision) {
      ++refused;
      EXPECT_TRUE(view.collision().collision(link_poses(h.tree, view.posture(q))));
    }
  }
  EXPECT_GT(refused, 0);
  h.limits.clearance = 0;  // no test
  const LoopView free = h.view();
  EXPECT_FALSE(free.collision().collision(moved));
}

TEST(LoopViews, DrawsAndPlansKeepOnlySeenPostures) {
  HeadCamera h;
  const LoopView view = h.view();
  std::mt19937_64 rng(3);
  ViewCounts counts;
  const auto seen = draw_seen(view, 50, rng, 5000, &counts);
  ASSERT_EQ(seen.size(), 50u);
  EXPECT_EQ(counts.seen, 50u);
  for (const Eigen::VectorXd& q : seen) EXPECT_EQ(view.check(q), ViewRefusal::None);
  const LoopPlan plan = plan_loop_poses(view, 30, ObservabilityIndex::O1, 5, 300);
  ASSERT_EQ(plan.configurations.size(), 30u);
  for (const Eigen::VectorXd& q : plan.configurations) EXPECT_EQ(view.check(q), ViewRefusal::None);
  EXPECT_GT(plan.planned.o1, 1.2 * plan.random.o1);
  // Limits no posture meets: refused, with the counts by limit.
  h.limits.near = 5, h.limits.far = 6;
  const LoopView far = h.view();
  try {
    draw_seen(far, 5, rng, 200);
    FAIL() << "a target 5 m away was seen";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("of 200 draws seen"), std::string::npos) << e.what();
  }
}

TEST(LoopViews, BadLimitsAreRefusedWithExpectedAndGiven) {
  ViewLimits v;
  EXPECT_EQ(v.problem(), "");
  v.horizontal = 190 * kDeg;
  EXPECT_NE(v.problem().find("strictly between 0 and 180 degrees, given 190"), std::string::npos) << v.problem();
  v = ViewLimits{}, v.near = 2;
  EXPECT_NE(v.problem().find("0 <= near < far, given near 2, far 1.5"), std::string::npos) << v.problem();
  v = ViewLimits{}, v.facing = 0;
  EXPECT_NE(v.problem().find("facing angle"), std::string::npos);
  v = ViewLimits{}, v.normal = Eigen::Vector3d::Zero();
  EXPECT_NE(v.problem().find("normal"), std::string::npos);
  v = ViewLimits{}, v.clearance = -1;
  EXPECT_NE(v.problem().find("clearance"), std::string::npos);
  HeadCamera h;
  EXPECT_THROW(rest_posture(h.tree, {{"torso_lift_joint", 9.0}}), std::invalid_argument);
  EXPECT_THROW(rest_posture(h.tree, {{"no_such_joint", 0.0}}), std::invalid_argument);
}

}  // namespace
