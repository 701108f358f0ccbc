#include "kinegen/generator/derive_closed_form.hpp"

#include <fmt/format.h>

#include <array>
#include <stdexcept>

#include "kinegen/generator/algebra.hpp"

namespace kinegen::gen {

using GiNaC::ex;
using Vec = std::array<ex, 3>;

namespace {

Vec rotate(const Eigen::Matrix3d& r, const Vec& v) {
  Vec out;
  for (int i = 0; i < 3; ++i) out[i] = (exact(r(i, 0)) * v[0] + exact(r(i, 1)) * v[1] + exact(r(i, 2)) * v[2]).expand();
  return out;
}
Vec plus(const Vec& v, const Eigen::Vector3d& t) {
  return {(v[0] + exact(t.x())).expand(), (v[1] + exact(t.y())).expand(), (v[2] + exact(t.z())).expand()};
}
Vec constant(const Eigen::Vector3d& t) { return {exact(t.x()), exact(t.y()), exact(t.z())}; }
// Rz(theta) v and Rz(theta)^T v with theta's cosine c and sine s.
Vec rz(const ex& c, const ex& s, const Vec& v) { return {(c * v[0] - s * v[1]).expand(), (s * v[0] + c * v[1]).expand(), v[2]}; }
Vec rz_t(const ex& c, const ex& s, const Vec& v) {
  return {(c * v[0] + s * v[1]).expand(), (c * v[1] - s * v[0]).expand(), v[2]};
}
ex dot(const Vec& a, const Vec& b) { return (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]).expand(); }

// p, l, p.p, p.l, p x l, (p.p) l - 2 (p.l) p (general_6r_ik.hpp's equations()).
std::array<ex, 14> equations(const Vec& p, const Vec& l) {
  const ex pp = dot(p, p), pl = dot(p, l);
  std::array<ex, 14> e;
  for (int i = 0; i < 3; ++i) {
    e[i] = p[i];
    e[3 + i] = l[i];
    e[11 + i] = (pp * l[i] - 2 * pl * p[i]).expand();
  }
  e[6] = pp;
  e[7] = pl;
  e[8] = (p[1] * l[2] - p[2] * l[1]).expand();
  e[9] = (p[2] * l[0] - p[0] * l[2]).expand();
  e[10] = (p[0] * l[1] - p[1] * l[0]).expand();
  return e;
}

struct Angle {
  GiNaC::symbol c, s;
};

// The coefficient of (1, c, s)[which] of an expression at most linear in c and s.
ex coefficient(const ex& e, const Angle& a, int which) {
  return e.coeff(a.c, which == 1 ? 1 : 0).coeff(a.s, which == 2 ? 1 : 0).expand();
}

// e reduced on every angle's circle, rounding removed, checked to be linear in each angle.
ex reduced(ex e, const std::vector<Angle>& angles, const GiNaC::exmap& scale) {
  for (const Angle& a : angles) e = reduce_circle(e, a.c, a.s);
  e = chop(e, scale);
  for (const Angle& a : angles) {
    if (e.degree(a.c) > 1 || !e.coeff(a.c, 1).coeff(a.s, 1).expand().is_zero()) {
      throw std::logic_error("generator: an elimination equation is not linear in one joint's sine and cosine");
    }
  }
  return e;
}

void derive_left(const closed_form::AxisChain& chain, DerivedClosedForm& d) {
  const std::vector<Angle> angles = {{GiNaC::symbol("c3"), GiNaC::symbol("s3")},
                                     {GiNaC::symbol("c4"), GiNaC::symbol("s4")},
                                     {GiNaC::symbol("c5"), GiNaC::symbol("s5")}};
  GiNaC::exmap scale;
  for (const Angle& a : angles) scale[a.c] = 1, scale[a.s] = 1;
  const auto& [a3, a4, a5] = std::tie(angles[0], angles[1], angles[2]);
  const Vec p =
      rz(a3.c, a3.s,
         plus(rotate(chain.C[3].linear(), rz(a4.c, a4.s,
                                             plus(rotate(chain.C[4].linear(), rz(a5.c, a5.s, constant(chain.C[5].translation()))),
                                                  chain.C[4].translation()))),
              chain.C[3].translation()));
  const Vec l = rz(a3.c, a3.s,
                   rotate(chain.C[3].linear(),
                          rz(a4.c, a4.s, rotate(chain.C[4].linear(), rz(a5.c, a5.s, constant(chain.C[5].linear().col(2)))))));
  const std::array<ex, 14> e = equations(p, l);
  for (int k = 0; k < 14; ++k) {
    const ex r = reduced(e[k], angles, scale);
    for (int i = 0; i < 27; ++i) {
      const ex c = coefficient(coefficient(coefficient(r, a3, i / 9), a4, (i / 3) % 3), a5, i % 3);
      d.left(k, i) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(c)).to_double();
    }
  }
}

void derive_right(const closed_form::AxisChain& chain, double reach, DerivedClosedForm& d) {
  const std::vector<Angle> angles = {{GiNaC::symbol("c1"), GiNaC::symbol("s1")}, {GiNaC::symbol("c2"), GiNaC::symbol("s2")}};
  const Vec p6 = {GiNaC::symbol("p0"), GiNaC::symbol("p1"), GiNaC::symbol("p2")};
  const Vec l6 = {GiNaC::symbol("l0"), GiNaC::symbol("l1"), GiNaC::symbol("l2")};
  GiNaC::exmap scale;
  for (const Angle& a : angles) scale[a.c] = 1, scale[a.s] = 1;
  for (int i = 0; i < 3; ++i) scale[p6[i]] = exact(reach), scale[l6[i]] = 1;
  const auto& [a1, a2] = std::tie(angles[0], angles[1]);
  // C^-1 v = R^T (v - t).
  const Eigen::Matrix3d R1t = chain.C[1].linear().transpose(), R2t = chain.C[2].linear().transpose();
  const Vec p = rotate(
      R2t, plus(rz_t(a2.c, a2.s, rotate(R1t, plus(rz_t(a1.c, a1.s, p6), -chain.C[1].translation()))), -chain.C[2].translation()));
  const Vec l = rotate(R2t, rz_t(a2.c, a2.s, rotate(R1t, rz_t(a1.c, a1.s, l6))));
  const std::array<ex, 14> e = equations(p, l);
  for (int k = 0; k < 14; ++k) {
    const ex r = reduced(e[k], angles, scale);
    for (int j = 0; j < 9; ++j)
      d.right.output(Place::matrix("right", k, j, 9), coefficient(coefficient(r, a1, j / 3), a2, j % 3));
  }
  d.right.finish("rr");
}

}  // namespace

std::optional<DerivedClosedForm> derive_closed_form(const ChainModel& model, std::string* why_not) {
  std::optional<ClosedFormStructure> found = find_closed_form(model, why_not);
  if (!found) return std::nullopt;
  if (found->kind == ClosedFormStructure::Kind::SphericalWrist) {
    if (why_not) *why_not = "the spherical wrist " + found->detail + " is solved at run time (ClosedFormIk)";
    return std::nullopt;
  }
  DerivedClosedForm d;
  if (found->kind == ClosedFormStructure::Kind::General6R) {
    derive_left(found->general->chain, d);
    derive_right(found->general->chain, model.reach(), d);
  }
  d.structure = std::move(*found);
  return d;
}

}  // namespace kinegen::gen
