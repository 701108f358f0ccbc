// Real roots of a trigonometric polynomial of degree 8 (kinegen/codegen/trig_polynomial.hpp).
#include "kinegen/codegen/trig_polynomial.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace kinegen::trig {

namespace {

constexpr double kTwoPi = 2 * M_PI;
// The circle starts as 64 intervals; each is halved until it is decided, at
// most 40 times, and at most 600 halvings per polynomial.
constexpr int kGrid = 64, kMaxDepth = 40, kBudget = 600;
// |f| below this (relative to the sum of the coefficients' sizes, which bounds
// |f|) is zero within rounding, with room: an interval where |f| may come this
// close to zero without a certified root is not decided. (Two real roots that
// rounding made a complex pair dip less than the rounding below zero.)
constexpr double kZero = 1e-12;

// f and its first three derivatives at the angle t of cosine c1 and sine s1 (the multiple angles by recurrence).
struct Point {
  double t, f, d, d2, d3;
};
Point evaluate_cs(const Polynomial& p, double t, double c1, double s1) {
  double ck = 1, sk = 0;
  Point q{t, p.c[0], 0, 0, 0};
  for (int k = 1; k <= kDegree; ++k) {
    const double cn = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = cn;
    const double even = p.c[k] * ck + p.s[k] * sk, odd = k * (p.s[k] * ck - p.c[k] * sk);
    q.f += even;
    q.d += odd;
    q.d2 -= k * k * even;
    q.d3 -= k * k * odd;
  }
  return q;
}

// min |c0 + c1 u + c2 u^2 + c3 u^3| over [u0, u1] (0 when it changes sign there): the cubic is
// monotone between its critical points, so its values there and at the ends decide.
double least_size(double c0, double c1, double c2, double c3, double u0, double u1) {
  auto q = [&](double u) { return c0 + u * (c1 + u * (c2 + u * c3)); };
  double at[4] = {u0, u1, u1, u1};
  int n = 1;
  // Critical points: 3 c3 u^2 + 2 c2 u + c1 = 0.
  if (c3 != 0) {
    const double disc = c2 * c2 - 3 * c3 * c1;
    if (disc >= 0) {
      const double r = -(c2 + std::copysign(std::sqrt(disc), c2)) / (3 * c3);
      const double other = r != 0 ? c1 / (3 * c3 * r) : 0;
      for (double u : {std::min(r, other), std::max(r, other)})
        if (u > u0 && u < u1) at[n++] = u;
    }
  } else if (c2 != 0) {
    const double u = -c1 / (2 * c2);
    if (u > u0 && u < u1) at[n++] = u;
  }
  at[n++] = u1;
  const double first = q(u0);
  double least = std::abs(first);
  for (int i = 1; i < n; ++i) {
    const double v = q(at[i]);
    if (!(v * first > 0)) return 0;
    least = std::min(least, std::abs(v));
  }
  return least;
}

// Each certificate is a Taylor bound from each end of [a, b] over its half, with the
// third and fourth derivatives bounded by the coefficients (third >= max |f'''|, fourth >= max |f''''|):
//   |f(a + u) - (f + f' u + f'' u^2 / 2 + f''' u^3 / 6)| <= fourth u^4 / 24,
//   |f'(a + u) - (f' + f'' u + f''' u^2 / 2)| <= fourth |u|^3 / 6,  |f''(a + u) - f''| <= third |u|.
struct Isolation {
  const Polynomial& p;
  double third, fourth;
  double zero;  // kZero, in f's units
  double (&roots)[kMaxRoots];
  int count = 0, budget = kBudget;

  Point at(double t) const { return evaluate_cs(p, t, std::cos(t), std::sin(t)); }
  // |f| > zero on [a, b].
  bool away_from_zero(const Point& a, const Point& b) const {
    const double half = (b.t - a.t) / 2, rest = fourth * half * half * half * half / 24;
    return least_size(a.f, a.d, a.d2 / 2, a.d3 / 6, 0, half) - rest > zero &&
           least_size(b.f, b.d, b.d2 / 2, b.d3 / 6, -half, 0) - rest > zero;
  }
  // |f| concave on [a, b] (f'' keeps the sign opposite to f's) and f of one sign at both ends:
  // no root, however small |f| is there (between two close roots).
  bool concave(const Point& a, const Point& b) const {
    const double rest = third * (b.t - a.t) / 2;
    return a.f * b.f > 0 && a.d2 * b.d2 > 0 && a.d2 * a.f < 0 && std::min(std::abs(a.d2), std::abs(b.d2)) > rest;
  }
  // f' keeps its sign on [a, b].
  bool monotone(const Point& a, const Point& b) const {
    const double half = (b.t - a.t) / 2, rest = fourth * half * half * half / 6;
    return a.d * b.d > 0 && least_size(a.d, a.d2, a.d3 / 2, 0, 0, half) > rest &&
           least_size(b.d, b.d2, b.d3 / 2, 0, -half, 0) > rest;
  }
  // The one root in [a, b] (f changes sign): Newton steps kept inside the bracket, else halving.
  bool refine(const Point& a, const Point& b) {
    if (count == kMaxRoots) return false;  // more roots than the degree allows: rounding, undecided
    double lo = a.t, hi = b.t, x = a.t - a.f * (b.t - a.t) / (b.f - a.f);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const bool low_negative = a.f < 0;
    for (int it = 0; it < 80; ++it) {
      double d;
      const double f = evaluate(p, x, &d);
      if (f == 0) break;
      ((f < 0) == low_negative ? lo : hi) = x;
      double next = x - f / d;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - x) <= 1e-15 * kTwoPi || hi - lo <= 1e-15 * kTwoPi;
      x = next;
      if (done) break;
    }
    roots[count++] = x >= kTwoPi ? x - kTwoPi : x;
    return true;
  }
  // false: an interval could not be decided.
  bool isolate(const Point& a, const Point& b, int depth) {
    const bool change = (a.f < 0) != (b.f < 0);
    if (change && monotone(a, b)) return refine(a, b);
    if (!change && (monotone(a, b) || away_from_zero(a, b) || concave(a, b))) return true;
    if (depth == kMaxDepth) return change && refine(a, b);  // roots within 1e-13 rad of each other count as one
    if (--budget < 0) return false;
    const Point m = at(0.5 * (a.t + b.t));
    return isolate(a, m, depth + 1) && isolate(m, b, depth + 1);
  }
};

const std::array<double, 2 * kGrid>& grid_angles() {
  static const std::array<double, 2 * kGrid> cs = [] {
    std::array<double, 2 * kGrid> v;
    for (int j = 0; j < kGrid; ++j) {
      v[2 * j] = std::cos(kTwoPi * j / kGrid);
      v[2 * j + 1] = std::sin(kTwoPi * j / kGrid);
    }
    return v;
  }();
  return cs;
}

}  // namespace

double sample_angle(int j) { return kTwoPi * j / kSamples; }

Polynomial interpolate(const double (&samples)[kSamples]) {
  // cos(k psi_j) and sin(k psi_j), the discrete Fourier basis of the samples.
  static const std::array<double, 2 * kSamples*(kDegree + 1)> basis = [] {
    std::array<double, 2 * kSamples*(kDegree + 1)> b;
    for (int j = 0; j < kSamples; ++j)
      for (int k = 0; k <= kDegree; ++k) {
        b[2 * (j * (kDegree + 1) + k)] = std::cos(k * sample_angle(j));
        b[2 * (j * (kDegree + 1) + k) + 1] = std::sin(k * sample_angle(j));
      }
    return b;
  }();
  Polynomial p;
  for (int j = 0; j < kSamples; ++j)
    for (int k = 0; k <= kDegree; ++k) {
      p.c[k] += samples[j] * basis[2 * (j * (kDegree + 1) + k)];
      p.s[k] += samples[j] * basis[2 * (j * (kDegree + 1) + k) + 1];
    }
  p.c[0] /= kSamples;
  p.s[0] = 0;
  for (int k = 1; k <= kDegree; ++k) {
    p.c[k] *= 2.0 / kSamples;
    p.s[k] *= 2.0 / kSamples;
  }
  return p;
}

double evaluate(const Polynomial& p, double psi, double* derivative) {
  const Point q = evaluate_cs(p, psi, std::cos(psi), std::sin(psi));
  if (derivative) *derivative = q.d;
  return q.f;
}

int real_roots(const Polynomial& p, double (&roots)[kMaxRoots]) {
  double size = std::abs(p.c[0]), third = 0, fourth = 0;
  for (int k = 1; k <= kDegree; ++k) {
    const double term = std::abs(p.c[k]) + std::abs(p.s[k]);
    size += term;
    third += k * k * k * term;
    fourth += k * k * k * k * term;
  }
  if (!(size > 0) || !std::isfinite(size)) return -1;
  Isolation iso{p, third, fourth, kZero * size, roots};
  const auto& cs = grid_angles();
  const Point first = evaluate_cs(p, 0, 1, 0);
  Point a = first;
  for (int j = 1; j <= kGrid; ++j) {
    Point b = first;
    b.t = kTwoPi;
    if (j < kGrid) b = evaluate_cs(p, kTwoPi * j / kGrid, cs[2 * j], cs[2 * j + 1]);
    if (!iso.isolate(a, b, 0)) return -1;
    a = b;
  }
  return iso.count;
}

}  // namespace kinegen::trig
