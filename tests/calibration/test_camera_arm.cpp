// Calibration from the arm's own cameras, with a known truth: a stereo pair on
// the TA-40's tool sees a fixed 9x6 board (25 mm squares) at 40 arm poses,
// corners with 0.2 px of noise, and the tool point touches three of its
// corners twice each (0.05 mm); 60 planned arm poses. The arm's errors, the
// mount A_C and the board pose are identified together from the pixels and
// the touches.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

// A pinhole camera; the simulated detector finds a corner up to 5 px from the border.
struct Pinhole {
  double f = 1000, cx = 640, cy = 480;
  int width = 1280, height = 960;
  Eigen::Isometry3d from_reference = Eigen::Isometry3d::Identity();  // this camera from the reference camera
  Eigen::Vector2d operator()(const Eigen::Vector3d& p_reference) const {
    const Eigen::Vector3d p = from_reference * p_reference;
    if (p.z() <= 1e-9) return Eigen::Vector2d::Constant(NAN);
    return {f * p.x() / p.z() + cx, f * p.y() / p.z() + cy};
  }
  bool sees(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d u = (*this)(p);
    return u.allFinite() && u.x() > 5 && u.y() > 5 && u.x() < width - 5 && u.y() < height - 5;
  }
  ViewCamera view_camera() const { return {*this, double(width), double(height)}; }
};

Eigen::Isometry3d pose(const Eigen::Vector3d& rotation_vector, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = so3::exp(rotation_vector);
  T.translation() = t;
  return T;
}

// The stereo pair of both campaigns: the true mount (the left camera 120 mm
// beside the tool axis, looking along it, turned a little), its design value,
// the right camera 120 mm beside the left one, and a mid-range arm pose the
// target is placed in front of.
struct StereoSetUp {
  Eigen::Isometry3d mount_true = pose({0.02, -0.015, 0.01}, {-60, 40, 80});
  Eigen::Isometry3d mount_design = pose({0, 0, 0}, {-60, 40, 80});
  Pinhole left, right;
  Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 40, 10, -40, 0, 60, 0).finished() * M_PI / 180;
  StereoSetUp() { right.from_reference = pose({0, 0.05, 0}, {-120, 0, 0}); }
};

const int kPoses = 60;

TEST(CameraArm, StereoViewsOfAFixedBoardCalibrateTheArmAndTheMount) {
  const auto robot = load_robot("ta40");
  const ChainModel& model = robot->model();
  std::mt19937_64 rng(5);
  const Eigen::VectorXd truth = draw_errors(model, 1.0, 0.15 * M_PI / 180, rng);
  const StereoSetUp rig;
  const Eigen::Isometry3d &mount_true = rig.mount_true, &mount_design = rig.mount_design;
  const Pinhole &left = rig.left, &right = rig.right;
  const Eigen::VectorXd& q0 = rig.q0;
  // The board where the camera looks at the mid-range pose, 900 mm ahead, facing it.
  const Eigen::Isometry3d camera0 = robot->fk_errors(q0, truth) * mount_true;
  const Eigen::Isometry3d board_true = camera0 * pose({0, 0, 0.3}, {-100, -62.5, 500});
  CameraViews views;
  views.cameras = {left.view_camera(), right.view_camera()};
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 9; ++c) views.target.emplace_back(25.0 * c, 25.0 * r, 0);
  }
  std::normal_distribution<double> noise(0, 0.2);
  auto observe = [&](const Eigen::VectorXd& q, std::vector<TargetView>& out) {
    const Eigen::Isometry3d camera_from_board = (robot->fk_errors(q, truth) * mount_true).inverse() * board_true;
    for (int cam = 0; cam < 2; ++cam) {
      const Pinhole& p = cam ? right : left;
      TargetView v{q, cam, {}, {}};
      for (std::size_t i = 0; i < views.target.size(); ++i) {
        if (!p.sees(camera_from_board * views.target[i])) return false;
        v.points.push_back(static_cast<int>(i));
        v.pixels.push_back(p(camera_from_board * views.target[i]) + Eigen::Vector2d(noise(rng), noise(rng)));
      }
      out.push_back(v);
    }
    return true;
  };
  // Arm poses from which both cameras see the whole board, planned on the nominal arm and the design mount.
  views.tool_from_camera = mount_design;
  views.world_from_target =
      robot->fk_errors(q0, Eigen::VectorXd::Zero(truth.size())) * mount_design * pose({0, 0, 0.3}, {-100, -62.5, 500});
  int poses = 0;
  for (const Eigen::VectorXd& q : plan_camera_poses(model, views, kPoses, 200, 1500, 3)) {
    std::vector<TargetView> pair;
    if (observe(q, pair)) views.views.insert(views.views.end(), pair.begin(), pair.end()), ++poses;
  }
  ASSERT_GE(poses, kPoses - 5);
  // The tool point touches three corners of the board, twice each from different starts (0.05 mm of play).
  for (int corner : {0, 8, 45}) {
    for (int found = 0, tries = 0; found < 2 && tries < 2000; ++tries) {
      const Eigen::Vector3d goal =
          board_true * views.target[corner] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)) * 0.05 / 0.2 / std::sqrt(3.0);
      Eigen::VectorXd q = random_configuration(model, rng);
      for (int i = 0; i < 60; ++i) {
        const Eigen::Vector3d e = goal - robot->fk_errors(q, truth).translation();
        q += linalg::min_norm_solve(numeric::jacobian(model, q).topRows(3), e);
      }
      bool inside = (goal - robot->fk_errors(q, truth).translation()).norm() < 1e-6;
      for (int j = 0; j < 6; ++j) inside = inside && q[j] >= model.joints[j].lower && q[j] <= model.joints[j].upper;
      if (inside) views.touches.push_back({q, corner}), ++found;
    }
  }
  ASSERT_EQ(views.touches.size(), 6u);
  views.touch_sigma = 0.05;
  const CameraArmCalibration c = calibrate_with_cameras(*robot, views, {});
  ASSERT_TRUE(c.arm.converged()) << c.arm.warnings.front();
  // Held out: 30 random configurations, the true tool against the calibrated model (positions up to the
  // unknown world frame, which the board absorbs: compared after the board's registration).
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(truth.size());
  const Eigen::Isometry3d world_fix = board_true * c.world_from_target.inverse();  // true world from identified world
  double nominal = 0, calibrated = 0, camera = 0;
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    const Eigen::Vector3d real = robot->fk_errors(q, truth).translation();
    nominal += (robot->fk_errors(q, zero).translation() - real).squaredNorm();
    calibrated += (world_fix * robot->fk_errors(q, c.arm.errors).translation() - real).squaredNorm();
    camera += ((world_fix * robot->fk_errors(q, c.arm.errors) * c.tool_from_camera).translation() -
               (robot->fk_errors(q, truth) * mount_true).translation())
                  .squaredNorm();
  }
  nominal = std::sqrt(nominal / 30), calibrated = std::sqrt(calibrated / 30), camera = std::sqrt(camera / 30);
  std::printf("held-out camera position error %.4f mm; touches %.4f mm\n", camera, c.touch_rms);
  // Nothing the cameras or the touches see tells a rotation of the last frame about the tool point from a
  // rotation of the mount: the identified mount is the true one turned by the last frame's true rotation.
  Eigen::Isometry3d last_rotation = error_isometry(truth.data() + kErrorsPerFrame * model.dof());
  last_rotation.translation().setZero();
  const Eigen::Isometry3d mount_equivalent = model.tool.inverse() * last_rotation * model.tool * mount_true;
  const Eigen::Isometry3d mount_error = mount_equivalent.inverse() * c.tool_from_camera;
  const Eigen::Isometry3d raw_error = mount_true.inverse() * c.tool_from_camera;
  const double mount_mm = mount_error.translation().norm(), mount_deg = so3::log(mount_error.linear()).norm() * 180 / M_PI;
  std::printf("A_C against the true mount: %.4f mm, %.4f deg (the last frame's rotation, %.4f deg, is not observable)\n",
              raw_error.translation().norm(), so3::log(raw_error.linear()).norm() * 180 / M_PI,
              so3::log(last_rotation.linear()).norm() * 180 / M_PI);
  std::printf(
      "reprojection %.3f -> %.3f px; held-out tool error %.3f -> %.4f mm; A_C error %.4f mm, %.5f deg; %zu of %zu "
      "parameters\n",
      c.rms_before_px, c.rms_after_px, nominal, calibrated, mount_mm, mount_deg, c.arm.identifiability.kept.size(), truth.size());
  EXPECT_LT(c.rms_after_px, 0.25);
  EXPECT_LT(calibrated, 0.15);
  EXPECT_LT(camera, 0.15);
  EXPECT_LT(c.touch_rms, 0.1);
  EXPECT_LT(mount_mm, 0.3);
  EXPECT_LT(mount_deg, 0.1);
  for (const ErrorParameter& p : c.arm.identifiability.parameters) {
    if (p.frame == 0 && p.kept) ADD_FAILURE() << p.name << " kept: the board's pose absorbs E_0";
  }
}

// Natural features instead of a board: 150 fixed points of unknown position on
// an uneven patch (a rock face) 700 mm in front of the arm, seen by the stereo
// pair at 40 planned poses, 0.2 px of noise, 1 % of the observations
// mismatched (a random pixel). The arm's errors, the mount and every feature
// are identified together; the features absorb E_0 as a board's pose does, so
// the held-out camera poses are compared after registering the identified
// features on the true ones.
TEST(CameraArm, StereoViewsOfNaturalFeaturesCalibrateTheArmAndTheMount) {
  const auto robot = load_robot("ta40");
  const ChainModel& model = robot->model();
  std::mt19937_64 rng(7);
  const Eigen::VectorXd truth = draw_errors(model, 1.0, 0.15 * M_PI / 180, rng);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(truth.size());
  const StereoSetUp rig;
  const Eigen::Isometry3d &mount_true = rig.mount_true, &mount_design = rig.mount_design;
  const Pinhole &left = rig.left, &right = rig.right;
  const Eigen::VectorXd& q0 = rig.q0;
  const Eigen::Isometry3d patch = robot->fk_errors(q0, truth) * mount_true * pose({0, 0, 0.3}, {-150, -100, 700});
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Vector3d> features;  // true, world frame
  for (int i = 0; i < 150; ++i) features.push_back(patch * Eigen::Vector3d(300 * u(rng), 200 * u(rng), 40 * u(rng)));
  CameraViews views;
  views.cameras = {left.view_camera(), right.view_camera()};
  views.unknown_points = true;
  views.tool_from_camera = mount_design;
  views.target = features;  // to plan on; the calibration starts from the nominal arm's triangulation below
  std::normal_distribution<double> noise(0, 0.2);
  int mismatched = 0;
  for (const Eigen::VectorXd& q : plan_camera_poses(model, views, 40, 200, 1500, 5)) {
    const Eigen::Isometry3d camera_from_world = (robot->fk_errors(q, truth) * mount_true).inverse();
    for (int cam = 0; cam < 2; ++cam) {
      const Pinhole& p = cam ? right : left;
      TargetView v{q, cam, {}, {}};
      for (std::size_t i = 0; i < features.size(); ++i) {
        if (!p.sees(camera_from_world * features[i])) continue;
        v.points.push_back(static_cast<int>(i));
        v.pixels.push_back(p(camera_from_world * features[i]) + Eigen::Vector2d(noise(rng), noise(rng)));
        if (u(rng) < 0.01) v.pixels.back() = Eigen::Vector2d(p.width * u(rng), p.height * u(rng)), ++mismatched;
      }
      views.views.push_back(v);
    }
  }
  // Start: each feature where the nominal arm's first pose and the design mount put it (the true depth).
  const Eigen::Isometry3d nominal_world_from_true =
      robot->fk_errors(views.views[0].q, zero) * mount_design * (robot->fk_errors(views.views[0].q, truth) * mount_true).inverse();
  for (auto& f : views.target) f = nominal_world_from_true * f;
  const CameraArmCalibration c = calibrate_with_cameras(*robot, views, {});
  ASSERT_TRUE(c.arm.converged()) << c.arm.warnings.front();
  ASSERT_EQ(c.points.size(), features.size());
  // The identified world: registered on the true features (a rigid motion, the one E_0 leaves free).
  Eigen::Matrix3Xd found(3, features.size()), real(3, features.size());
  for (std::size_t i = 0; i < features.size(); ++i) found.col(i) = c.points[i], real.col(i) = features[i];
  const Eigen::Isometry3d world_fix(Eigen::umeyama(found, real, false));
  double feature_rms = 0, camera = 0, nominal = 0;
  for (std::size_t i = 0; i < features.size(); ++i) feature_rms += (world_fix * c.points[i] - features[i]).squaredNorm();
  feature_rms = std::sqrt(feature_rms / features.size());
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    const Eigen::Vector3d real_camera = (robot->fk_errors(q, truth) * mount_true).translation();
    camera += ((world_fix * robot->fk_errors(q, c.arm.errors) * c.tool_from_camera).translation() - real_camera).squaredNorm();
    nominal += ((robot->fk_errors(q, zero) * mount_design).translation() - real_camera).squaredNorm();
  }
  camera = std::sqrt(camera / 30), nominal = std::sqrt(nominal / 30);
  std::printf(
      "features: %zu observations, %zu left out as mismatches (%d made); reprojection %.3f -> %.3f px; features "
      "within %.4f mm; held-out camera position error %.3f (nominal arm, design mount) -> %.4f mm\n",
      c.observations, c.rejected, mismatched, c.rms_before_px, c.rms_after_px, feature_rms, nominal, camera);
  EXPECT_LT(c.rms_after_px, 0.25);
  EXPECT_GE(c.rejected, static_cast<std::size_t>(0.8 * mismatched));
  EXPECT_LT(c.rejected, static_cast<std::size_t>(mismatched) + 20);
  EXPECT_LT(feature_rms, 0.1);
  EXPECT_LT(camera, 0.15);
  // One camera cannot tell the scale.
  CameraViews mono = views;
  mono.cameras.pop_back();
  mono.views.erase(std::remove_if(mono.views.begin(), mono.views.end(), [](const TargetView& v) { return v.camera == 1; }),
                   mono.views.end());
  try {
    calibrate_with_cameras(*robot, mono, {});
    ADD_FAILURE() << "one camera accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the scale of the arm and the features is not identified"), std::string::npos) << e.what();
  }
}

TEST(CameraArm, TheBoardAbsorbsTheBaseErrorAndTheMountTheLastFrame) {
  const ChainModel model = load_robot("ta40")->model();
  const IdentifiabilityReport alone = analyze_camera_identifiability(model, false);
  const IdentifiabilityReport touched = analyze_camera_identifiability(model, true);
  for (int c = 0; c < kErrorsPerFrame; ++c) {
    EXPECT_FALSE(alone.parameters[c].kept);
    EXPECT_EQ(alone.parameters[c].rule, alone.parameters[c].rule == "revolute-axis" ? "revolute-axis" : "camera-target");
    EXPECT_FALSE(alone.parameters[kErrorsPerFrame * model.dof() + c].kept);
  }
  // Touches show where the tool point is: the last frame's translations come back.
  int last = 0;
  for (int c : touched.kept) last += error_frame(c) == model.dof();
  EXPECT_EQ(last, 3);
  EXPECT_EQ(touched.kept.size(), alone.kept.size() + 3);
}

}  // namespace
