// The symbolic walk along a chain that every derivation shares (derive.cpp):
// the joints' symbols and the frames the walk passes.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

struct JointSymbols {
  GiNaC::ex s, c;  // sine and cosine of the joint angle q + offset (revolute)
  GiNaC::ex q;     // the joint variable (prismatic)
};

// Symbols of every joint (s<i+1>, c<i+1>, q[i]), and in `angle_offset` the
// offsets the generated code adds before sincos (0 where one is folded).
std::vector<JointSymbols> joint_symbols(const ChainModel& model, std::vector<double>& angle_offset);

// Walks the chain once, recording the frames each function needs.
struct ChainWalk {
  std::vector<SymTransform> joint_frames;  // frame in which joint i's axis and origin are fixed
  std::vector<SymTransform> link_frames;   // T_0 .. T_n (only when requested)
  SymTransform tool;
};
ChainWalk walk(Program& program, const ChainModel& model, const std::vector<JointSymbols>& symbols, bool link_frames);

}  // namespace kinegen::gen
