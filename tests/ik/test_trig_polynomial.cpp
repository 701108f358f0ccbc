// Real roots of a trigonometric polynomial of degree 8 (codegen/trig_polynomial.hpp),
// what the general 6R elimination takes joint 3's roots from: polynomials with
// known roots (products of sin((psi - r) / 2) pairs), roots close together,
// factors without real roots, and a double root, which must not be guessed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "kinegen/codegen/trig_polynomial.hpp"

namespace {

namespace trig = kinegen::trig;

// prod over pairs: sin((psi - a) / 2) sin((psi - b) / 2) (degree 1 each), times
// (1.5 + cos(psi - c)) for each factor without a real root; 8 factors in all.
struct Product {
  std::vector<double> roots, rootless;
  double operator()(double psi) const {
    double f = 1;
    for (double r : roots) f *= std::sin((psi - r) / 2);
    for (double c : rootless) f *= 1.5 + std::cos(psi - c);
    return f;
  }
  trig::Polynomial polynomial() const {
    double samples[trig::kSamples];
    for (int j = 0; j < trig::kSamples; ++j) samples[j] = (*this)(trig::sample_angle(j));
    return trig::interpolate(samples);
  }
};

double circle_distance(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

// Every expected root found once, and nothing else: within tolerance, or within what the samples'
// rounding allows where the root is ill-conditioned (among 16 random roots some cluster, where the
// product is 1e-13 of its largest value: 1e-15 of the samples' sum over the slope, 100 times; the
// general 6R elimination refines such roots on the determinant itself).
void expect_roots(const Product& f, double tolerance, const char* what) {
  const trig::Polynomial p = f.polynomial();
  double total = 0;
  for (int j = 0; j < trig::kSamples; ++j) total += std::abs(f(trig::sample_angle(j)));
  double found[trig::kMaxRoots];
  const int n = trig::real_roots(p, found);
  ASSERT_EQ(n, static_cast<int>(f.roots.size())) << what;
  std::vector<bool> used(n, false);
  for (double r : f.roots) {
    int best = -1;
    for (int i = 0; i < n; ++i) {
      if (!used[i] && (best < 0 || circle_distance(found[i], r) < circle_distance(found[best], r))) best = i;
    }
    ASSERT_GE(best, 0);
    double slope;
    trig::evaluate(p, r, &slope);
    const double allowed = tolerance + 100 * 1e-15 * total / std::abs(slope);
    EXPECT_LT(circle_distance(found[best], r), allowed) << what << ": root " << r << " found as " << found[best];
    used[best] = true;
  }
}

TEST(TrigPolynomial, InterpolationIsExactForDegreeEight) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  Product f;
  for (int i = 0; i < 16; ++i) f.roots.push_back(angle(rng));
  const trig::Polynomial p = f.polynomial();
  for (int k = 0; k < 50; ++k) {
    const double psi = angle(rng);
    double derivative;
    EXPECT_NEAR(trig::evaluate(p, psi, &derivative), f(psi), 1e-14);
    const double h = 1e-6;
    EXPECT_NEAR(derivative, (f(psi + h) - f(psi - h)) / (2 * h), 1e-8);
  }
}

TEST(TrigPolynomial, FindsEveryRealRootOfRandomPolynomials) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  for (int trial = 0; trial < 500; ++trial) {
    Product f;
    const int pairs = trial % 9;  // 0 to 8 pairs of real roots, the rest of the degree without
    for (int i = 0; i < 2 * pairs; ++i) f.roots.push_back(angle(rng));
    for (int i = pairs; i < 8; ++i) f.rootless.push_back(angle(rng));
    expect_roots(f, 1e-9, "random roots");
  }
}

TEST(TrigPolynomial, SeparatesRootsCloseTogether) {
  for (double gap : {1e-2, 1e-3, 1e-4}) {
    Product f;
    f.roots = {1.0, 1.0 + gap, 3.0, 3.0 + 0.5 * gap};
    for (int i = 2; i < 8; ++i) f.rootless.push_back(0.7 * i);
    expect_roots(f, 1e-9, "close roots");
  }
}

TEST(TrigPolynomial, ADoubleRootIsNotGuessed) {
  // A double root (two solutions merged) or a complex pair within rounding of the circle: the
  // isolation gives up (the caller takes the eigenproblem) rather than returning one root or none.
  for (double lift : {0.0, 1e-14}) {
    Product f;
    f.roots = {2.0, 2.0, 4.0, 5.0};
    for (int i = 2; i < 8; ++i) f.rootless.push_back(0.9 * i);
    trig::Polynomial p = f.polynomial();
    p.c[0] += lift;
    double found[trig::kMaxRoots];
    const int n = trig::real_roots(p, found);
    if (n < 0) continue;
    // Rounding may instead split it: then into roots at the double root, at least two, and the simple roots.
    int near = 0, simple = 0;
    for (int i = 0; i < n; ++i) {
      near += circle_distance(found[i], 2.0) < 1e-6;
      simple += circle_distance(found[i], 4.0) < 1e-9 || circle_distance(found[i], 5.0) < 1e-9;
    }
    EXPECT_GE(near, 2) << "lift " << lift;
    EXPECT_EQ(simple, 2) << "lift " << lift;
    EXPECT_EQ(near + simple, n) << "lift " << lift;
  }
}

TEST(TrigPolynomial, ZeroHasNoIsolatedRoots) {
  double found[trig::kMaxRoots];
  EXPECT_EQ(trig::real_roots(trig::Polynomial{}, found), -1);
}

}  // namespace
