// Random postures of a URDF tree for the tests of its loops: a value for every
// moving tree joint inside its limits, and the values of a loop's joints among them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "kinegen/core/tree_model.hpp"

namespace kinegen::testing {

inline Eigen::VectorXd tree_values(const TreeModel& tree, std::mt19937_64& rng) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tree.joints.size()));
  for (std::size_t t = 0; t < tree.joints.size(); ++t) {
    if (tree.joints[t].moves()) v[t] = std::uniform_real_distribution<double>(tree.joints[t].lower, tree.joints[t].upper)(rng);
  }
  return v;
}

// The loop chain's joint values (its way's order) in a posture of the whole tree.
inline Eigen::VectorXd chain_values(const TreeChain& loop, const Eigen::VectorXd& tree_q) {
  Eigen::VectorXd q(loop.chain.dof());
  for (int k = 0; k < loop.chain.dof(); ++k) q[k] = tree_q[loop.joints[k]];
  return q;
}

// A true tree: every joint origin off by ~1 mm / 0.25 deg (normal draws).
inline TreeModel perturbed_tree(TreeModel tree, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  for (TreeJoint& j : tree.joints) {
    Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
    e.translation() = 1e-3 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    e.linear() =
        Eigen::AngleAxisd(0.25 * M_PI / 180 * n(rng), Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized()).toRotationMatrix();
    j.origin = j.origin * e;
  }
  return tree;
}

}  // namespace kinegen::testing
