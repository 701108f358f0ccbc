// Fixture for typed tests over generated robots: the robot's model (parsed from
// the source embedded in its generated header) and random configurations.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "kinegen/io/robot_file.hpp"

namespace kinegen::testing {

template <class G>
class GeneratedRobotTest : public ::testing::Test {
 protected:
  using Q = typename G::template JointVector<double>;
  const ChainModel model = parse_robot_text(std::string(G::kSourceText), std::string(G::kSourceFile));
  const double reach = model.reach();

  std::vector<Q> samples(int count, std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::vector<Q> out;
    for (int k = 0; k < count; ++k) out.push_back(random_configuration(model, rng));
    return out;
  }
};

}  // namespace kinegen::testing
