// orocos-KDL's ChainIkSolverPos_LMA behind an interface that passes no Eigen
// type (kdl_lma.cpp alone includes its solver headers).
#pragma once

#include <kdl/chain.hpp>
#include <memory>

namespace kinegen::bench {

class KdlLma {
 public:
  // `scale` multiplies every length (KDL's LMA is not scale invariant: give it metres).
  explicit KdlLma(const KDL::Chain& chain, double scale = 1.0);
  ~KdlLma();
  // Target as a row-major 3 x 4 [R | p] in the chain's units. Returns KDL's error code (>= 0 success).
  int solve(const double* q_init, const double* target, double* q_out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kinegen::bench
