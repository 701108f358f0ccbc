// Fixture for typed tests over generated robots: the robot's model (parsed from
// the source embedded in its generated header) and random configurations.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kinegen/io/robot_file.hpp"

namespace kinegen::testing {

// Largest joint difference of two configurations of G, revolute joints modulo 2 pi.
template <class G, class A, class B>
double joint_distance(const A& a, const B& b) {
  double worst = 0;
  for (int i = 0; i < G::kDof; ++i) {
    const double d = a[i] - b[i];
    worst = std::max(worst, G::kJointTypes[i] == JointType::Revolute ? std::abs(std::remainder(d, 2 * M_PI)) : std::abs(d));
  }
  return worst;
}

template <class G>
class GeneratedRobotTest : public ::testing::Test {
 protected:
  using Q = typename G::template JointVector<double>;
  const ChainModel model = generated_model<G>();  // along its chain (a loop's too)
  const double reach = model.reach();

  std::vector<Q> samples(int count, std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::vector<Q> out;
    for (int k = 0; k < count; ++k) out.push_back(random_configuration(model, rng));
    return out;
  }
};

}  // namespace kinegen::testing
