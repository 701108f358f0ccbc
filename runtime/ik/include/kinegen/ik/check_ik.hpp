// The generated closed-form IK of a robot against the run-time solver of the
// same model (`kinegen check`, docs/ik.md): at random configurations q, every
// solution of ik(fk(q)) must reach fk(q), q itself must be among them, and
// the solution count must equal ClosedFormIk's.
#pragma once

#include <cstdint>

#include "kinegen/kinematics/check.hpp"

namespace kinegen {

// "ik": the largest fk(ik(T)) residual, the count mismatches and the missed
// configurations. It passes with residuals within 1e-9 of the reach and 1e-9
// rad, nothing missed, and at most 1 % count mismatches (near a singularity two
// branches merge under rounding in one solver and not the other). A calibrated
// arm's counts are also compared with its exact method's (exact_mismatches,
// at most 1 % too). A robot without generated closed form is not checked:
// `note` says why, and it passes.
FunctionAgreement check_ik(const Robot& generated, int samples, std::uint64_t seed);

}  // namespace kinegen
