// Symbolic derivation of a chain's kinematics into straight-line programs.
#pragma once

#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

struct DerivedKinematics {
  // Generated functions evaluate s<i+1> = sin(q[i] + angle_offset[i]) and
  // c<i+1> likewise, for all joints at once. An offset that is a multiple of
  // 90 degrees is folded into the expressions instead, and its entry is 0.
  std::vector<double> angle_offset;
  Program fk;                              // outputs the pose `pose`
  Program jacobian;                        // outputs the matrix J, 6 x n
  Program frames;                          // outputs the poses frame[0] .. frame[n]
  Program links;                           // outputs the poses link[i]: the local transform A_{i+1}(q)
  Program base, tool;                      // constant: output the pose `pose`
  Program error_jacobian_pose;             // outputs the matrix J, 6 x 6(n+1)
  Program identification_matrix_position;  // outputs the matrix G, 3 x the kept position columns
  Program identification_matrix_pose;      // outputs the matrix G, 6 x the kept pose columns
};

// `position` and `pose` say which error parameters are kept for each measurement.
DerivedKinematics derive(const ChainModel& model, const IdentifiabilityReport& position, const IdentifiabilityReport& pose);

// A calibrated file's joint terms (JointTerms, kinematics/joint_terms.hpp) over
// the commanded joints q: `offsets` outputs the vector delta, delta[i] the change
// the terms make to joint i; `derivative` outputs delta and the matrix D,
// D(i, j) = d delta_i / d q_j.
// Derived on joint_term_geometry(model), the lever arms of the identification;
// coefficients that are zero give no code.
struct DerivedJointTerms {
  std::vector<double> angle_offset;  // as in DerivedKinematics
  Program offsets, derivative;
};
DerivedJointTerms derive_joint_terms(const ChainModel& model);

// Every frame of the chain, the poses frame[0] (the base) .. frame[n] (after
// joint n), then the tool pose as frame[n + 1]. The JavaScript target
// (emit_js.hpp) is printed from it.
struct DerivedFrames {
  std::vector<double> angle_offset;  // as in DerivedKinematics
  Program program;
};
DerivedFrames derive_frames(const ChainModel& model);

}  // namespace kinegen::gen
