// The generalized error model's per-frame transform, as generated code
// evaluates it (kinegen/core/error_model.hpp names the parameters): six
// parameters per frame in the order x, y, z, p, r, s: translations along x, y,
// z, then small rotations p about x, r about z, s about y.
#pragma once

#include <cmath>

#include "kinegen/codegen/pose.hpp"

namespace kinegen {

inline constexpr int kErrorsPerFrame = 6;
enum ErrorComponent { kErrX = 0, kErrY, kErrZ, kErrP, kErrR, kErrS };
inline constexpr const char* kErrorComponentNames = "xyzprs";

// The exact rigid error transform of one frame: translation (x, y, z) and the
// rotation whose rotation vector is (p, s, r) about (x, y, z). Its first-order
// part is [[1, -r, s, x], [r, 1, -p, y], [-s, p, 1, z]]. Works for double and
// ceres::Jet (the small-angle branch keeps derivatives exact at zero).
template <class Scalar>
Pose<Scalar> error_transform(const Scalar* e) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Scalar wx = e[kErrP], wy = e[kErrS], wz = e[kErrR];
  const Scalar theta2 = wx * wx + wy * wy + wz * wz;
  Scalar a, b;  // sin(theta)/theta and (1 - cos(theta))/theta^2
  if (theta2 < Scalar(1e-8)) {
    a = Scalar(1.0) - theta2 / Scalar(6.0) + theta2 * theta2 / Scalar(120.0);
    b = Scalar(0.5) - theta2 / Scalar(24.0) + theta2 * theta2 / Scalar(720.0);
  } else {
    const Scalar theta = sqrt(theta2);
    a = sin(theta) / theta;
    b = (Scalar(1.0) - cos(theta)) / theta2;
  }
  Pose<Scalar> E;
  E.rotation << Scalar(1.0) - b * (wy * wy + wz * wz), b * wx * wy - a * wz, b * wx * wz + a * wy, b * wx * wy + a * wz,
      Scalar(1.0) - b * (wx * wx + wz * wz), b * wy * wz - a * wx, b * wx * wz - a * wy, b * wy * wz + a * wx,
      Scalar(1.0) - b * (wx * wx + wy * wy);
  E.translation << e[kErrX], e[kErrY], e[kErrZ];
  return E;
}

}  // namespace kinegen
