// A tree's loop from its own camera's pixels (docs/trees.md, "Pixels"): the
// head camera of a simulated mobile manipulator whose joint placements and
// mounts are off by 1 mm / 0.25 deg per frame sees a 7x5 board in the hand at
// 40 postures that keep the board in view, its corners with 0.3 px of noise.
// The loop identified on B:A from the pixels and given back as A:B's errors
// predicts held-out target poses far better than the registration (the two
// mounts alone) and than a calibration from each view's PnP pose, and within
// 2x of the noise floor (each PnP pose's own error); the camera's mount on its
// head link is the true one.
#include <gtest/gtest.h>

#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/loop.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/vision/camera_calibration.hpp"

namespace {

using namespace kinegen;
constexpr double kDeg = M_PI / 180;

struct HeadCamera {
  TreeModel tree = load_urdf_tree(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf");
  TreeChain ab = tree_chain(tree, "camera_optical_frame", "right_board");
  std::unique_ptr<Robot> robot = numeric_robot(ab.chain);
  std::mt19937_64 rng{17};
  Eigen::VectorXd truth = draw_errors(ab.chain, 1e-3, 0.25 * kDeg, rng);
  vision::StereoRig rig;
  vision::Board board{7, 5, 0.03};
  HeadCamera() {
    rig.left.size = cv::Size(640, 480);
    rig.left.fx = rig.left.fy = 520;
    rig.left.cx = 319.5, rig.left.cy = 239.5;
    rig.right = rig.left;
    rig.length_unit = "m";
  }
  // The true corners' pixels at q, when the whole board is in the image and faces the camera within 60 deg.
  std::optional<std::vector<Eigen::Vector2d>> pixels(const Eigen::VectorXd& q) const {
    const Eigen::Isometry3d T = robot->fk_errors(q, truth);
    if (T.linear().col(2).z() < std::cos(60 * kDeg) || T.translation().z() < 0.25) return std::nullopt;
    std::vector<Eigen::Vector2d> out;
    for (const Eigen::Vector3d& c : board.corners()) {
      const Eigen::Vector2d p = vision::project(rig.left, Eigen::Vector3d(T * c));
      if (!(p.x() > 5 && p.y() > 5 && p.x() < 635 && p.y() < 475)) return std::nullopt;
      out.push_back(p);
    }
    return out;
  }
  // `count` postures that see the board: random ones near the campaign's centre, the first one found at random.
  Eigen::VectorXd centre;
  std::vector<Eigen::VectorXd> postures(int count) {
    std::vector<Eigen::VectorXd> out;
    while (centre.size() == 0) {
      const Eigen::VectorXd q = random_configuration(ab.chain, rng);
      if (pixels(q)) centre = q;
    }
    std::normal_distribution<double> spread(0, 0.35);
    while (static_cast<int>(out.size()) < count) {
      Eigen::VectorXd q = centre;
      for (int k = 0; k < q.size(); ++k)
        q[k] = std::clamp(q[k] + spread(rng), ab.chain.joints[k].lower, ab.chain.joints[k].upper);
      if (pixels(q)) out.push_back(q);
    }
    return out;
  }
};

TEST(LoopCameras, AHeadCameraSeeingABoardInTheHandCalibratesTheLoopFromPixels) {
  HeadCamera s;
  std::normal_distribution<double> noise(0, 0.3);
  std::vector<pipelines::ArmCameraPose> views;
  Measurements pnp;  // each view's PnP pose: what --target-poses would be given
  pnp.kind = Measurement::Pose;
  for (const Eigen::VectorXd& q : s.postures(40)) {
    std::vector<Eigen::Vector2d> p = *s.pixels(q);
    for (Eigen::Vector2d& x : p) x += Eigen::Vector2d(noise(s.rng), noise(s.rng));
    views.push_back({q, p, std::nullopt});
    const Eigen::Isometry3d T = vision::camera_from_board(s.rig.left, s.board, p);
    pnp.q.push_back(q);
    pnp.position.push_back(T.translation());
    pnp.rotation.push_back(so3::log(T.linear()));
  }
  const pipelines::LoopCameraResult r =
      pipelines::calibrate_loop_from_cameras(s.tree, s.ab, s.rig, s.board, views, CalibrationOptions{});
  ASSERT_TRUE(r.loop.cameras.arm.converged()) << r.loop.cameras.arm.termination_message;
  EXPECT_EQ(r.views, 40u);
  EXPECT_LT(r.loop.cameras.rms_after_px, 0.35);
  EXPECT_GT(r.loop.cameras.rms_before_px, 3 * r.loop.cameras.rms_after_px);
  // Held out: 200 postures that see the board, the exact target poses, and what PnP measures of them.
  Measurements exact, measured;
  exact.kind = measured.kind = Measurement::Pose;
  for (const Eigen::VectorXd& q : s.postures(200)) {
    const Eigen::Isometry3d T = s.robot->fk_errors(q, s.truth);
    std::vector<Eigen::Vector2d> p = *s.pixels(q);
    for (Eigen::Vector2d& x : p) x += Eigen::Vector2d(noise(s.rng), noise(s.rng));
    const Eigen::Isometry3d M = vision::camera_from_board(s.rig.left, s.board, p);
    for (Measurements* m : {&exact, &measured}) m->q.push_back(q);
    exact.position.push_back(T.translation());
    exact.rotation.push_back(so3::log(T.linear()));
    measured.position.push_back(M.translation());
    measured.rotation.push_back(so3::log(M.linear()));
  }
  const Robot& robot = *s.robot;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.truth.size());
  const LoopFit nominal = loop_fit(robot, zero, exact), registration = loop_fit(robot, r.loop.registration, exact),
                calibrated = loop_fit(robot, r.loop.errors, exact), floor = loop_fit(robot, s.truth, measured);
  CalibrationOptions options;
  options.pose_weights = PoseWeights::Estimated;
  options.prior = Prior::Relevance;
  const LoopFit from_poses = loop_fit(robot, calibrate_loop(robot, pnp, options).chain.errors, exact);
  std::printf(
      "held-out target pose (200, exact): nominal %.3f mm %.3f mrad, registration %.3f mm %.3f mrad, from PnP poses "
      "%.3f mm %.3f mrad, from pixels %.3f mm %.3f mrad; noise floor (PnP of 0.3 px) %.3f mm %.3f mrad\n",
      1e3 * nominal.position_rms, 1e3 * nominal.rotation_rms, 1e3 * registration.position_rms, 1e3 * registration.rotation_rms,
      1e3 * from_poses.position_rms, 1e3 * from_poses.rotation_rms, 1e3 * calibrated.position_rms, 1e3 * calibrated.rotation_rms,
      1e3 * floor.position_rms, 1e3 * floor.rotation_rms);
  EXPECT_LT(calibrated.position_rms, 2 * floor.position_rms);
  EXPECT_LT(calibrated.rotation_rms, 2 * floor.rotation_rms);
  EXPECT_LT(3 * calibrated.position_rms, registration.position_rms);
  EXPECT_LT(registration.position_rms, nominal.position_rms);
  EXPECT_LT(calibrated.position_rms, from_poses.position_rms);  // the accurate variant
  // The camera on its head link, as the calibrated URDF's camera link origin has it, against the true one.
  EXPECT_EQ(s.tree.links[r.loop.carrier].name, "head_2_link");
  const TreeModel true_tree = with_origins(s.tree, loop_origins(s.tree, s.ab, s.truth));
  const auto poses = link_poses(true_tree, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(true_tree.joints.size())));
  const Eigen::Isometry3d camera_true =
      poses[static_cast<std::size_t>(r.loop.carrier)].inverse() * poses[static_cast<std::size_t>(s.ab.a)];
  const Eigen::Isometry3d e = camera_true.inverse() * r.loop.camera_on_carrier;
  // What the loop sees of the camera mount: all of it but what head_2_joint's own placement absorbs; within 3 mm, 0.5 deg.
  EXPECT_LT(e.translation().norm(), 3e-3);
  EXPECT_LT(so3::log(e.linear()).norm(), 0.5 * kDeg);
}

}  // namespace
