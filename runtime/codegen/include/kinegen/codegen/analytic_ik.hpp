// What generated ik() functions return, and the one step they share: turning
// candidates (a sine-cosine pair per joint) into joint values, checking them by
// FK, polishing those the algebra left beyond the tolerance, moving them into
// the joint limits by whole turns and keeping the distinct ones. Fixed-size: no
// allocation; angles and FK checks go through SIMD lanes together (the checks
// and Newton steps in the polish kernel, codegen/chain_polish.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "kinegen/codegen/chain_polish.hpp"
#include "kinegen/codegen/decision_margins.hpp"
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
  // A calibrated arm (calibrated_ik.hpp): why its exact method (the general 6R
  // elimination on the calibrated chain) solved this target instead of the
  // nominal structure's closed form, or nullptr.
  const char* exact_reason = nullptr;
  const IkSolutionOf<N>* begin() const { return solution.data(); }
  const IkSolutionOf<N>* end() const { return solution.data() + count; }
};

// Candidate solutions as the algebra produces them: joint j's motion angle is
// atan2(y[j], x[j]) (any common positive scale), a prismatic joint's travel is
// y[j]. They are written straight into the polish kernel's arrays
// (codegen/chain_polish.hpp), which finish() hands it.
template <int N, int Capacity = 16>
struct IkCandidates {
  static_assert(N == polish::kJoints && Capacity <= polish::kMaxCandidates, "the polish kernel takes 6 joints");
  polish::Candidates p;
  bool wrist_singular[Capacity], shoulder_singular[Capacity];
  int count = 0;
  DecisionMargins margins;
  void add(const double (&ys)[N], const double (&xs)[N], bool wrist, bool shoulder) {
    if (count == Capacity) return;
    for (int j = 0; j < N; ++j) p.y[j][count] = ys[j], p.x[j][count] = xs[j];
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
// tangent counts as touching), one when the two coincide. With `margins`, how
// near a missed pair came to existing, (|c| - r) / scale, and r / radius_scale
// where r -> 0 is a singular set of the arm (radius_scale > 0).
inline int harmonic_roots(double a, double b, double c, double (&cosines)[2], double (&sines)[2],
                          DecisionMargins* margins = nullptr, double scale = 1, double radius_scale = 0) {
  const double r = std::sqrt(a * a + b * b);
  if (margins) {
    if (std::abs(c) > r) margins->note_gap((std::abs(c) - r) / scale);
    if (radius_scale > 0) margins->note_radius(r / radius_scale);
  }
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

// Keeps q (revolute values in (-pi, pi]) in `out` when it reaches the target
// within 1e-9 of the reach and 1e-9 rad: moved by whole turns into the limits
// where a copy fits, flagged, and kept if distinct from the solutions before it.
template <class G, class Solutions>
void keep_solution(Solutions& out, typename G::template JointVector<double> q, double position, double rotation,
                   bool wrist_singular, bool shoulder_singular) {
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

// Adds q (joint values; revolute ones in (-pi, pi]) to `out` if it reaches the
// target: Newton steps on the generated Jacobian only when the residual
// exceeds the tolerance. For candidates one at a time (codegen/joint_terms.hpp);
// finish() below checks a closed form's candidates together.
template <class G, class Solutions>
void add_solution(Solutions& out, typename G::template JointVector<double> q, Pose<double> reached, const Pose<double>& target,
                  double tolerance, bool wrist_singular, bool shoulder_singular) {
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
  keep_solution<G>(out, q, position, rotation, wrist_singular, shoulder_singular);
}

// A target pose as the polish kernel takes it: [R | t] row by row.
inline void pose_rows(const Pose<double>& pose, double (&rows)[12]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) rows[4 * r + c] = pose.rotation(r, c);
    rows[4 * r + 3] = pose.translation[r];
  }
}

// The joints of an arm as the solution rules need them (generated code's
// constexpr arrays, or a run-time model's).
struct JointBounds {
  const JointType* type;
  const double* lower;
  const double* upper;
  double reach;
};
template <class G>
constexpr JointBounds joint_bounds() {
  return {G::kJointTypes.data(), G::kLowerLimits.data(), G::kUpperLimits.data(), G::kReach};
}

// The candidates checked on `chain` (the arm's own: G::kIkChain) by the polish
// kernel (codegen/chain_polish.hpp: all of them together in SIMD lanes, Newton
// steps for those beyond the tolerance, joint values into c.p.q).
template <int Capacity>
void polish_candidates(const polish::Chain& chain, IkCandidates<polish::kJoints, Capacity>& c, const Pose<double>& target,
                       double tolerance, int max_steps) {
  c.p.count = c.count;
  double rows[12];
  pose_rows(target, rows);
  polish::polish(chain, rows, polish::Options{tolerance, max_steps}, c.p);
}

// The polished candidates that reach the target within `accept` of the reach
// and `accept` rad (1e-9: keep_solution's rule), distinct, moved by whole turns
// into the limits where a copy fits, and flagged; into `out` (AnalyticIkSolutions).
template <int Capacity, class Solutions>
void keep_polished(const IkCandidates<polish::kJoints, Capacity>& c, const JointBounds& joints, Solutions& out,
                   double accept = 1e-9) {
  constexpr int N = polish::kJoints;
  const polish::Candidates& p = c.p;
  const auto& value = p.q;
  // distinct_from's rule on values already in [-pi, pi]: a revolute difference
  // d is 2 pi - d modulo 2 pi, so no wrap is needed.
  int kept[Capacity], count = 0;
  for (int k = 0; k < c.count; ++k) {
    if (!(p.position[k] <= accept * joints.reach && p.rotation[k] <= accept)) continue;  // not a solution (or NaN)
    bool distinct = true;
    for (int m = 0; m < count && distinct; ++m) {
      double largest = 0;
      for (int j = 0; j < N; ++j) {
        const double d = std::abs(value[j][k] - value[j][kept[m]]);
        largest = std::max(largest, joints.type[j] == JointType::Revolute ? std::min(d, 2 * M_PI - d) : d);
      }
      distinct = largest >= 1e-6;
    }
    if (distinct) kept[count++] = k;
  }
  for (int m = 0; m < count && out.count < static_cast<int>(out.solution.size()); ++m) {
    const int k = kept[m];
    auto& s = out.solution[out.count++];
    bool inside = true;
    for (int j = 0; j < N; ++j) {
      s.q[j] = value[j][k];
      inside = fit_joint_limits(s.q[j], joints.type[j], joints.lower[j], joints.upper[j]) && inside;
    }
    s.position_residual = p.position[k];
    s.rotation_residual = p.rotation[k];
    s.within_limits = inside;
    s.wrist_singular = c.wrist_singular[k];
    s.shoulder_singular = c.shoulder_singular[k];
  }
}

// The polished candidates that converged (steps >= 0) within `accept`, added to
// `out` where they are not among its solutions yet (distinct_from's rule).
template <int Capacity, class Solutions>
void merge_converged(const IkCandidates<polish::kJoints, Capacity>& c, const JointBounds& joints, Solutions& out, double accept) {
  constexpr int N = polish::kJoints;
  const polish::Candidates& p = c.p;
  for (int k = 0; k < c.count && out.count < static_cast<int>(out.solution.size()); ++k) {
    if (p.steps[k] < 0 || !(p.position[k] <= accept * joints.reach && p.rotation[k] <= accept)) continue;
    Eigen::Matrix<double, N, 1> q;
    for (int j = 0; j < N; ++j) q[j] = p.q[j][k];
    if (!distinct_from(out, q, N, [&](int i) { return joints.type[i]; })) continue;
    auto& s = out.solution[out.count++];
    bool inside = true;
    for (int j = 0; j < N; ++j) inside = fit_joint_limits(q[j], joints.type[j], joints.lower[j], joints.upper[j]) && inside;
    s.q = q;
    s.position_residual = p.position[k];
    s.rotation_residual = p.rotation[k];
    s.within_limits = inside;
    s.wrist_singular = c.wrist_singular[k];
    s.shoulder_singular = c.shoulder_singular[k];
  }
}

// What generated ik() returns: the candidates polished on `chain` and kept.
template <class G, int Capacity, class Solutions = typename G::IkSolutions>
Solutions finish(const polish::Chain& chain, IkCandidates<G::kDof, Capacity>& c, const Pose<double>& target, double tolerance,
                 int max_steps = 4, double accept = 1e-9) {
  polish_candidates(chain, c, target, tolerance, max_steps);
  Solutions out;
  keep_polished(c, joint_bounds<G>(), out, accept);
  return out;
}

}  // namespace ik_detail
}  // namespace kinegen
