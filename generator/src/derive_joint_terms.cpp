// A calibrated file's joint terms as straight-line code (derive.hpp,
// derive_joint_terms). The lumped-mass gravity torque of joint_term_basis
// (kinematics/joint_terms.cpp) and its derivative from the frames:
//   tau_i = g . (z_i x R_i),  R_i = sum over the masses after joint i of (m - o_i),
// with g = (0, 0, -1), z_i and o_i joint i's axis and origin, the masses at every
// later link frame's origin and at the tool point; a prismatic joint takes
// tau_i = K_i g . z_i with K_i masses. A revolute joint j before i turns z_i and
// every R_i rigidly: d tau_i = g . (w_j x (z_i x R_i)); one at or after i moves
// only the masses after it: d tau_i = g . (z_i x (w_j x R_j)); a prismatic one
// moves them by K_j w_j.
#include <fmt/format.h>

#include <cmath>

#include "chain_walk.hpp"
#include "kinegen/generator/derive.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace kinegen::gen {

using GiNaC::ex;

namespace {

struct Vec {
  ex v[3];
};

Vec named(Program& p, const ex (&v)[3]) { return Vec{{p.name(v[0]), p.name(v[1]), p.name(v[2])}}; }
Vec cross(Program& p, const Vec& a, const Vec& b) {
  const ex c[3] = {a.v[1] * b.v[2] - a.v[2] * b.v[1], a.v[2] * b.v[0] - a.v[0] * b.v[2], a.v[0] * b.v[1] - a.v[1] * b.v[0]};
  return named(p, c);
}
// g . (a x b) with g = (0, 0, -1).
ex down_cross(const Vec& a, const Vec& b) { return -(a.v[0] * b.v[1] - a.v[1] * b.v[0]); }
Vec scaled(Program& p, const ex& k, const Vec& a) {
  const ex c[3] = {k * a.v[0], k * a.v[1], k * a.v[2]};
  return named(p, c);
}

// Joint axes z_i, and R_i (the mass levers) and K_i (the mass counts) of every joint.
struct Levers {
  std::vector<Vec> z, R;
  std::vector<int> K;
};
Levers levers(Program& p, const ChainModel& model, const ChainWalk& w) {
  const int n = model.dof();
  Levers l;
  std::vector<Vec> after(n);  // sum of the mass positions after joint i
  for (int i = n - 1; i >= 0; --i) {
    const ex sum[3] = {w.link_frames[i + 1].p[0] + (i == n - 1 ? w.tool.p[0] : after[i + 1].v[0]),
                       w.link_frames[i + 1].p[1] + (i == n - 1 ? w.tool.p[1] : after[i + 1].v[1]),
                       w.link_frames[i + 1].p[2] + (i == n - 1 ? w.tool.p[2] : after[i + 1].v[2])};
    after[i] = named(p, sum);
  }
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model.joints[i];
    const SymTransform& f = w.joint_frames[i];
    ex z[3], r[3];
    const int masses = n - i + 1;
    for (int k = 0; k < 3; ++k) {
      z[k] = f.R[k][0] * exact(joint.axis.x()) + f.R[k][1] * exact(joint.axis.y()) + f.R[k][2] * exact(joint.axis.z());
      r[k] = after[i].v[k] - masses * f.p[k];
    }
    l.z.push_back(named(p, z));
    l.R.push_back(named(p, r));
    l.K.push_back(masses);
  }
  return l;
}

// sin(q_i), cos(q_i) from the symbols of sin(q_i + offset), cos(q_i + offset).
std::pair<ex, ex> plain_sincos(const Joint& joint, const JointSymbols& js) {
  const SinCos o = exact_sincos(joint.offset);
  const auto value = [&](double v) { return o.quadrantal ? ex(static_cast<int>(std::lround(v))) : exact(v); };
  const ex so = value(o.s), co = value(o.c);
  return {(js.s * co - js.c * so).expand(), (js.c * co + js.s * so).expand()};
}

// d tau_i / d q_j (see the file's comment).
ex torque_derivative(Program& p, const ChainModel& model, const Levers& l, int i, int j) {
  const bool revolute_i = model.joints[i].type == JointType::Revolute;
  const bool revolute_j = model.joints[j].type == JointType::Revolute;
  if (j < i) {
    if (!revolute_j) return 0;
    if (!revolute_i) return l.K[i] * down_cross(l.z[j], l.z[i]);  // tau_i = -K_i z_i . (0, 0, 1), z_i turning
    return down_cross(l.z[j], cross(p, l.z[i], l.R[i]));
  }
  if (!revolute_i) return 0;
  return revolute_j ? down_cross(l.z[i], cross(p, l.z[j], l.R[j])) : down_cross(l.z[i], scaled(p, l.K[j], l.z[j]));
}

void output_terms(Program& p, const ChainModel& lever, const JointTerms& terms, const std::vector<JointSymbols>& symbols,
                  bool derivative) {
  const int n = lever.dof();
  const Eigen::VectorXd c = joint_term_coefficients(terms, n);
  const ChainWalk w = walk(p, lever, symbols, true);
  const Levers l = levers(p, lever, w);
  for (int i = 0; i < n; ++i) {
    const Joint& joint = lever.joints[i];
    ex delta = 0, diagonal = 0;
    if (c[i] != 0) {
      delta = exact(c[i]) * (joint.type == JointType::Revolute ? down_cross(l.z[i], l.R[i]) : -l.K[i] * l.z[i].v[2]);
    }
    if (joint.type == JointType::Revolute && (c[n + i] != 0 || c[2 * n + i] != 0)) {
      const auto [s, co] = plain_sincos(joint, symbols[i]);
      delta += exact(c[n + i]) * s + exact(c[2 * n + i]) * co;
      diagonal = exact(c[n + i]) * co - exact(c[2 * n + i]) * s;
    }
    p.output(Place::vector("delta", i), delta);
    if (!derivative) continue;
    for (int j = 0; j < n; ++j) {
      ex d = c[i] != 0 ? exact(c[i]) * torque_derivative(p, lever, l, i, j) : ex(0);
      if (i == j) d += diagonal;
      p.output(Place::matrix("D", i, j, n), d);
    }
  }
  p.finish();
}

}  // namespace

DerivedJointTerms derive_joint_terms(const ChainModel& model) {
  DerivedJointTerms result;
  const ChainModel lever = joint_term_geometry(model);
  const std::vector<JointSymbols> symbols = joint_symbols(lever, result.angle_offset);
  output_terms(result.offsets, lever, model.joint_terms, symbols, false);
  output_terms(result.derivative, lever, model.joint_terms, symbols, true);
  return result;
}

}  // namespace kinegen::gen
