// The joint-offsets level on a loop that runs up the tree: a head camera sees
// a board in the hand of a simulated mobile manipulator whose only errors are
// its joints' zero offsets (3-5 mrad), with target-pose noise of 0.5 mm / 0.1
// deg per coordinate. The first head joint's axis is no coordinate axis
// through an error frame's origin (the camera's fixed path comes before it):
// its offset is the camera mount's turn about that axis, named and held. Two
// joints with oblique axes (one up, one down) have offsets that are constant
// joint terms, identified as such and folded into their frames. The level
// recovers the offsets within 3 standard deviations, predicts held-out target
// poses at the noise (far below the registration), and its calibrated URDF
// reads back as the fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/loop.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/identification/parameter_levels.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace {

using namespace kinegen;
constexpr double kDeg = M_PI / 180;

// Poses of the loop with its joints at q + offsets, recorded at q.
Measurements offset_poses(const Robot& robot, const Eigen::VectorXd& offsets, int count, bool noisy, std::mt19937_64& rng) {
  SimulationOptions o;
  o.kind = Measurement::Pose;
  o.noise = noisy ? 0.5e-3 : 0;
  o.rotation_noise = noisy ? 0.1 * kDeg : 0;
  std::vector<Eigen::VectorXd> q, moved;
  for (int i = 0; i < count; ++i) {
    q.push_back(random_configuration(robot.model(), rng));
    moved.push_back(q.back() + offsets);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof()));
  Measurements m = simulate_measurements(robot, zero, moved, o, rng);
  m.q = q;
  return m;
}

// The mobile manipulator with two joints' axes oblique (head_1_joint on the way up, right_arm_3_joint on the way
// down): their offsets are no single error parameter of a frame next to them.
std::string oblique_robot() {
  std::ifstream in(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string joint : {"\"head_1_joint\"", "\"right_arm_3_joint\""}) {
    const std::size_t axis = text.find("<axis xyz=", text.find(joint));
    text.replace(axis, text.find("/>", axis) + 2 - axis, "<axis xyz=\"0 0.6 0.8\"/>");
  }
  const std::string path = std::string(::testing::TempDir()) + "/oblique_mobile_manipulator.urdf";
  std::ofstream(path) << text;
  return path;
}

TEST(LoopJointOffsets, TheLevelIdentifiesEveryOffsetTheLoopSeesAndItsUrdfReadsBack) {
  const std::string file = oblique_robot();
  const TreeChain loop = tree_chain(load_urdf_tree(file), "camera_optical_frame", "right_board");
  const ChainModel& model = loop.chain;
  const auto robot = numeric_robot(model);
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> size(3e-3, 5e-3);
  Eigen::VectorXd offsets(model.dof());
  for (int i = 0; i < model.dof(); ++i) offsets[i] = (i % 2 ? -1 : 1) * size(rng);
  const Measurements fit = offset_poses(*robot, offsets, 30, true, rng), held = offset_poses(*robot, offsets, 200, true, rng);
  const Measurements exact = offset_poses(*robot, offsets, 100, false, rng);
  CalibrationOptions options;
  options.parameters = ParameterLevel::JointOffsets;
  options.pose_weights = PoseWeights::Estimated;  // the CLI's default for a loop
  const LoopCalibration c = calibrate_loop(*robot, fit, options);
  const CalibrationResult& r = c.chain;
  EXPECT_EQ(r.choice.level, "joint-offsets");
  // The oblique joints' offsets are constant terms; the first head joint's is the camera mount's turn about its axis.
  ASSERT_EQ(c.offsets.size(), 2u);
  const auto eliminated = std::find_if(r.terms_eliminated.begin(), r.terms_eliminated.end(),
                                       [](const TermElimination& e) { return e.name == "offset_1"; });
  ASSERT_NE(eliminated, r.terms_eliminated.end());
  EXPECT_NE(eliminated->explanation.find(model.joints[0].name), std::string::npos) << eliminated->explanation;
  int checked = 0;
  for (const LoopCalibration::Offset& o : c.offsets) {
    EXPECT_NE(o.joint, 0);
    EXPECT_LT(std::abs(o.value - offsets[o.joint]), 3 * o.stddev) << model.joints[o.joint].name;
    ++checked;
  }
  // The way down: each offset its one error parameter, where the analysis keeps it (not one of a mount's, nor
  // the last joint's, which the board's mount takes).
  const std::vector<int> mounts = registration_parameters(model, Measurement::Pose);
  const auto single = joint_offset_parameters(model);
  for (int i = 0; i < model.dof(); ++i) {
    const std::vector<int>& kept = r.identifiability.kept;
    if (!single[i] || std::find(mounts.begin(), mounts.end(), single[i]->index) != mounts.end() ||
        std::find(kept.begin(), kept.end(), single[i]->index) == kept.end()) {
      continue;
    }
    EXPECT_LT(std::abs(single[i]->sign * r.errors[single[i]->index] - offsets[i]), 3 * r.stddev[single[i]->index])
        << model.joints[i].name;
    ++checked;
  }
  EXPECT_GE(checked, model.dof() - 3);  // all but the first head joint's and the last arm joint's
  // Held out: at the noise (0.87 mm, 3.0 mrad RMS), far below the registration; what it leaves on exact poses.
  const double position_noise = 0.5e-3 * std::sqrt(3.0), rotation_noise = 0.1 * kDeg * std::sqrt(3.0);
  const LoopFit calibrated = loop_fit(*robot, r.errors, held), registered = loop_fit(*robot, c.registration, held);
  std::printf("joint-offsets on %s: held-out %.3f mm %.3f mrad, registration %.3f mm %.3f mrad; on exact poses %.3f mm\n",
              model.name.c_str(), calibrated.position_rms * 1e3, calibrated.rotation_rms * 1e3, registered.position_rms * 1e3,
              registered.rotation_rms * 1e3, loop_fit(*robot, r.errors, exact).position_rms * 1e3);
  EXPECT_LT(calibrated.position_rms, 1.2 * position_noise);
  EXPECT_LT(calibrated.rotation_rms, 1.2 * rotation_noise);
  // What the 30 noisy postures leave on exact poses: 0.30 mm with GCC's draws, 0.38 mm with clang's (the campaign's
  // random draws differ with the compiler's order of evaluating arguments), far below the registration's 4 mm.
  EXPECT_LT(loop_fit(*robot, r.errors, exact).position_rms, 0.6 * position_noise);
  EXPECT_LT(3 * calibrated.position_rms, registered.position_rms);
  // The calibrated URDF (the offsets folded into the joints' origins) reads back as the fit.
  const std::string out = std::string(::testing::TempDir()) + "/loop_joint_offsets.urdf";
  std::ofstream(out) << calibrated_loop_urdf_text(model, r.errors, {}, "joint offsets", c.registration);
  const LoopValidation v = validate_loop(model, load_calibrated_loop(out, model), held);
  EXPECT_NEAR(v.calibrated.position_rms, calibrated.position_rms, 1e-9 * calibrated.position_rms);
  EXPECT_NEAR(v.calibrated.rotation_rms, calibrated.rotation_rms, 1e-9 * calibrated.rotation_rms);
  ASSERT_TRUE(v.registration.has_value());
  EXPECT_NEAR(v.registration->position_rms, registered.position_rms, 1e-9 * registered.position_rms);
  std::filesystem::remove(out);
  std::filesystem::remove(file);
}

}  // namespace
