// Calibration through a loop of a tree: a head camera sees a board in the
// hand of a simulated mobile manipulator whose joint placements and mounts
// are off by 1 mm / 0.25 deg per frame, with target-pose noise of 0.5 mm /
// 0.1 deg per coordinate. The calibrated loop predicts held-out target poses
// within twice the noise, and the mounts' parameters within 3 standard
// deviations of what the loop can see of the truth.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/loop.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/tree.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "tree_values.hpp"

namespace {

using namespace kinegen;
constexpr double kDeg = M_PI / 180;

struct LoopCampaign {
  TreeChain loop;
  std::unique_ptr<Robot> robot;
  std::mt19937_64 rng;
  Eigen::VectorXd truth;
  SimulationOptions sim;
  LoopCampaign(const std::string& file, const std::string& a, const std::string& b, std::uint64_t seed)
      : loop(tree_chain(load_urdf_tree(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/" + file + ".urdf"), a, b)),
        robot(numeric_robot(loop.chain)),
        rng(seed),
        truth(draw_errors(loop.chain, 1e-3, 0.25 * kDeg, rng)) {
    sim.kind = Measurement::Pose;
    sim.noise = 0.5e-3;
    sim.rotation_noise = 0.1 * kDeg;
  }
  Measurements poses(int count, bool noisy = true) {
    std::vector<Eigen::VectorXd> q;
    for (int i = 0; i < count; ++i) q.push_back(random_configuration(loop.chain, rng));
    SimulationOptions o = sim;
    if (!noisy) o.noise = o.rotation_noise = 0;
    return simulate_measurements(*robot, truth, q, o, rng);
  }
};

// What the loop can see of the truth: each kept parameter plus what it absorbs
// of the eliminated ones (their columns in terms of the kept columns).
Eigen::VectorXd seen_truth(const IdentifiabilityReport& report, const Eigen::VectorXd& truth) {
  Eigen::VectorXd seen = Eigen::VectorXd::Zero(truth.size());
  for (int k : report.kept) seen[k] = truth[k];
  for (const ErrorParameter& p : report.parameters) {
    if (p.kept) continue;
    for (const auto& [k, coefficient] : p.in_kept) seen[k] += coefficient * truth[p.index];
  }
  return seen;
}

TEST(LoopCalibration, AHeadCameraSeeingTheHandCalibratesTheLoopToItsNoise) {
  LoopCampaign campaign("mobile_manipulator", "camera_optical_frame", "right_board", 11);
  const Measurements fit = campaign.poses(40), held_out = campaign.poses(200), exact = campaign.poses(200, false);
  const Robot& robot = *campaign.robot;
  CalibrationOptions options;
  options.pose_weights = PoseWeights::Estimated;
  const LoopCalibration c = calibrate_loop(robot, fit, options);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.chain.errors.size());
  const LoopFit before = loop_fit(robot, zero, held_out), after = loop_fit(robot, c.chain.errors, held_out);
  // The noise alone: 0.5 mm per axis has an RMS length of 0.87 mm, 0.1 deg per axis 0.17 deg.
  const double position_noise = 0.5e-3 * std::sqrt(3.0), rotation_noise = 0.1 * kDeg * std::sqrt(3.0);
  EXPECT_GT(before.position_rms, 5 * position_noise);
  EXPECT_LT(after.position_rms, 2 * position_noise) << "before " << before.position_rms;
  EXPECT_LT(after.rotation_rms, 2 * rotation_noise) << "before " << before.rotation_rms;
  EXPECT_LT(loop_fit(robot, c.chain.errors, exact).position_rms, 0.5 * position_noise);  // what the calibration leaves
  EXPECT_LT(c.calibrated.position_rms, c.registered.position_rms);
  EXPECT_LT(c.registered.position_rms, c.nominal.position_rms);
  // Every kept parameter of the two mounts (E_0: the camera on the head, E_n: the board in the hand).
  const Eigen::VectorXd seen = seen_truth(c.chain.identifiability, campaign.truth);
  int checked = 0;
  for (int k : c.chain.identifiability.kept) {
    if (error_frame(k) != 0 && error_frame(k) != campaign.loop.chain.dof()) continue;
    EXPECT_LT(std::abs(c.chain.errors[k] - seen[k]), 3 * c.chain.stddev[k]) << error_parameter_name(k);
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

// The joints' harmonics on a loop (gear eccentricity of two arm joints, 4-5 mrad): identified per joint of the way
// with its placements, as a chain's are; the held-out target poses then land within twice the noise, which the
// geometric errors alone do not reach.
TEST(LoopCalibration, TheJointsHarmonicsAreIdentifiedThroughTheLoop) {
  LoopCampaign campaign("mobile_manipulator", "camera_optical_frame", "right_board", 12);
  const int dof = campaign.loop.chain.dof();
  JointTerms truth;
  truth.sine = truth.cosine = Eigen::VectorXd::Zero(dof);
  truth.sine[3] = 4e-3, truth.cosine[3] = -3e-3, truth.sine[5] = -4e-3, truth.cosine[5] = 4e-3;  // right_arm_2, _4
  campaign.robot = with_joint_terms(numeric_robot(campaign.loop.chain), truth);
  const Measurements fit = campaign.poses(60), held_out = campaign.poses(200);
  const auto nominal = numeric_robot(campaign.loop.chain);
  CalibrationOptions options;
  options.pose_weights = PoseWeights::Estimated;
  for (const Prior prior : {Prior::None, Prior::Relevance}) {  // least squares, and the CLI's default for a loop
    options.prior = prior;
    options.terms = JointTermSet::None;
    const LoopCalibration geometric = calibrate_loop(*nominal, fit, options);
    options.terms = JointTermSet::Harmonics;
    const LoopCalibration c = calibrate_loop(*nominal, fit, options);
    ASSERT_FALSE(c.chain.joint_terms.empty()) << to_string(prior);
    const double without = loop_fit(*nominal, geometric.chain.errors, held_out).position_rms;
    const double with = loop_fit(*nominal, c.chain.errors, held_out, c.chain.joint_terms).position_rms;
    const double noise = 0.5e-3 * std::sqrt(3.0);
    std::cout << "prior " << to_string(prior) << ": held-out target position RMS: geometric " << without << " m, with harmonics "
              << with << " m (noise " << noise << " m)\n";
    EXPECT_LT(with, 2 * noise) << to_string(prior);
    EXPECT_LT(with, 0.8 * without) << to_string(prior);
    for (int j : {3, 5}) {  // the two joints' sine coefficients (a cosine trades with the joint's offset)
      ASSERT_EQ(c.chain.joint_terms.sine.size(), dof);
      EXPECT_NEAR(c.chain.joint_terms.sine[j], truth.sine[j], std::max(3 * c.chain.joint_terms_stddev.sine[j], 2e-4))
          << j << " " << to_string(prior);
    }
  }
  // No compliance on a loop: its gravity basis is the chain's base frame's, link A's, which moves.
  options.terms = JointTermSet::Compliance;
  EXPECT_THROW(calibrate_loop(*nominal, fit, options), std::invalid_argument);
}

}  // namespace

namespace {

using kinegen::testing::true_tree;

// Motion capture of a humanoid: markers on both hands and the head, seen by
// one camera system in its own frame. The shared waist is identified once
// from all three; held-out marker positions land within twice the noise.
TEST(TreeCalibration, MarkersOnThreeLinksInOneInstrumentFrame) {
  const TreeModel tree = load_urdf_tree(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/humanoid_torso.urdf");
  std::mt19937_64 rng(21);
  const TreeModel truth = true_tree(tree, rng);
  const std::vector<std::string> marked = {"left_board", "right_board", "camera_link"};
  std::vector<TreeChain> chains, true_chains;
  for (const std::string& link : marked)
    chains.push_back(tree_chain(tree, "pelvis", link)), true_chains.push_back(tree_chain(truth, "pelvis", link));
  // Each marker 50 mm off its link's origin (unknown to the calibration).
  for (TreeChain& c : true_chains) c.chain.tool = c.chain.tool * translation(0.03, -0.02, 0.035);
  Eigen::Isometry3d sensor_from_world = xyz_rpy({1.5, -0.4, 0.9}, {0.1, -0.2, 2.5});
  std::normal_distribution<double> n(0, 1);
  auto rows_of = [&](int count) {
    std::vector<ChainRows> rows;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      ChainRows r{c, {}};
      const auto true_robot = numeric_robot(true_chains[c].chain);
      for (int i = 0; i < count; ++i) {
        const Eigen::VectorXd q = random_configuration(chains[c].chain, rng);
        r.rows.q.push_back(q);
        r.rows.position.push_back(sensor_from_world * true_robot->fk(q).translation() +
                                  0.3e-3 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
      }
      rows.push_back(r);
    }
    return rows;
  };
  // The waist joints are on all three chains: their rows must share them.
  const std::vector<ChainRows> fit = rows_of(50), held = rows_of(100);
  const TreeCalibration c = calibrate_chains(tree, chains, fit, TreeFrame::Sensor, {});
  int shared = 0;
  for (const TreeUnknown& u : c.unknowns) shared += u.kept && u.chains.size() == 3;
  EXPECT_GT(shared, 3);  // the waist's placements, once for all chains
  for (std::size_t k = 0; k < held.size(); ++k) {
    const auto robot = numeric_robot(chains[k].chain);
    const Measurements world = to_world(held[k].rows, c.world_from_sensor);
    const double after = position_errors(*robot, c.errors[k], world).rms;
    EXPECT_LT(after, 2 * 0.3e-3 * std::sqrt(3.0)) << marked[k] << ": before " << c.rms_before[k];
    EXPECT_GT(c.rms_before[k], 5 * after) << marked[k];
  }
}

}  // namespace

namespace {

// Two hands of the dual-arm torso held, in turn, at the same three sockets
// (positions unknown): both arms and the shared waist identified from the
// contacts alone; every held-out contact of the true robot lands within the
// contacts' play of the identified point.
TEST(TreeCalibration, TwoHandsAtSharedFixedPoints) {
  const TreeModel tree = load_urdf_tree(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/dual_arm_torso.urdf");
  std::mt19937_64 rng(8);
  const TreeModel truth = true_tree(tree, rng);
  std::vector<TreeChain> chains = {tree_chain(tree, "base_link", "left_tool"), tree_chain(tree, "base_link", "right_tool")};
  const std::vector<NamedPoint> sockets = {{"a", {0.55, 0.0, 1.05}}, {"b", {0.6, 0.15, 1.2}}, {"c", {0.5, -0.15, 0.95}}};
  std::vector<ChainRows> fit, held;
  std::normal_distribution<double> n(0, 1);
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const ChainModel true_chain = tree_chain(truth, "base_link", c == 0 ? "left_tool" : "right_tool").chain;
    const auto plan = plan_point_poses(true_chain, sockets, 24, 3 + c);  // configurations that put the true tool at each socket
    for (std::size_t p = 0; p < sockets.size(); ++p) {
      ChainRows f{c, {}, static_cast<int>(p)}, h{c, {}, static_cast<int>(p)};
      for (std::size_t k = 0; k < plan[p].size(); ++k) {
        Eigen::VectorXd q = plan[p][k];
        for (int i = 0; i < q.size(); ++i) q[i] += 1e-5 * n(rng);  // the play of a ball in a socket, about 0.01 mm
        (k < 16 ? f : h).rows.q.push_back(q);
      }
      fit.push_back(f);
      held.push_back(h);
    }
  }
  const TreeCalibration c = calibrate_chains(tree, chains, fit, TreeFrame::FixedPoints, {});
  ASSERT_EQ(c.points.size(), 3u);
  // The frames both arms share (the base's mount under the waist) move every socket rigidly: the sockets absorb them.
  int shared = 0;
  for (const TreeUnknown& u : c.unknowns) {
    if (u.chains.size() != 2) continue;
    ++shared;
    EXPECT_FALSE(u.kept) << u.name << " of " << u.frame;
    EXPECT_FALSE(u.why.empty()) << u.name << " of " << u.frame;
  }
  EXPECT_GT(shared, 0);
  for (const ChainRows& h : held) {
    const auto robot = numeric_robot(chains[h.chain].chain);
    Measurements at = h.rows;
    at.position.assign(at.size(), c.points[h.point]);
    const double after = position_errors(*robot, c.errors[h.chain], at).rms;
    EXPECT_LT(after, 0.2e-3) << "arm " << h.chain << " point " << h.point << ": before " << c.rms_before[h.chain * 3 + h.point];
  }
}

}  // namespace
