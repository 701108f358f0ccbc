// Real roots of polynomials of degree <= 4, fixed size and without allocation,
// for analytic inverse kinematics (generated ik() and the run-time solver).
// Closed forms (stable quadratic, trigonometric / Cardano cubic, Ferrari quartic
// through its resolvent cubic) give the candidates and Newton steps on the
// original polynomial polish them. Written here rather than taken from Eigen's
// PolynomialSolver (companion-matrix eigenvalues): that costs about 1 us per
// quartic and allocates; this costs tens of nanoseconds.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "kinegen/codegen/decision_margins.hpp"

namespace kinegen {

namespace polynomial_detail {

inline double evaluate(const std::array<double, 5>& c, int degree, double x, double* derivative = nullptr) {
  double value = c[degree], slope = 0;
  for (int k = degree - 1; k >= 0; --k) {
    slope = slope * x + value;
    value = value * x + c[k];
  }
  if (derivative) *derivative = slope;
  return value;
}

// Sum of |c_k x^k|: the size of the rounding error of evaluate().
inline double magnitude(const std::array<double, 5>& c, int degree, double x) {
  double sum = 0, power = 1;
  for (int k = 0; k <= degree; ++k, power *= std::abs(x)) sum += std::abs(c[k]) * power;
  return sum;
}

// Roots of x^2 + b x + c; a slightly negative discriminant (a double root
// under rounding) counts as zero. Returns how many were written.
inline int monic_quadratic(double b, double c, double* out) {
  double disc = b * b - 4 * c;
  if (disc < 0) {
    if (disc < -1e-9 * (b * b + 4 * std::abs(c))) return 0;
    disc = 0;
  }
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  if (q == 0) {
    out[0] = 0;
    out[1] = 0;
    return 2;
  }
  out[0] = q;
  out[1] = c / q;
  return 2;
}

// Real roots of x^3 + a x^2 + b x + c, largest first when there are three.
// A near-double root (discriminant within rounding of zero) is returned too.
inline int monic_cubic(double a, double b, double c, double* out) {
  const double p = b - a * a / 3, q = 2 * a * a * a / 27 - a * b / 3 + c;
  const double shift = -a / 3;
  const double half_q = q / 2, third_p = p / 3;
  const double disc = half_q * half_q + third_p * third_p * third_p;
  const double scale = half_q * half_q + std::abs(third_p * third_p * third_p);
  if (disc > 1e-12 * scale) {
    const double A = -std::copysign(std::cbrt(std::abs(half_q) + std::sqrt(disc)), q);
    const double t = A == 0 ? 0 : A - third_p / A;
    out[0] = t + shift;
    if (disc < 1e-6 * scale) {
      out[1] = -t / 2 + shift;  // the double root the discriminant may have hidden
      return 2;
    }
    return 1;
  }
  if (third_p >= 0) {  // p = q = 0: a triple root
    out[0] = shift;
    return 1;
  }
  const double r = std::sqrt(-third_p);
  const double phi = std::acos(std::clamp(-half_q / (r * r * r), -1.0, 1.0));
  out[0] = 2 * r * std::cos(phi / 3) + shift;
  out[1] = 2 * r * std::cos((phi + 2 * M_PI) / 3) + shift;
  out[2] = 2 * r * std::cos((phi + 4 * M_PI) / 3) + shift;
  return 3;
}

}  // namespace polynomial_detail

// Degree of c[0] + c[1] x + ... + c[4] x^4 once leading coefficients below
// `relative` x the largest are dropped; -1 for the zero polynomial.
inline int effective_degree(const std::array<double, 5>& c, double relative = 1e-11) {
  double largest = 0;
  for (double v : c) largest = std::max(largest, std::abs(v));
  if (largest == 0) return -1;
  int degree = 4;
  while (degree > 0 && std::abs(c[degree]) <= relative * largest) --degree;
  return degree;
}

namespace polynomial_detail {

// How near p (degree <= 4) came to a pair of roots more: its value at each
// extremum that does not reach zero (a minimum above it, a maximum below), over
// (1 + u^2)^2 for u = tan(x / 2) (`half_angle`: the equation's own value).
inline void note_margins(const std::array<double, 5>& c, int degree, bool half_angle, DecisionMargins& m) {
  double e[3];
  int extrema = 0;
  const double lead = degree * c[degree];
  if (degree == 2) {
    e[extrema++] = -c[1] / (2 * c[2]);
  } else if (degree == 3) {
    extrema = monic_quadratic(2 * c[2] / lead, c[1] / lead, e);
  } else if (degree == 4) {
    extrema = monic_cubic(3 * c[3] / lead, 2 * c[2] / lead, c[1] / lead, e);
  }
  for (int k = 0; k < extrema; ++k) {
    double curvature = 0;  // p'' (e), by Horner
    for (int d = degree; d >= 2; --d) curvature = curvature * e[k] + d * (d - 1) * c[d];
    const double value = evaluate(c, degree, e[k]);
    if (value * curvature <= 0) continue;  // this extremum lies between two roots (or on one)
    const double weight = half_angle ? (1 + e[k] * e[k]) * (1 + e[k] * e[k]) : 1.0;
    m.note_gap(std::abs(value) / weight);
  }
}

}  // namespace polynomial_detail

// Real roots of c[0] + c[1] x + ... + c[4] x^4 (degree from effective_degree),
// each polished by Newton steps and kept only if the polynomial vanishes there
// to rounding. A double root may be listed twice. Returns the count (<= 4).
// With `margins`, how near the count came to changing (x = tan of a half angle
// when `half_angle`; the polynomial in the equation's units).
inline int real_roots(const std::array<double, 5>& c, std::array<double, 4>& roots, DecisionMargins* margins = nullptr,
                      bool half_angle = false) {
  using namespace polynomial_detail;
  const int degree = effective_degree(c);
  if (degree <= 0) return 0;
  double candidates[4];
  int n = 0;
  const double lead = c[degree];
  if (degree == 1) {
    candidates[n++] = -c[0] / c[1];
  } else if (degree == 2) {
    n = monic_quadratic(c[1] / lead, c[0] / lead, candidates);
  } else if (degree == 3) {
    n = monic_cubic(c[2] / lead, c[1] / lead, c[0] / lead, candidates);
  } else {
    // Ferrari: x = y - a/4 gives y^4 + p y^2 + q y + r, which factors into two
    // quadratics through the largest root m of its resolvent cubic.
    const double a = c[3] / lead, b = c[2] / lead, cc = c[1] / lead, d = c[0] / lead;
    const double a2 = a * a;
    const double p = b - 3 * a2 / 8;
    const double q = cc - a * b / 2 + a2 * a / 8;
    const double r = d - a * cc / 4 + a2 * b / 16 - 3 * a2 * a2 / 256;
    const double shift = -a / 4;
    double y[4];
    int found = 0;
    const double size = p * p + std::abs(r);
    if (q * q <= 1e-24 * size * std::max(1.0, std::sqrt(size))) {
      // Biquadratic: y^2 = z with z^2 + p z + r = 0.
      double z[2];
      const int nz = monic_quadratic(p, r, z);
      for (int i = 0; i < nz; ++i) {
        if (z[i] >= 0) {
          y[found++] = std::sqrt(z[i]);
          y[found++] = -std::sqrt(z[i]);
        } else if (z[i] > -1e-9 * std::sqrt(size)) {
          y[found++] = 0;
        }
      }
    } else {
      double ms[3];
      const int nm = monic_cubic(p, p * p / 4 - r, -q * q / 8, ms);
      double m = ms[0];
      for (int i = 1; i < nm; ++i) m = std::max(m, ms[i]);
      // Polish m on the resolvent (it sets the accuracy of both quadratics).
      for (int it = 0; it < 2 && m > 0; ++it) {
        const double f = ((m + p) * m + (p * p / 4 - r)) * m - q * q / 8;
        const double df = (3 * m + 2 * p) * m + (p * p / 4 - r);
        if (df != 0) m -= f / df;
      }
      if (m > 0) {
        const double s = std::sqrt(2 * m);
        found += monic_quadratic(-s, p / 2 + m + q / (2 * s), y + found);
        found += monic_quadratic(s, p / 2 + m - q / (2 * s), y + found);
      }
    }
    for (int i = 0; i < found; ++i) candidates[n++] = y[i] + shift;
  }
  int count = 0;
  for (int i = 0; i < n; ++i) {
    double x = candidates[i];
    for (int it = 0; it < 3; ++it) {
      double slope;
      const double f = evaluate(c, degree, x, &slope);
      if (slope == 0 || f == 0) break;
      const double step = f / slope;
      x -= step;
      if (std::abs(step) <= 1e-15 * std::abs(x)) break;
    }
    if (std::abs(evaluate(c, degree, x)) <= 1e-7 * magnitude(c, degree, x)) roots[count++] = x;
  }
  if (margins) note_margins(c, degree, half_angle, *margins);
  return count;
}

}  // namespace kinegen
