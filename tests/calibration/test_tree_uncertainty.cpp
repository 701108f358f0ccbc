// The uncertainties of a tree's calibration along several chains: the
// instrument's frame (--tree-points --frame sensor) and the fixed points
// (--tree-contacts) get their standard deviations from the solve's one
// covariance, as the chain modes' sensor frames and fixed points do. Checked
// against what they claim to be: the spread of the estimates when the same
// campaign (the same true robot, the same configurations) is measured again
// with other noise draws.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/tree.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "tree_values.hpp"

namespace {

using namespace kinegen;
using kinegen::testing::true_tree;

const std::string kDualArm = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/dual_arm_torso.urdf";
constexpr int kDraws = 16;

// Each component's spread over the draws against the mean claimed deviation:
// every claim is positive and the spread agrees with it (16 draws: the
// spread's own sampling error is about 18%).
template <int N>
void expect_spread_matches(const std::vector<Eigen::Matrix<double, N, 1>>& estimates,
                           const std::vector<Eigen::Matrix<double, N, 1>>& claimed, const std::string& what) {
  Eigen::Matrix<double, N, 1> mean = Eigen::Matrix<double, N, 1>::Zero(), sigma = mean, spread = mean;
  for (std::size_t k = 0; k < estimates.size(); ++k) mean += estimates[k], sigma += claimed[k];
  mean /= static_cast<double>(estimates.size()), sigma /= static_cast<double>(estimates.size());
  for (const auto& e : estimates) spread += (e - mean).cwiseAbs2();
  spread = (spread / static_cast<double>(estimates.size() - 1)).cwiseSqrt();
  double pooled = 0;
  for (int i = 0; i < N; ++i) {
    ASSERT_GT(sigma[i], 0) << what << " " << i;
    EXPECT_GT(spread[i] / sigma[i], 0.45) << what << " " << i << ": spread " << spread[i] << ", claimed " << sigma[i];
    EXPECT_LT(spread[i] / sigma[i], 2.2) << what << " " << i << ": spread " << spread[i] << ", claimed " << sigma[i];
    pooled += std::pow(spread[i] / sigma[i], 2) / N;
  }
  std::cout << what << ": RMS of spread / claimed deviation over " << N << " components and " << estimates.size()
            << " noise draws: " << std::sqrt(pooled) << "\n";
  EXPECT_GT(std::sqrt(pooled), 0.7) << what;
  EXPECT_LT(std::sqrt(pooled), 1.4) << what;
}

// Markers on both tools of the dual-arm torso seen in one instrument's own
// frame: the frame's six deviations are the spread of its estimate.
TEST(TreeUncertainty, TheInstrumentsFrameDeviationsAreItsSpreadOverNoiseDraws) {
  const TreeModel tree = load_urdf_tree(kDualArm);
  std::mt19937_64 rng(5);
  const TreeModel truth = true_tree(tree, rng);
  const std::vector<std::string> tools = {"left_tool", "right_tool"};
  std::vector<TreeChain> chains;
  std::vector<std::unique_ptr<Robot>> true_robots;
  std::vector<std::vector<Eigen::VectorXd>> qs(tools.size());
  for (std::size_t c = 0; c < tools.size(); ++c) {
    chains.push_back(tree_chain(tree, "base_link", tools[c]));
    ChainModel t = tree_chain(truth, "base_link", tools[c]).chain;
    t.tool = t.tool * translation(0.03, -0.02, 0.04);  // a marker off the tool's origin
    true_robots.push_back(numeric_robot(t));
    for (int k = 0; k < 30; ++k) qs[c].push_back(random_configuration(chains[c].chain, rng));
  }
  const Eigen::Isometry3d sensor_from_world = xyz_rpy({1.2, -0.3, 0.8}, {0.2, -0.1, 1.1});
  std::vector<Eigen::Matrix<double, 6, 1>> estimates, claimed;
  for (int draw = 0; draw < kDraws; ++draw) {
    std::mt19937_64 noise(100 + draw);
    std::normal_distribution<double> n(0, 0.3e-3);
    std::vector<ChainRows> rows;
    for (std::size_t c = 0; c < tools.size(); ++c) {
      ChainRows r{c, {}};
      for (const Eigen::VectorXd& q : qs[c]) {
        r.rows.q.push_back(q);
        r.rows.position.push_back(sensor_from_world * true_robots[c]->fk(q).translation() +
                                  Eigen::Vector3d(n(noise), n(noise), n(noise)));
      }
      rows.push_back(r);
    }
    const TreeCalibration cal = calibrate_chains(tree, chains, rows, TreeFrame::Sensor, {});
    Eigen::Matrix<double, 6, 1> s;
    s << so3::log(cal.world_from_sensor.linear()), cal.world_from_sensor.translation();  // the solve's parameters
    estimates.push_back(s);
    claimed.push_back(cal.frame_stddev);
  }
  expect_spread_matches<6>(estimates, claimed, "the instrument's frame");
}

// Both hands of the dual-arm torso at three sockets of unknown position (the true tree's plan, 16 contacts per
// tool and socket), each contact missing its socket by `noise` per coordinate (as simulate --tree-tool draws
// them: one least-squares step of the tool's joints).
struct Contacts {
  TreeModel tree = load_urdf_tree(kDualArm);
  std::vector<TreeChain> chains = {tree_chain(tree, "base_link", "left_tool"), tree_chain(tree, "base_link", "right_tool")};
  std::vector<NamedPoint> sockets = {{"a", {0.55, 0.0, 1.05}}, {"b", {0.6, 0.15, 1.2}}, {"c", {0.5, -0.15, 0.95}}};
  std::vector<std::vector<std::vector<Eigen::VectorXd>>> plans;
  std::vector<std::unique_ptr<Robot>> true_robots;
  explicit Contacts(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const TreeModel truth = true_tree(tree, rng);
    for (std::size_t c = 0; c < chains.size(); ++c) {
      const ChainModel true_chain = tree_chain(truth, "base_link", chains[c].chain.urdf_tip).chain;
      plans.push_back(plan_point_poses(true_chain, sockets, 16, 3 + c));
      true_robots.push_back(numeric_robot(true_chain));
    }
  }
  std::vector<ChainRows> rows(double noise, std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0, noise);
    std::vector<ChainRows> out;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      for (std::size_t p = 0; p < sockets.size(); ++p) {
        ChainRows r{c, {}, static_cast<int>(p)};
        for (Eigen::VectorXd q : plans[c][p]) {
          const Eigen::MatrixXd J = true_robots[c]->jacobian(q).topRows(3);
          q += J.completeOrthogonalDecomposition().solve(Eigen::Vector3d(n(rng), n(rng), n(rng)));
          r.rows.q.push_back(q);
        }
        out.push_back(r);
      }
    }
    return out;
  }
};

// At 0.1 mm per coordinate the contacts keep the tools apart: the fit's spread is the noise's (not the
// zero-spread solution where a common scale shrinks every length and socket onto the base), the sockets come
// out near where they are, and the held-out spread is near the noise floor. The scale is the gauge the contacts
// cannot see without a known distance: one length is held, and the output says so.
TEST(TreeContacts, ContactsAtATenthOfAMillimetreKeepTheToolsApart) {
  const Contacts s(8);
  const double noise = 1e-4, floor = noise * std::sqrt(3.0);
  const TreeCalibration cal = calibrate_chains(s.tree, s.chains, s.rows(noise, 200), TreeFrame::FixedPoints, {});
  double squares = 0, count = 0;
  for (std::size_t r = 0; r < cal.residuals_after.size(); ++r) {
    for (double d : cal.residuals_after[r]) squares += d * d, ++count;
  }
  std::cout << "fit spread RMS " << std::sqrt(squares / count) << " m (noise floor " << floor << " m)\n";
  EXPECT_GT(std::sqrt(squares / count), 0.5 * floor);
  for (std::size_t p = 0; p < s.sockets.size(); ++p) {
    // Up to the gauges the contacts leave (the waist's placement, the held length): centimetres, not metres.
    EXPECT_LT((cal.points[p] - s.sockets[p].position).norm(), 0.02) << s.sockets[p].name << ": " << cal.points[p].transpose();
  }
  bool scale = false;
  for (const TreeUnknown& u : cal.unknowns) scale = scale || u.why.find("common scale") != std::string::npos;
  EXPECT_TRUE(scale);
  // Held out: the same true tree's other contacts, through the calibrated chains.
  const std::vector<ChainRows> held = s.rows(noise, 300);
  squares = count = 0;
  for (const ChainRows& r : held) {
    const auto robot = numeric_robot(s.chains[r.chain].chain);
    for (const Eigen::VectorXd& q : r.rows.q) {
      squares += (robot->fk_errors(q, cal.errors[r.chain]).translation() - cal.points[r.point]).squaredNorm(), ++count;
    }
  }
  std::cout << "held-out distance from the identified sockets, RMS " << std::sqrt(squares / count) << " m\n";
  EXPECT_LT(std::sqrt(squares / count), 2 * floor);
}

// Each socket's deviations are its estimate's spread over noise draws of the same contacts (0.1 mm).
TEST(TreeUncertainty, TheFixedPointsDeviationsAreTheirSpreadOverNoiseDraws) {
  const Contacts s(8);
  std::vector<Eigen::Matrix<double, 9, 1>> estimates, claimed;
  for (int draw = 0; draw < kDraws; ++draw) {
    const TreeCalibration cal = calibrate_chains(s.tree, s.chains, s.rows(1e-4, 200 + draw), TreeFrame::FixedPoints, {});
    ASSERT_EQ(cal.point_stddev.size(), s.sockets.size());
    Eigen::Matrix<double, 9, 1> e, d;
    for (std::size_t p = 0; p < s.sockets.size(); ++p)
      e.segment<3>(3 * p) = cal.points[p], d.segment<3>(3 * p) = cal.point_stddev[p];
    estimates.push_back(e);
    claimed.push_back(d);
  }
  expect_spread_matches<9>(estimates, claimed, "the fixed points");
}

}  // namespace
