// The generalized error model (Meggiolaro & Dubowsky; docs/error-model.md): an error
// transform E_k after the base (k = 0) and after every link frame k = 1..n,
//   T(q, eps) = base E_0 A_1(q_1) E_1 ... A_n(q_n) E_n tool,
// six parameters per frame in the order x, y, z, p, r, s: translations along
// x, y, z, then small rotations p about x, r about z, s about y.
#pragma once

#include <string>

#include "kinegen/codegen/error_transform.hpp"

namespace kinegen {

enum class Measurement { Position, Pose };
const char* to_string(Measurement measurement);

// Parameter `index` (0 .. 6(n+1)-1) of the error vector: its frame k (E_k),
// its component, and whether it is a rotation (rad) or a translation (length
// unit). The one place that knows the layout of the error vector.
inline int error_frame(int index) { return index / kErrorsPerFrame; }
inline ErrorComponent error_component(int index) { return static_cast<ErrorComponent>(index % kErrorsPerFrame); }
inline bool is_rotation_parameter(int index) { return error_component(index) >= kErrP; }
// The number of error parameters of an n-joint chain: 6(n+1).
inline int error_parameter_count(int dof) { return kErrorsPerFrame * (dof + 1); }

// "eps_x0", "eps_s6", ...: the name of parameter `index`.
std::string error_parameter_name(int index);

}  // namespace kinegen
