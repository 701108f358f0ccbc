// Random postures of a URDF tree for the tests of its loops: a value for every
// moving tree joint inside its limits, the values of a loop's joints among them, and a true tree.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "kinegen/core/tree_model.hpp"
#include "kinegen/report/tree_simulation.hpp"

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

// A true tree as simulate draws one (drawn_true_tree), every joint off by the 1 mm / 0.25 deg.
inline TreeModel true_tree(const TreeModel& tree, std::mt19937_64& rng) {
  std::vector<int> every(tree.joints.size());
  for (std::size_t t = 0; t < every.size(); ++t) every[t] = static_cast<int>(t);
  return report::drawn_true_tree(tree, every, 1e-3, 0.25 * M_PI / 180, rng);
}

}  // namespace kinegen::testing
