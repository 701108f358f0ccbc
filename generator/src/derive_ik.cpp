#include "kinegen/generator/derive_ik.hpp"

#include <fmt/format.h>

#include <array>
#include <optional>

#include "kinegen/generator/algebra.hpp"
#include "kinegen/kinematics/spherical_wrist.hpp"

namespace kinegen::gen {

using GiNaC::ex;
using Vec = std::array<ex, 3>;

namespace {

Vec symbols(const std::string& a, const std::string& b, const std::string& c) {
  return {GiNaC::symbol(a), GiNaC::symbol(b), GiNaC::symbol(c)};
}

Vec exact(const Eigen::Vector3d& v) { return {gen::exact(v.x()), gen::exact(v.y()), gen::exact(v.z())}; }

// m * v (m constant), each entry named.
Vec times(Program& p, const Eigen::Matrix3d& m, const Vec& v) {
  Vec r;
  for (int i = 0; i < 3; ++i) {
    r[i] = p.name((gen::exact(m(i, 0)) * v[0] + gen::exact(m(i, 1)) * v[1] + gen::exact(m(i, 2)) * v[2]).expand());
  }
  return r;
}

Vec plus(Program& p, const Vec& a, const Vec& b) {
  return {p.name((a[0] + b[0]).expand()), p.name((a[1] + b[1]).expand()), p.name((a[2] + b[2]).expand())};
}

// Rz(theta)^T v with theta's cosine c and sine s.
Vec rz_transpose(Program& p, const ex& c, const ex& s, const Vec& v) {
  return {p.name((c * v[0] + s * v[1]).expand()), p.name((c * v[1] - s * v[0]).expand()), v[2]};
}

// R v with R symbolic entries R(i, j).
Vec rotate_by_target(Program& p, const Vec& v) {
  Vec r;
  for (int i = 0; i < 3; ++i) {
    ex sum = 0;
    for (int j = 0; j < 3; ++j) sum += GiNaC::symbol(fmt::format("R({}, {})", i, j)) * v[j];
    r[i] = p.name(sum.expand());
  }
  return r;
}

ex dot(const Vec& a, const Vec& b) { return (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]).expand(); }

// The invariants of the reduction for a wrist-centre position h in frame 2:
// e1 = (|pw|^2 - |t1|^2 - |h|^2) / 2 - w_z h_z, e2 = pw_z - t1_z - r3_z h_z,
// e3 = h_x^2 + h_y^2 (see SphericalWrist).
struct Invariants {
  ex e1, e2, e3;
};
Invariants invariants(const SphericalWrist& w, const Vec& h, const ex& rho, const ex& wz) {
  Invariants inv;
  inv.e1 = (GiNaC::numeric(1, 2) * (rho - gen::exact(w.t1.squaredNorm()) - dot(h, h)) - gen::exact(w.w.z()) * h[2]).expand();
  inv.e2 = (wz - gen::exact(w.t1.z()) - gen::exact(w.r3.z()) * h[2]).expand();
  inv.e3 = (h[0] * h[0] + h[1] * h[1]).expand();
  return inv;
}

// h as a function of joint 3's cosine and sine (or travel x).
Vec wrist_in_frame2(const SphericalWrist& w, const ex& c, const ex& s, const ex& x) {
  Vec h;
  for (int i = 0; i < 3; ++i) {
    h[i] = w.prismatic3 ? (gen::exact(w.P[i]) + x * gen::exact(w.U[i])).expand()
                        : (gen::exact(w.P[i]) + c * gen::exact(w.U[i]) + s * gen::exact(w.V[i])).expand();
  }
  return h;
}

// (e1, e2) -> g = M^-1 (e1, e2), exactly.
std::array<ex, 2> solve_shoulder(const SphericalWrist& w, const ex& e1, const ex& e2) {
  const ex m00 = gen::exact(w.M(0, 0)), m01 = gen::exact(w.M(0, 1)), m10 = gen::exact(w.M(1, 0)), m11 = gen::exact(w.M(1, 1));
  const ex det = m00 * m11 - m01 * m10;
  return {((m11 * e1 - m01 * e2) / det).expand(), ((m00 * e2 - m10 * e1) / det).expand()};
}

// The joint-3 symbols shared by the blocks, and their sizes (chop).
struct Joint3Symbols {
  GiNaC::symbol rho{"rho"}, wz{"wz"}, c3{"c3"}, s3{"s3"}, x3{"x3"};
  GiNaC::exmap scale;
  explicit Joint3Symbols(double reach)
      : scale{{c3, 1}, {s3, 1}, {x3, gen::exact(reach)}, {rho, gen::exact(reach * reach)}, {wz, gen::exact(reach)}} {}
};

// Target -> wrist centre and orientation in joint 1's frame.
void derive_target(const SphericalWrist& w, DerivedIk& d) {
  Program& p = d.target;
  const Vec k = exact(w.tool_inverse * w.wrist_in_6);
  const Vec pw = plus(p, times(p, w.base_inverse.linear(), plus(p, rotate_by_target(p, k), symbols("p[0]", "p[1]", "p[2]"))),
                      exact(Eigen::Vector3d(w.base_inverse.translation())));
  p.output(Place::local("wx"), pw[0]);
  p.output(Place::local("wy"), pw[1]);
  p.output(Place::local("wz"), pw[2]);
  const Eigen::Matrix3d after = w.tool_inverse.linear() * w.A6.transpose();
  for (int col : {0, 2}) {
    const Vec x = times(p, w.base_inverse.linear(), rotate_by_target(p, exact(Eigen::Vector3d(after.col(col)))));
    for (int i = 0; i < 3; ++i) p.output(Place::local(fmt::format("x{}{}", col == 0 ? 'a' : 'c', i)), x[i]);
  }
  p.finish("ta");
}

// g = R1^T (Rz(theta1)^T w - t1), the wrist centre in frame 2 before joint 2's motion.
void derive_decoupled_plane(const SphericalWrist& w, DerivedIk& d) {
  Program& p = d.plane;
  const GiNaC::symbol c1("c1"), s1("s1");
  const Vec v = rz_transpose(p, c1, s1, symbols("wx", "wy", "wz"));
  const Vec g = times(p, w.R1.transpose(), plus(p, v, exact(Eigen::Vector3d(-w.t1))));
  p.output(Place::local("gx"), g[0]);
  p.output(Place::local("gy"), g[1]);
  p.output(Place::local("gg"), dot(g, g));
  p.finish("pl");
}

// |h(x)|^2 = |g|^2.
void derive_decoupled_equation(const SphericalWrist& w, double reach, DerivedIk& d) {
  Program& p = d.equation_block;
  const GiNaC::symbol gg("gg");
  if (w.prismatic3) {
    d.equation = Joint3Equation::Travel;
    d.degree = 2;
    const double s = w.scale3, r2 = reach * reach;
    p.output(Place::vector("coefficients", 0), (gen::exact(w.P.squaredNorm() / r2) - gg / gen::exact(r2)).expand());
    p.output(Place::vector("coefficients", 1), gen::exact(2 * w.P.dot(w.U) * s / r2));
    p.output(Place::vector("coefficients", 2), gen::exact(w.U.squaredNorm() * s * s / r2));
    p.output(Place::vector("coefficients", 3), ex(0));
    p.output(Place::vector("coefficients", 4), ex(0));
  } else {
    d.equation = Joint3Equation::Harmonic;
    d.degree = 1;
    p.output(Place::local("ka"), gen::exact(2 * w.P.dot(w.U)));
    p.output(Place::local("kb"), gen::exact(2 * w.P.dot(w.V)));
    p.output(Place::local("kc"), (gen::exact(w.P.squaredNorm() + w.U.squaredNorm()) - gg).expand());
  }
  p.finish("te");
}

void derive_decoupled_arm(const SphericalWrist& w, const Joint3Symbols& y, DerivedIk& d) {
  Program& p = d.arm;
  const Vec h = wrist_in_frame2(w, y.c3, y.s3, y.x3);
  p.output(Place::local("hx"), h[0]);
  p.output(Place::local("hy"), h[1]);
  p.finish("ar");
}

// Joint 3's equation in x alone.
void derive_pieper_equation(const SphericalWrist& w, double reach, const Joint3Symbols& y, DerivedIk& d) {
  const GiNaC::symbol &c = y.c3, &s = y.s3, v("v");
  const Vec h = wrist_in_frame2(w, c, s, y.x3);
  Invariants inv = invariants(w, h, y.rho, y.wz);
  if (!w.prismatic3) {
    inv.e1 = reduce_circle(inv.e1, c, s);
    inv.e2 = reduce_circle(inv.e2, c, s);
    inv.e3 = reduce_circle(inv.e3, c, s);
  }
  inv.e1 = chop(inv.e1, y.scale);
  inv.e2 = chop(inv.e2, y.scale);
  inv.e3 = chop(inv.e3, y.scale);
  ex F;
  if (w.full_rank) {
    const std::array<ex, 2> g = solve_shoulder(w, inv.e1, inv.e2);
    F = g[0] * g[0] + g[1] * g[1] - inv.e3;
  } else {
    F = gen::exact(w.left_null[0]) * inv.e1 + gen::exact(w.left_null[1]) * inv.e2;
  }
  F = chop((F / gen::exact(reach * reach)).expand(), y.scale);
  Program& p = d.equation_block;
  std::array<ex, 5> e;
  if (w.prismatic3) {
    d.equation = Joint3Equation::Travel;
    const ex Fv = F.subs(y.x3 == gen::exact(w.scale3) * v).expand();
    for (int k = 0; k < 5; ++k) e[k] = Fv.coeff(v, k);
  } else {
    F = reduce_circle(F, c, s);
    const ex alpha = F.coeff(c, 2).coeff(s, 0), beta = F.coeff(c, 1).coeff(s, 1);
    const ex gamma = F.coeff(c, 1).coeff(s, 0), delta = F.coeff(c, 0).coeff(s, 1), epsilon = F.coeff(c, 0).coeff(s, 0);
    if (F.degree(c) > 2 || F.degree(s) > 1) throw std::logic_error("generator: joint 3's equation is not quadratic");
    if (alpha.expand().is_zero() && beta.expand().is_zero()) {
      d.equation = Joint3Equation::Harmonic;
      d.degree = 1;
      p.output(Place::local("ka"), gamma);
      p.output(Place::local("kb"), delta);
      p.output(Place::local("kc"), epsilon);
    } else {
      // (1 + u^2)^2 F with cos x = (1 - u^2) / (1 + u^2), sin x = 2 u / (1 + u^2).
      d.equation = Joint3Equation::HalfAngle;
      const GiNaC::symbol u("u");
      const ex one_minus = 1 - u * u, one_plus = 1 + u * u;
      const ex Fu = (alpha * one_minus * one_minus + beta * one_minus * 2 * u + gamma * one_minus * one_plus +
                     delta * 2 * u * one_plus + epsilon * one_plus * one_plus)
                        .expand();
      for (int k = 0; k < 5; ++k) e[k] = Fu.coeff(u, k);
    }
  }
  if (d.equation != Joint3Equation::Harmonic) {
    for (int k = 0; k < 5; ++k) {
      e[k] = e[k].expand();
      if (!e[k].is_zero()) d.degree = k;
      p.output(Place::vector("coefficients", k), e[k]);
    }
  }
  p.finish("te");
}

// Per root of joint 3: the wrist centre in frame 2 and joint 2's g.
void derive_pieper_arm(const SphericalWrist& w, const Joint3Symbols& y, DerivedIk& d) {
  Program& p = d.arm;
  const Vec h = wrist_in_frame2(w, y.c3, y.s3, y.x3);
  Invariants inv = invariants(w, h, y.rho, y.wz);
  if (!w.prismatic3) {
    inv.e1 = reduce_circle(inv.e1, y.c3, y.s3);
    inv.e3 = reduce_circle(inv.e3, y.c3, y.s3);
  }
  inv.e1 = chop(inv.e1, y.scale);
  inv.e3 = chop(inv.e3, y.scale);
  p.output(Place::local("hx"), h[0]);
  p.output(Place::local("hy"), h[1]);
  p.output(Place::local("hz"), h[2]);
  if (w.full_rank) {
    const std::array<ex, 2> g = solve_shoulder(w, p.name(inv.e1), p.name(inv.e2));
    p.output(Place::local("gx"), g[0]);
    p.output(Place::local("gy"), g[1]);
  } else {
    // The row of M used as a line meets the circle |g|^2 = e3.
    const Eigen::Vector2d row = w.M.row(w.line_row).transpose();
    const ex e = p.name(w.line_row == 0 ? inv.e1 : inv.e2);
    const ex fx = (gen::exact(row.x() / row.squaredNorm()) * e).expand();
    const ex fy = (gen::exact(row.y() / row.squaredNorm()) * e).expand();
    d.along = Eigen::Vector2d(-row.y(), row.x()).normalized();
    p.output(Place::local("fx"), fx);
    p.output(Place::local("fy"), fy);
    p.output(Place::local("rest"), (inv.e3 - fx * fx - fy * fy).expand());
  }
  p.finish("ar");
}

// The wrist centre before joint 1's motion: v = R1 (g_x, g_y, h_z) + t1.
void derive_shoulder(const SphericalWrist& w, DerivedIk& d) {
  Program& p = d.shoulder;
  const Vec v = plus(p, times(p, w.R1, symbols("gx", "gy", "hz")), exact(w.t1));
  p.output(Place::local("vx"), v[0]);
  p.output(Place::local("vy"), v[1]);
  p.finish("sh");
}

// N = B4^T K3^T Rz(theta2)^T R1^T Rz(theta1)^T X (columns 0 and 2).
void derive_wrist_axis(const SphericalWrist& w, const Joint3Symbols& y, DerivedIk& d) {
  Program& p = d.wrist_axis;
  const GiNaC::symbol c1("c1"), s1("s1"), c2("c2"), s2("s2");
  auto column = [&](const Vec& x) {
    Vec v = rz_transpose(p, c1, s1, x);
    v = times(p, w.R1.transpose(), v);
    v = rz_transpose(p, c2, s2, v);
    v = times(p, w.before3_to_motion.transpose(), v);
    if (!w.prismatic3) v = rz_transpose(p, y.c3, y.s3, v);
    v = times(p, w.after3.transpose(), v);
    return times(p, w.B4.transpose(), v);
  };
  const Vec na = column(symbols("xa0", "xa1", "xa2")), nc = column(symbols("xc0", "xc1", "xc2"));
  for (int i = 0; i < 3; ++i) p.output(Place::local(fmt::format("na{}", i)), na[i]);
  for (int i = 0; i < 3; ++i) p.output(Place::local(fmt::format("nc{}", i)), nc[i]);
  const Eigen::Vector3d m = w.C45.col(2), u = w.C56.col(2);
  // m . Rz(theta4)^T nc = u_z.
  p.output(Place::local("wa"), (gen::exact(m.x()) * nc[0] + gen::exact(m.y()) * nc[1]).expand());
  p.output(Place::local("wb"), (gen::exact(m.x()) * nc[1] - gen::exact(m.y()) * nc[0]).expand());
  p.output(Place::local("wr"), (gen::exact(u.z()) - gen::exact(m.z()) * nc[2]).expand());
  p.finish("wa");
}

// Joints 5 and 6 once joint 4 is known.
void derive_wrist56(const SphericalWrist& w, DerivedIk& d) {
  const GiNaC::symbol c4("c4"), s4("s4"), c5("c5"), s5("s5");
  {  // C45^T Rz(theta4)^T nc = Rz(theta5) u.
    Program& p = d.wrist5;
    const Vec wv = times(p, w.C45.transpose(), rz_transpose(p, c4, s4, symbols("nc0", "nc1", "nc2")));
    const Eigen::Vector3d u = w.C56.col(2);
    p.output(Place::local("w5c"), (wv[0] * gen::exact(u.x()) + wv[1] * gen::exact(u.y())).expand());
    p.output(Place::local("w5s"), (wv[1] * gen::exact(u.x()) - wv[0] * gen::exact(u.y())).expand());
    p.finish("w5");
  }
  {  // C56^T Rz(theta5)^T C45^T Rz(theta4)^T na = Rz(theta6) e_x.
    Program& p = d.wrist6;
    const Vec k =
        times(p, w.C56.transpose(),
              rz_transpose(p, c5, s5, times(p, w.C45.transpose(), rz_transpose(p, c4, s4, symbols("na0", "na1", "na2")))));
    p.output(Place::local("k0"), k[0]);
    p.output(Place::local("k1"), k[1]);
    p.finish("w6");
  }
}

}  // namespace

// Decoupled: joint 1's harmonic equation ja cos(theta1) + jb sin(theta1) = jc,
// |w_xy| cos(phi - beta - theta1) = d with (cos beta, sin beta) joint 2's axis
// in frame 1 and d the shoulder offset, folded to exact constants. Derived last:
// its symbols then leave the term order of the other blocks as it was.
void derive_decoupled_shoulder(DerivedIk& d) {
  Program& p = d.shoulder;
  const Vec w = symbols("wx", "wy", "wz");
  const ex bc = gen::exact(d.shoulder_axis.x()), bs = gen::exact(d.shoulder_axis.y());
  p.output(Place::local("ja"), (w[0] * bc + w[1] * bs).expand());
  p.output(Place::local("jb"), (w[1] * bc - w[0] * bs).expand());
  p.output(Place::local("jc"), gen::exact(d.shoulder_offset));
  p.finish("j1");
}

DerivedIk derive_ik(const ChainModel& model) {
  DerivedIk d;
  std::string why;
  const std::optional<SphericalWrist> found = find_spherical_wrist(model, &why);
  if (!found) {
    d.refusal = why;
    return d;
  }
  const SphericalWrist& w = *found;
  d.available = true;
  d.full_rank = w.full_rank;
  d.wrist_in_6 = w.wrist_in_6;
  d.travel_scale = w.scale3;
  for (int i = 0; i < 6; ++i) d.offset[i] = w.offset[i];
  const double reach = model.reach();
  derive_target(w, d);
  // The symbols (created in this order: GiNaC's term order follows it, so the
  // emitted code stays byte-identical) and each symbol's size, for telling
  // rounding terms from real ones (chop).
  const Joint3Symbols y(reach);
  const Eigen::Vector3d joint2_axis = w.R1.col(2);  // in frame 1
  d.decoupled = decoupled_shoulder(w, reach);
  if (d.decoupled) {
    d.shoulder_offset = w.P.z() + joint2_axis.dot(w.t1);
    d.shoulder_axis = joint2_axis.head<2>().normalized();
    derive_decoupled_plane(w, d);
    derive_decoupled_equation(w, reach, d);
    derive_decoupled_arm(w, y, d);
  } else {
    derive_pieper_equation(w, reach, y, d);
    derive_pieper_arm(w, y, d);
    derive_shoulder(w, d);
  }
  derive_wrist_axis(w, y, d);
  derive_wrist56(w, d);
  if (d.decoupled) derive_decoupled_shoulder(d);
  return d;
}

}  // namespace kinegen::gen
