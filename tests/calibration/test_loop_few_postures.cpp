// A head camera campaign is often a dozen postures. With so few, kinegen's
// loop calibration (the CLI's options for a loop: relevance prior, estimated
// pose weights) must beat the models a user would otherwise take, solved here
// by their own Gauss-Newton on the numeric reference (no calibration code):
// the two mounts with every joint's zero offset, and 6-D errors in every frame
// of the loop with a weak Gaussian prior (10 mm, 2 deg). It must also come
// near the Bayes estimate, the same model with the prior the hidden errors
// were drawn from: within 10 % on random postures, 20 % on nearby ones.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cstdio>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/loop.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace {

using namespace kinegen;
constexpr double kDeg = M_PI / 180;

// The target pose's residual, scaled by the noise: position then rotation,
// with the joints at q + offsets.
Eigen::VectorXd scaled_residuals(const Robot& robot, const Eigen::VectorXd& eps, const Eigen::VectorXd& offsets,
                                 const Measurements& m, const Eigen::Vector2d& noise) {
  Eigen::VectorXd r(6 * m.size());
  for (std::size_t k = 0; k < m.size(); ++k) {
    const Eigen::Isometry3d T = robot.fk_errors(m.q[k] + offsets, eps);
    r.segment<3>(6 * k) = (m.position[k] - T.translation()) / noise[0];
    r.segment<3>(6 * k + 3) = so3::log(so3::exp(m.rotation[k]) * T.linear().transpose()) / noise[1];
  }
  return r;
}

// Gauss-Newton with a numeric Jacobian on the unknowns u = [eps; offsets]
// that `free` selects, a zero-mean Gaussian prior of precision `precision`
// on each (0: none).
struct Reference {
  Eigen::VectorXd eps, offsets;
};
Reference reference_fit(const Robot& robot, const Measurements& m, const Eigen::Vector2d& noise, const std::vector<int>& free,
                        const Eigen::VectorXd& precision) {
  const int n = 6 * (robot.model().dof() + 1), dof = robot.model().dof();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n + dof);
  const auto residuals = [&](const Eigen::VectorXd& v) { return scaled_residuals(robot, v.head(n), v.tail(dof), m, noise); };
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Eigen::VectorXd r = residuals(u);
    Eigen::MatrixXd J(r.size(), free.size());
    for (std::size_t i = 0; i < free.size(); ++i) {
      Eigen::VectorXd v = u;
      v[free[i]] += 1e-7;
      J.col(static_cast<Eigen::Index>(i)) = (r - residuals(v)) / 1e-7;  // d prediction
    }
    Eigen::MatrixXd A = J.transpose() * J;
    Eigen::VectorXd g = J.transpose() * r;
    for (std::size_t i = 0; i < free.size(); ++i) A(i, i) += precision[i], g[i] -= precision[i] * u[free[i]];
    // The least-squares models have directions the poses do not see (a joint's
    // offset and a mount's rotation about the same axis): the minimum-norm step.
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver(A);
    solver.setThreshold(1e-10);
    const Eigen::VectorXd step = solver.solve(g);
    for (std::size_t i = 0; i < free.size(); ++i) u[free[i]] += step[static_cast<Eigen::Index>(i)];
  }
  return {u.head(n), u.tail(dof)};
}

// 6-D errors in every frame with a prior of `t` (length) and `r` (rad) per coordinate.
Reference every_frame(const Robot& robot, const Measurements& m, const Eigen::Vector2d& noise, double t, double r) {
  std::vector<int> free;
  Eigen::VectorXd precision(6 * (robot.model().dof() + 1));
  for (int i = 0; i < precision.size(); ++i) free.push_back(i), precision[i] = 1 / std::pow(i % 6 < 3 ? t : r, 2);
  return reference_fit(robot, m, noise, free, precision);
}

// The two mounts (E_0, E_n) and every joint's zero offset, least squares.
Reference joint_offsets(const Robot& robot, const Measurements& m, const Eigen::Vector2d& noise) {
  const int n = 6 * (robot.model().dof() + 1);
  std::vector<int> free;
  for (int i = 0; i < 6; ++i) free.push_back(i), free.push_back(n - 6 + i);
  for (int j = 0; j < robot.model().dof(); ++j) free.push_back(n + j);
  return reference_fit(robot, m, noise, free, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free.size())));
}

// Held-out position and rotation RMS of a model, summed into `sum` / count.
void add_score(const Robot& robot, const Reference& model, const Measurements& held, double count, Eigen::Vector2d& sum) {
  const Eigen::VectorXd r = scaled_residuals(robot, model.eps, model.offsets, held, Eigen::Vector2d(1, 1));
  double position = 0, rotation = 0;
  for (Eigen::Index k = 0; k < r.size(); k += 6)
    position += r.segment<3>(k).squaredNorm(), rotation += r.segment<3>(k + 3).squaredNorm();
  const double rows = static_cast<double>(held.size());
  sum += Eigen::Vector2d(std::sqrt(position / rows), std::sqrt(rotation / rows)) / count;
}

// Held-out scores, each the mean RMS over `campaigns` (position, rotation).
struct Comparison {
  Eigen::Vector2d ours = Eigen::Vector2d::Zero(), offsets = ours, weak = ours, oracle = ours;
};

// Campaigns of 12 fit and 200 exact held-out postures, each posture from `draw`
// (given the campaign's centre posture and its generator).
template <class Draw>
Comparison compare(const TreeChain& loop, const Draw& draw, const char* what) {
  const auto robot = numeric_robot(loop.chain);
  SimulationOptions sim;
  sim.kind = Measurement::Pose;
  sim.noise = 0.5e-3;
  sim.rotation_noise = 0.1 * kDeg;
  const Eigen::Vector2d noise(sim.noise, sim.rotation_noise);
  SimulationOptions exact = sim;
  exact.noise = exact.rotation_noise = 0;
  Comparison c;
  const int campaigns = 6;
  const Eigen::VectorXd no_offsets = Eigen::VectorXd::Zero(loop.chain.dof());
  for (int seed = 0; seed < campaigns; ++seed) {
    std::mt19937_64 rng(100 + seed);
    const Eigen::VectorXd truth = draw_errors(loop.chain, 1e-3, 0.25 * kDeg, rng), centre = random_configuration(loop.chain, rng);
    std::vector<Eigen::VectorXd> q_fit, q_held;
    for (int i = 0; i < 12; ++i) q_fit.push_back(draw(centre, rng));
    for (int i = 0; i < 200; ++i) q_held.push_back(draw(centre, rng));
    const Measurements fit = simulate_measurements(*robot, truth, q_fit, sim, rng);
    const Measurements held = simulate_measurements(*robot, truth, q_held, exact, rng);
    CalibrationOptions options;  // the CLI's for a loop
    options.pose_weights = PoseWeights::Estimated;
    options.prior = Prior::Relevance;
    add_score(*robot, {calibrate_loop(*robot, fit, options).chain.errors, no_offsets}, held, campaigns, c.ours);
    add_score(*robot, joint_offsets(*robot, fit, noise), held, campaigns, c.offsets);
    add_score(*robot, every_frame(*robot, fit, noise, 10e-3, 2 * kDeg), held, campaigns, c.weak);
    // The Bayes estimate: the prior the errors were drawn from.
    add_score(*robot, every_frame(*robot, fit, noise, 1e-3, 0.25 * kDeg), held, campaigns, c.oracle);
  }
  std::printf(
      "%s: held-out target pose, mean RMS of %d campaigns of 12 postures (mm, mrad): kinegen %.3f %.3f | joint "
      "offsets %.3f %.3f | every frame, weak prior %.3f %.3f | every frame, the errors' own prior %.3f %.3f\n",
      what, campaigns, c.ours[0] * 1e3, c.ours[1] * 1e3, c.offsets[0] * 1e3, c.offsets[1] * 1e3, c.weak[0] * 1e3, c.weak[1] * 1e3,
      c.oracle[0] * 1e3, c.oracle[1] * 1e3);
  return c;
}

TreeChain head_camera_loop() {
  const TreeModel tree = load_urdf_tree(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf");
  return tree_chain(tree, "camera_optical_frame", "right_board");
}

TEST(LoopFewPostures, ADozenRandomPosturesBeatJointOffsetsAndAWeakPriorOnEveryFrame) {
  const TreeChain loop = head_camera_loop();
  const Comparison c = compare(
      loop, [&](const Eigen::VectorXd&, std::mt19937_64& rng) { return random_configuration(loop.chain, rng); }, "random");
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(c.ours[i], c.offsets[i]) << i;
    EXPECT_LT(c.ours[i], c.weak[i]) << i;
    EXPECT_LT(c.ours[i], 1.1 * c.oracle[i]) << i;
  }
}

// As a head camera campaign is: postures near one another (each joint within
// 0.3 rad of the campaign's centre), held out in the same region.
TEST(LoopFewPostures, ADozenNearbyPosturesBeatJointOffsetsAndAWeakPriorOnEveryFrame) {
  const TreeChain loop = head_camera_loop();
  const Comparison c = compare(
      loop,
      [](const Eigen::VectorXd& centre, std::mt19937_64& rng) {
        std::uniform_real_distribution<double> near(-0.3, 0.3);
        Eigen::VectorXd q = centre;
        for (Eigen::Index j = 0; j < q.size(); ++j) q[j] += near(rng);
        return q;
      },
      "nearby");
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(c.ours[i], c.offsets[i]) << i;
    EXPECT_LT(c.ours[i], c.weak[i]) << i;
    EXPECT_LT(c.ours[i], 1.2 * c.oracle[i]) << i;
  }
}

}  // namespace
