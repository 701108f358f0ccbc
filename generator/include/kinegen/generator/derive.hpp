// Symbolic derivation of a chain's kinematics into straight-line programs.
#pragma once

#include <string>
#include <vector>

#include "kinegen/chain_model.hpp"
#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

// How joint i's sine and cosine enter the generated code: the function
// evaluates sin/cos of `angle` (a C++ expression) once, into s<i+1>, c<i+1>.
struct JointTrig {
  int joint;          // 0-based joint index
  std::string angle;  // e.g. "q[0]" or "q[2] + 0.5"
};

struct DerivedKinematics {
  std::vector<JointTrig> trig;  // revolute joints only
  Program fk;                   // outputs pose.rotation(i, j), pose.translation[i]
  Program jacobian;             // outputs J(r, c)
  Program frames;               // outputs frame[k].rotation(i, j), frame[k].translation[i]
};

DerivedKinematics derive(const ChainModel& model);

}  // namespace kinegen::gen
