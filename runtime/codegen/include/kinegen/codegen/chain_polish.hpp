// Newton polish of inverse-kinematics candidates on a 6-joint serial chain,
// several candidates at once in SIMD lanes (8 with AVX-512, 4 with AVX2, else
// 2), chosen at run time whatever the including file's own flags: generated
// ik() and the run-time closed forms check every candidate here, and polish
// those the algebra left beyond the tolerance. A calibrated arm's candidates
// come from its nominal structure's closed form and are polished on the
// calibrated chain (docs/ik.md, "Calibrated arms").
//
// The chain is data (its constant transforms), not code: one compiled kernel
// per instruction level serves every robot. Per step it evaluates the pose and
// the Jacobian together (the joint axes fall out of the forward pass), solves
// the 6 x 6 system by elimination with partial pivoting lane by lane, and
// turns each joint's sine and cosine by the step (no trigonometric calls).
// Compiled in libkinegen_codegen (src/chain_polish*.cpp).
#pragma once

namespace kinegen::polish {

inline constexpr int kJoints = 6;
inline constexpr int kMaxCandidates = 24;  // the general 6R elimination's candidates

// fk = C[0] M(x_1) C[1] M(x_2) ... M(x_6) C[6], with M(x) a rotation about z by x
// (revolute joint) or a translation along z by x (prismatic); x_j is joint j's
// motion, q_j + offset_j. C[k] is [R | t] row by row.
struct Chain {
  double C[kJoints + 1][12] = {};
  unsigned prismatic = 0;       // bit j set: joint j + 1 is prismatic
  double reach = 1;             // positions are compared in reaches
  double offset[kJoints] = {};  // x_j = q_j + offset_j
};

struct Candidates {
  int count = 0;
  // In: joint j's motion of candidate k. Revolute: the angle atan2(y, x) (any
  // common positive scale); prismatic: the travel y (x unused).
  double y[kJoints][kMaxCandidates], x[kJoints][kMaxCandidates];
  // Out, per candidate:
  double q[kJoints][kMaxCandidates];     // joint values (revolute ones in [-pi, pi])
  double step[kJoints][kMaxCandidates];  // what the Newton steps added to each motion (rad or length unit)
  double position[kMaxCandidates];       // |p(q) - p_target| at the end (length unit)
  double rotation[kMaxCandidates];       // sine of the angle of R(q) R_target^T (the angle, below 1e-8 rad)
  int steps[kMaxCandidates];             // Newton steps taken; -1: not within the tolerance after max_steps
  double first_step[kMaxCandidates];     // the largest joint change of the first step (0: none was needed)
  double contraction[kMaxCandidates];    // error after the first step / (error before)^2 (0: fewer than 2 evaluations)
};

struct Options {
  double tolerance = 1e-10;  // position in reaches, rotation in rad
  int max_steps = 4;
};

// Evaluates every candidate on the chain against `target` ([R | t] row by row),
// takes Newton steps on those beyond the tolerance, and writes their joint
// values. The arrays are read and written whole vectors at a time up to the
// count rounded up to 8 (what is there beyond the count is not used).
void polish(const Chain& chain, const double (&target)[12], const Options& options, Candidates& candidates);

}  // namespace kinegen::polish
