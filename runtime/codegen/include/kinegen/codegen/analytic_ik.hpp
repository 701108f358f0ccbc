// What generated ik() functions return, and the one step they share: turning
// candidates (a sine-cosine pair per joint) into joint values, checking them by
// FK, polishing those the algebra left beyond the tolerance, moving them into
// the joint limits by whole turns and keeping the distinct ones. Fixed-size: no
// allocation; angles and FK checks go through SIMD lanes together.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "kinegen/codegen/batch.hpp"
#include "kinegen/codegen/ik_solution.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/codegen/pose.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/codegen/trig.hpp"
#include "kinegen/codegen/types.hpp"

namespace kinegen {

template <int N, int Capacity>
struct AnalyticIkSolutions {
  std::array<IkSolutionOf<N>, Capacity> solution;
  int count = 0;
  // Set when the closed form cannot decide for this target (the general
  // elimination losing rank): the caller falls back to a numeric search.
  const char* failure = nullptr;
  const IkSolutionOf<N>* begin() const { return solution.data(); }
  const IkSolutionOf<N>* end() const { return solution.data() + count; }
};

// Candidate solutions as the algebra produces them: joint j's angle is
// atan2(y[j], x[j]) (any common positive scale), a prismatic joint's travel is y[j].
template <int N, int Capacity = 16>
struct IkCandidates {
  double y[N][Capacity], x[N][Capacity];
  bool wrist_singular[Capacity], shoulder_singular[Capacity];
  int count = 0;
  void add(const double (&ys)[N], const double (&xs)[N], bool wrist, bool shoulder) {
    if (count == Capacity) return;
    for (int j = 0; j < N; ++j) y[j][count] = ys[j], x[j][count] = xs[j];
    wrist_singular[count] = wrist;
    shoulder_singular[count] = shoulder;
    ++count;
  }
};

namespace ik_detail {

// The angle in [-pi, pi]. The fast path matters: std::remainder costs as much
// as the rest of an IK solution.
inline double wrap(double angle) {
  if (angle >= -M_PI && angle <= M_PI) return angle;
  if (angle > M_PI && angle <= 3 * M_PI) return angle - 2 * M_PI;
  if (angle < -M_PI && angle >= -3 * M_PI) return angle + 2 * M_PI;
  return std::remainder(angle, 2 * M_PI);
}

// A joint value moved by whole turns into [lower, upper] where one fits
// (revolute joints; the pose is unchanged); returns whether it is inside.
inline bool fit_joint_limits(double& q, JointType type, double lower, double upper) {
  lower -= 1e-12;
  upper += 1e-12;
  if (type == JointType::Revolute && (q < lower || q > upper)) {
    for (double turn : {-2 * M_PI, 2 * M_PI, -4 * M_PI, 4 * M_PI}) {
      if (q + turn >= lower && q + turn <= upper) {
        q += turn;
        break;
      }
    }
  }
  return q >= lower && q <= upper;
}

// |a - b|, modulo 2 pi for revolute joints.
inline double joint_distance(double a, double b, JointType type) {
  return type == JointType::Revolute ? std::abs(wrap(a - b)) : std::abs(a - b);
}

// Whether q differs from every solution in `existing` by at least 1e-6 in some
// joint (revolute joints modulo 2 pi): the one rule for distinct IK solutions,
// used by generated ik() and the run-time solvers.
template <class Solutions, class Q, class TypeOf>
bool distinct_from(const Solutions& existing, const Q& q, int dof, TypeOf type_of) {
  for (const auto& other : existing) {
    double largest = 0;
    for (int i = 0; i < dof; ++i) largest = std::max(largest, joint_distance(other.q[i], q[i], type_of(i)));
    if (largest < 1e-6) return false;
  }
  return true;
}

// Solutions x of a cos x + b sin x + c = 0 as (cos x, sin x), x = atan2(b, a)
// +- acos(-c / r): none when a = b = 0 or |c| > r (1 + 1e-9) (rounding at the
// tangent counts as touching), one when the two coincide.
inline int harmonic_roots(double a, double b, double c, double (&cosines)[2], double (&sines)[2]) {
  const double r = std::sqrt(a * a + b * b);
  if (!(r > 0) || !(std::abs(c) <= r * (1 + 1e-9))) return 0;
  const double k = std::clamp(-c / r, -1.0, 1.0), spread = std::sqrt(1 - k * k), ca = a / r, sa = b / r;
  cosines[0] = ca * k - sa * spread;
  sines[0] = sa * k + ca * spread;
  cosines[1] = ca * k + sa * spread;
  sines[1] = sa * k - ca * spread;
  return spread > 0 ? 2 : 1;
}

// Angle of a * b^T, accurate for small angles too.
inline double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d d = a * b.transpose();
  const Eigen::Vector3d axis(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  const double sine = axis.norm() / 2;
  if (sine < 1e-6 && d.trace() > 0) return sine;  // the angle to 1e-12 relative
  return std::atan2(2 * sine, d.trace() - 1);
}

// Adds q (joint values; revolute ones in (-pi, pi]) to `out` if it reaches the
// target: Newton steps on the generated Jacobian only when the residual
// exceeds the tolerance (near double roots and singular branches).
template <class G, class Solutions>
void add_solution(Solutions& out, typename G::template JointVector<double> q, Pose<double> reached,
                  const Pose<double>& target, double tolerance, bool wrist_singular, bool shoulder_singular) {
  double position = (reached.translation - target.translation).norm();
  double rotation = rotation_angle(reached.rotation, target.rotation);
  if (position > tolerance * G::kReach || rotation > tolerance) {
    for (int it = 0; it < 4 && (position > tolerance * G::kReach || rotation > tolerance); ++it) {
      const Eigen::Matrix<double, 6, G::kDof> J = G::template jacobian<double>(q);
      const Eigen::Matrix<double, 6, 1> e = pose_error(reached, target);
      Eigen::Matrix<double, G::kDof, 1> step;
      linalg::pose_newton_step(J.data(), G::kDof, e.data(), step.data());
      q += step;
      reached = G::template fk<double>(q);
      position = (reached.translation - target.translation).norm();
      rotation = rotation_angle(reached.rotation, target.rotation);
    }
    for (int i = 0; i < G::kDof; ++i) {
      if (G::kJointTypes[i] == JointType::Revolute) q[i] = wrap(q[i]);
    }
  }
  if (!(position <= 1e-9 * G::kReach && rotation <= 1e-9)) return;  // not a solution (or NaN)
  bool inside = true;
  for (int i = 0; i < G::kDof; ++i) {
    inside = fit_joint_limits(q[i], G::kJointTypes[i], G::kLowerLimits[i], G::kUpperLimits[i]) && inside;
  }
  if (!distinct_from(out, q, G::kDof, [](int i) { return G::kJointTypes[i]; })) return;
  if (out.count == static_cast<int>(out.solution.size())) return;
  auto& s = out.solution[out.count++];
  s.q = q;
  s.position_residual = position;
  s.rotation_residual = rotation;
  s.within_limits = inside;
  s.wrist_singular = wrist_singular;
  s.shoulder_singular = shoulder_singular;
}

// The candidates' joint values (offsets removed, revolute ones wrapped), their
// FK in batches of SIMD lanes, then add_solution for each.
template <class G, int Capacity>
typename G::IkSolutions finish(const IkCandidates<G::kDof, Capacity>& c, const Pose<double>& target, double tolerance) {
  constexpr int N = G::kDof;
  constexpr int W = kNativeBatchWidth;
  double value[N][Capacity];
  for (int j = 0; j < N; ++j) {
    if (G::kJointTypes[j] == JointType::Revolute) {
      atan2_all(c.y[j], c.x[j], c.count, value[j]);
      for (int k = 0; k < c.count; ++k) value[j][k] = wrap(value[j][k] - G::kJointOffsets[j]);
    } else {
      for (int k = 0; k < c.count; ++k) value[j][k] = c.y[j][k] - G::kJointOffsets[j];
    }
  }
  typename G::IkSolutions out;
  for (int first = 0; first < c.count; first += W) {
    const int lanes = std::min(W, c.count - first);
    typename G::template JointVector<Batch<W>> qb;
    for (int j = 0; j < N; ++j) {
      for (int l = 0; l < W; ++l) qb[j].lane(l) = value[j][first + std::min(l, lanes - 1)];
    }
    const Pose<Batch<W>> reached = G::template fk<Batch<W>>(qb);
    for (int l = 0; l < lanes; ++l) {
      Pose<double> pose;
      for (int r = 0; r < 3; ++r) {
        for (int col = 0; col < 3; ++col) pose.rotation(r, col) = reached.rotation(r, col)[l];
        pose.translation[r] = reached.translation[r][l];
      }
      typename G::template JointVector<double> q;
      for (int j = 0; j < N; ++j) q[j] = value[j][first + l];
      add_solution<G>(out, q, pose, target, tolerance, c.wrist_singular[first + l], c.shoulder_singular[first + l]);
    }
  }
  return out;
}

}  // namespace ik_detail
}  // namespace kinegen
