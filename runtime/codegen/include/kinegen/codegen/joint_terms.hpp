// WithJointTerms<Geometric, Terms>: the generated struct of a calibrated arm
// whose file has joint terms (compliance under gravity, first harmonics;
// kinegen/kinematics/joint_terms.hpp). The generator emits the geometric chain
// (Geometric) and the terms' straight-line code (Terms: offsets(q) gives
// delta(q), derivative(q, delta, D) also D = d delta / dq); this adds them up
// the way the run-time robot does (with_joint_terms): every function at q is
// the geometric one at the effective joints q + delta(q), the Jacobian carries
// (I + D), and ik() solves the geometric arm in closed form, then maps each
// solution back to the commanded joints by Newton steps on q + delta(q) = q_eff.
// Fixed-size, templated on Scalar like the rest of the generated code.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <type_traits>

#include "kinegen/codegen/analytic_ik.hpp"
#include "kinegen/codegen/pose.hpp"

namespace kinegen {

template <class Geometric, class Terms>
struct WithJointTerms : Geometric {
  static constexpr int kDof = Geometric::kDof;
  static constexpr bool kJointTerms = true;
  using GeometricArm = Geometric;  // the chain without its terms
  using JointTermCode = Terms;
  template <class Scalar>
  using JointVector = typename Geometric::template JointVector<Scalar>;
  template <class Scalar>
  using Jacobian = typename Geometric::template Jacobian<Scalar>;
  template <class Scalar>
  using ErrorVector = typename Geometric::template ErrorVector<Scalar>;
  template <class Scalar>
  using JointMatrix = Eigen::Matrix<Scalar, kDof, kDof>;

  // q + delta(q): the joint values the geometric chain sees.
  template <class Scalar>
  static JointVector<Scalar> effective_joints(const JointVector<Scalar>& q) {
    const JointVector<Scalar> delta = Terms::template offsets<Scalar>(q);
    JointVector<Scalar> e;
    for (int i = 0; i < kDof; ++i) e[i] = q[i] + delta[i];
    return e;
  }

  template <class Scalar>
  static Pose<Scalar> fk(const JointVector<Scalar>& q) {
    return Geometric::template fk<Scalar>(effective_joints(q));
  }
  // The geometric Jacobian at q + delta(q) times (I + d delta / dq).
  template <class Scalar>
  static Jacobian<Scalar> jacobian(const JointVector<Scalar>& q) {
    JointVector<Scalar> delta;
    JointMatrix<Scalar> D;
    Terms::template derivative<Scalar>(q, delta, D);
    JointVector<Scalar> e;
    for (int i = 0; i < kDof; ++i) e[i] = q[i] + delta[i];
    const Jacobian<Scalar> g = Geometric::template jacobian<Scalar>(e);
    Jacobian<Scalar> J;
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < kDof; ++c) {
        Scalar sum = g(r, c);
        for (int k = 0; k < kDof; ++k) sum += g(r, k) * D(k, c);
        J(r, c) = sum;
      }
    }
    return J;
  }
  template <class Scalar>
  static std::array<Pose<Scalar>, kDof + 1> frames(const JointVector<Scalar>& q) {
    return Geometric::template frames<Scalar>(effective_joints(q));
  }
  template <class Scalar>
  static std::array<Pose<Scalar>, kDof> link_transforms(const JointVector<Scalar>& q) {
    return Geometric::template link_transforms<Scalar>(effective_joints(q));
  }
  template <class Scalar>
  static Pose<Scalar> fk_errors(const JointVector<Scalar>& q, const ErrorVector<Scalar>& eps) {
    return Geometric::template fk_errors<Scalar>(effective_joints(q), eps);
  }
  template <class Scalar>
  static auto error_jacobian_pose(const JointVector<Scalar>& q) {
    return Geometric::template error_jacobian_pose<Scalar>(effective_joints(q));
  }
  template <class Scalar>
  static auto error_jacobian_position(const JointVector<Scalar>& q) {
    return Geometric::template error_jacobian_position<Scalar>(effective_joints(q));
  }
  template <class Scalar>
  static auto identification_matrix_position(const JointVector<Scalar>& q) {
    return Geometric::template identification_matrix_position<Scalar>(effective_joints(q));
  }
  template <class Scalar>
  static auto identification_matrix_pose(const JointVector<Scalar>& q) {
    return Geometric::template identification_matrix_pose<Scalar>(effective_joints(q));
  }

  // The commanded joints q with q + delta(q) = q_eff, by Newton steps from
  // q_eff (delta is small and smooth: two or three steps). False when they do
  // not converge to 1e-13 rad (or length unit) relative.
  static bool commanded_joints(const JointVector<double>& q_eff, JointVector<double>& q) {
    const double scale = 1 + q_eff.cwiseAbs().maxCoeff();
    q = q_eff;
    for (int step = 0; step < 20; ++step) {
      JointVector<double> delta;
      JointMatrix<double> D;
      Terms::template derivative<double>(q, delta, D);
      const JointVector<double> r = q + delta - q_eff;
      const double residual = r.cwiseAbs().maxCoeff();
      if (!(residual == residual)) return false;
      if (residual <= 1e-15 * scale) return true;
      q -= (JointMatrix<double>::Identity() + D).partialPivLu().solve(r);
    }
    return (Terms::template offsets<double>(q) + q - q_eff).cwiseAbs().maxCoeff() <= 1e-13 * scale;
  }

  // Every solution of fk(q) = target: the geometric arm's (Geometric::ik at
  // the effective joints) mapped to commanded joints, each then taken as
  // every generated ik() takes a candidate (ik_detail::add_solution: checked
  // by this fk, limit flags on the commanded values, distinct).
  static auto ik(const Pose<double>& target, const JointVector<double>& current = JointVector<double>::Zero(),
                 double tolerance = 1e-10) {
    const auto found = Geometric::ik(target, effective_joints<double>(current), tolerance);
    std::decay_t<decltype(found)> out;
    out.failure = found.failure;
    for (const auto& s : found) {
      JointVector<double> q;
      if (!commanded_joints(s.q, q)) continue;
      ik_detail::add_solution<WithJointTerms>(out, q, fk<double>(q), target, tolerance, s.wrist_singular, s.shoulder_singular);
    }
    // Terms too large for the mapping: the caller's run-time solver takes over (GeneratedRobot reads failure).
    if (found.count > 0 && out.count == 0 && !out.failure)
      out.failure = "the joint terms' Newton steps back to the commanded joints did not converge";
    return out;
  }
};

}  // namespace kinegen
