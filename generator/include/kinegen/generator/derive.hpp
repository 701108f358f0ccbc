// Symbolic derivation of a chain's kinematics into straight-line programs.
#pragma once

#include <string>
#include <vector>

#include "kinegen/chain_model.hpp"
#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

struct DerivedKinematics {
  // Generated functions evaluate s<i+1> = sin(q[i] + angle_offset[i]) and
  // c<i+1> likewise, for all joints at once. An offset that is a multiple of
  // 90 degrees is folded into the expressions instead, and its entry is 0.
  std::vector<double> angle_offset;
  Program fk;                   // outputs pose.rotation(i, j), pose.translation[i]
  Program jacobian;             // outputs J(r, c)
  Program frames;               // outputs frame[k].rotation(i, j), frame[k].translation[i]
};

DerivedKinematics derive(const ChainModel& model);

}  // namespace kinegen::gen
