// The general 6R elimination's 24 x 24 eigenproblem (general_6r_pencil.hpp).
#include "general_6r_pencil.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <complex>

namespace kinegen::closed_form::general_6r_detail {

namespace {

// Eigenvalues whose imaginary part is below this (relative) are taken as real roots (a
// candidate that is no solution costs only its FK check; the spurious roots +-i stay out).
constexpr double kRealRoot = 1e-6;

}  // namespace

int pencil_roots(const Matrix12 (&S)[3], double (&psis)[24], const char** why_not) {
  // A pencil singular at every y (det identically zero) has no isolated roots:
  // special geometries (several axes meeting or parallel) do this. Its leading
  // matrix is then singular too, so only that case needs the check: one LU at
  // a generic y (its pivots' spread).
  auto spread = [](const Eigen::PartialPivLU<Matrix12>& lu) {
    const auto d = lu.matrixLU().diagonal().cwiseAbs();
    return d.minCoeff() / d.maxCoeff();
  };
  const Eigen::PartialPivLU<Matrix12> lead(S[2]);
  const bool monic = spread(lead) > 1e-10;
  if (!monic && !(spread(Eigen::PartialPivLU<Matrix12>(S[0] + 0.37 * S[1] + 0.37 * 0.37 * S[2])) > 1e-14)) {
    if (why_not) *why_not = "the elimination's 12 x 12 matrix is singular for every joint 3 (a special geometry)";
    return -1;
  }
  using Matrix24 = Eigen::Matrix<double, 24, 24>;
  int roots = 0;
  if (monic) {
    Matrix24 A = Matrix24::Zero();
    A.topRightCorner<12, 12>().setIdentity();
    A.bottomLeftCorner<12, 12>() = -lead.solve(S[0]);
    A.bottomRightCorner<12, 12>() = -lead.solve(S[1]);
    const Eigen::EigenSolver<Matrix24> eigen(A, false);
    if (eigen.info() != Eigen::Success) {
      if (why_not) *why_not = "the eigenproblem did not converge for this target";
      return -1;
    }
    for (int i = 0; i < 24; ++i) {
      const std::complex<double> y = eigen.eigenvalues()[i];
      if (std::abs(y.imag()) <= kRealRoot * (1 + std::abs(y))) psis[roots++] = 2 * std::atan(y.real());
    }
    return roots;
  }
  Matrix24 A = Matrix24::Zero(), B = Matrix24::Zero();
  A.topRightCorner<12, 12>().setIdentity();
  A.bottomLeftCorner<12, 12>() = -S[0];
  A.bottomRightCorner<12, 12>() = -S[1];
  B.topLeftCorner<12, 12>().setIdentity();
  B.bottomRightCorner<12, 12>() = S[2];
  Eigen::GeneralizedEigenSolver<Matrix24> eigen(A, B, false);
  if (eigen.info() != Eigen::Success) {
    if (why_not) *why_not = "the generalized eigenproblem did not converge for this target";
    return -1;
  }
  for (int i = 0; i < 24; ++i) {
    const std::complex<double> alpha = eigen.alphas()[i];
    const double beta = eigen.betas()[i];
    if (std::abs(beta) < 1e-12 * std::abs(alpha)) {  // y at infinity: psi = pi
      psis[roots++] = M_PI;
      continue;
    }
    const std::complex<double> y = alpha / beta;
    if (std::abs(y.imag()) <= kRealRoot * (1 + std::abs(y))) psis[roots++] = 2 * std::atan(y.real());
  }
  return roots;
}

}  // namespace kinegen::closed_form::general_6r_detail
