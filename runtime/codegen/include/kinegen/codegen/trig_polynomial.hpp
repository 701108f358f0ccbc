// Real roots of a trigonometric polynomial of degree 8,
//   f(psi) = c0 + sum_{k=1..8} (c_k cos(k psi) + s_k sin(k psi)),
// on the whole circle, fixed size and without allocation: what the general 6R
// elimination's determinant is in joint 3's angle (general_6r_ik.hpp). The
// roots are isolated with certificates, not guessed from samples: an interval
// holds no root when a Taylor bound keeps |f| away from zero on it, and exactly
// one when f changes sign and f' cannot vanish on it (Taylor's remainder from
// both ends, with |f'''| bounded by the coefficients); other intervals are
// halved, and each root is then found by Newton steps kept inside its
// bracket. A root that cannot be isolated
// (a double root, two roots closer than rounding separates, a complex pair
// within rounding of the circle) makes the isolation give up instead of
// guessing: the caller then takes a method that decides it (an eigenproblem).
#pragma once

namespace kinegen::trig {

inline constexpr int kDegree = 8;
inline constexpr int kMaxRoots = 2 * kDegree;

struct Polynomial {
  double c[kDegree + 1] = {};  // c[0] is the constant
  double s[kDegree + 1] = {};  // s[0] is unused (zero)
};

// The polynomial through 2 kDegree + 1 samples at psi_j = 2 pi j / (2 kDegree + 1),
// j = 0 .. 2 kDegree (exact for a polynomial of degree kDegree at most).
inline constexpr int kSamples = 2 * kDegree + 1;
double sample_angle(int j);
Polynomial interpolate(const double (&samples)[kSamples]);

// f(psi), and f'(psi) when derivative is given.
double evaluate(const Polynomial& p, double psi, double* derivative = nullptr);

// Writes the real roots in [0, 2 pi) and returns their count; -1 when a root
// cannot be isolated (above) or f vanishes identically.
int real_roots(const Polynomial& p, double (&roots)[kMaxRoots]);

}  // namespace kinegen::trig
