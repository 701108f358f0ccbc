// Closed-form IK of a 6R arm with joint axes 2, 3 and 4 parallel and axes 5 and
// 6 meeting (the UR family, and any arm built that way): joint 1 from the
// circle the 5-6 meeting point keeps along the parallel axes, joint 5 from the
// parallel direction seen in the tool frame, joint 6 from the rest of that
// direction, joints 2 to 4 as a planar three-link arm. Up to 8 solutions.
// The constants come from the chain model (kinegen::find_parallel_axes); the
// same code runs in generated ik() and at run time.
#pragma once

#include <Eigen/Geometry>

#include "kinegen/codegen/analytic_ik.hpp"
#include "kinegen/codegen/axis_chain.hpp"

namespace kinegen::closed_form {

struct ParallelAxes {
  AxisChain chain;             // C[2] and C[3] turn about z only (by psi2, psi3)
  Eigen::Vector3d point_in_6;  // where axes 5 and 6 meet, in frame 6
  double height = 0;           // that point's coordinate along the parallel axes, in frame 2
  double psi2 = 0, psi3 = 0;
  double reach = 1;
};

// Calls add(Candidate) for each solution of chain.pose(phi) = fk; `current`
// (angles phi) keeps joints 1 and 6 at their singular branches. With `margins`,
// how near the count came to changing (analytic_ik.hpp's DecisionMargins).
template <class Add>
void parallel_axes_solve(const ParallelAxes& d, const Eigen::Isometry3d& fk, const std::array<double, 6>& current, Add&& add,
                         DecisionMargins* margins = nullptr) {
  const AxisChain& c = d.chain;
  const Eigen::Isometry3d T = c.inverse[0] * fk * c.inverse[6];
  const Eigen::Vector3d w = T * d.point_in_6;
  // Joint 1: the meeting point's height along the parallel axes, n1 . (Rz(-phi1) w - t1) = height.
  const Eigen::Vector3d n1 = c.C[1].linear().col(2), t1 = c.C[1].translation();
  const double a = n1.x() * w.x() + n1.y() * w.y(), b = n1.x() * w.y() - n1.y() * w.x();
  double c1s[2], s1s[2];
  int shoulders = 0;
  const bool shoulder_singular = std::hypot(a, b) < 1e-9 * d.reach;
  if (shoulder_singular) {
    c1s[0] = std::cos(current[0]);
    s1s[0] = std::sin(current[0]);
    shoulders = 1;
    if (margins) margins->note_radius(0);
  } else {
    shoulders = ik_detail::harmonic_roots(a, b, n1.z() * w.z() - d.height - n1.dot(t1), c1s, s1s, margins, d.reach, d.reach);
  }
  const Eigen::Vector3d m = c.C[4].linear().row(2).transpose(), a6 = c.C[5].linear().col(2);
  const Eigen::Vector2d t2 = c.C[2].translation().head<2>(), t3 = c.C[3].translation().head<2>();
  const double cp2 = std::cos(d.psi2), sp2 = std::sin(d.psi2), cp3 = std::cos(d.psi3), sp3 = std::sin(d.psi3);
  for (int i = 0; i < shoulders; ++i) {
    Candidate k;
    k.shoulder_singular = shoulder_singular;
    k.c[0] = c1s[i];
    k.s[0] = s1s[i];
    const Eigen::Isometry3d F = c.inverse[1] * rz(c1s[i], -s1s[i]) * T;
    const Eigen::Vector3d u = F.linear().row(2).transpose();  // the parallel direction in frame 6
    // Joint 5: m . Rz(phi5) a6 = u_z.
    double c5s[2], s5s[2];
    const int wrists = ik_detail::harmonic_roots(m.x() * a6.x() + m.y() * a6.y(), m.y() * a6.x() - m.x() * a6.y(),
                                                 m.z() * a6.z() - u.z(), c5s, s5s, margins);
    for (int j = 0; j < wrists; ++j) {
      k.c[4] = c5s[j];
      k.s[4] = s5s[j];
      // Joint 6: Rz(-phi6) v = u, v = C5^T Rz(-phi5) m; free when axis 6 is parallel to axes 2-4.
      const Eigen::Vector3d v = c.C[5].linear().transpose() * (rz(c5s[j], -s5s[j]).linear() * m);
      const double uu = u.head<2>().norm();
      k.wrist_singular = uu < 1e-9;
      if (margins) margins->note_radius(uu);
      if (k.wrist_singular) {
        k.set(5, current[5]);
      } else {  // the angle of v minus that of u
        const double vv = v.head<2>().norm();
        k.c[5] = (v.x() * u.x() + v.y() * u.y()) / (vv * uu);
        k.s[5] = (v.y() * u.x() - v.x() * u.y()) / (vv * uu);
      }
      // Joints 2 to 4: the planar motion G = Rz(phi2) C2 Rz(phi3) C3 Rz(phi4).
      const Eigen::Isometry3d G = F * rz(k.c[5], -k.s[5]) * c.inverse[5] * rz(c5s[j], -s5s[j]) * c.inverse[4];
      const Eigen::Vector2d g = G.translation().head<2>();
      const double ct = G.linear()(0, 0), st = G.linear()(1, 0);  // the planar rotation's angle
      double cbs[2], sbs[2];
      const int elbows = ik_detail::harmonic_roots(2 * t2.dot(t3), 2 * (t2.y() * t3.x() - t2.x() * t3.y()),
                                                   t2.squaredNorm() + t3.squaredNorm() - g.squaredNorm(), cbs, sbs, margins,
                                                   2 * d.reach * d.reach);
      for (int e = 0; e < elbows; ++e) {
        // beta = phi3 + psi2; the elbow point t2 + Rz(beta) t3; phi2 = angle(g) - angle(elbow).
        const Eigen::Vector2d elbow(t2.x() + cbs[e] * t3.x() - sbs[e] * t3.y(), t2.y() + sbs[e] * t3.x() + cbs[e] * t3.y());
        const double ge = g.norm() * elbow.norm();
        k.c[1] = (g.x() * elbow.x() + g.y() * elbow.y()) / ge;
        k.s[1] = (g.y() * elbow.x() - g.x() * elbow.y()) / ge;
        k.c[2] = cbs[e] * cp2 + sbs[e] * sp2;  // beta - psi2
        k.s[2] = sbs[e] * cp2 - cbs[e] * sp2;
        // phi4 = theta - phi2 - beta - psi3.
        const double c21 = k.c[1] * cbs[e] - k.s[1] * sbs[e], s21 = k.s[1] * cbs[e] + k.c[1] * sbs[e];
        const double c213 = c21 * cp3 - s21 * sp3, s213 = s21 * cp3 + c21 * sp3;
        k.c[3] = ct * c213 + st * s213;
        k.s[3] = st * c213 - ct * s213;
        add(k);
      }
    }
  }
}

}  // namespace kinegen::closed_form
