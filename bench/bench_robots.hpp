// What the benchmark files share: a compiled-in robot's model (parsed from the
// source its header embeds), the robot through the Robot interface, and a pool
// of random configurations inside the limits, cycled so that nothing is
// constant-folded.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/generated_robot.hpp"

namespace kinegen::bench {

constexpr int kPool = 1024;

template <class G>
const ChainModel& model_of() {
  static const ChainModel model = generated_model<G>();
  return model;
}

// The robot through the Robot interface, by its generated code (compiled in here, by name or not).
template <class G>
std::unique_ptr<Robot> robot_of() {
  return std::make_unique<GeneratedRobot<G>>(model_of<G>());
}

template <class G>
const std::vector<typename G::template JointVector<double>>& pool() {
  static const auto configurations = [] {
    std::mt19937_64 rng(42);
    std::vector<typename G::template JointVector<double>> out;
    for (int k = 0; k < kPool; ++k) out.push_back(random_configuration(model_of<G>(), rng));
    return out;
  }();
  return configurations;
}

}  // namespace kinegen::bench
