// Closed-form IK of any 6R arm (kinegen/codegen/general_6r_ik.hpp): compiled once here,
// not in every file that includes a generated header; the 24 x 24
// eigenproblems, most of its compile time, in general_6r_pencil.cpp.
#include "kinegen/codegen/general_6r_ik.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "kinegen/codegen/linalg.hpp"
#include "general_6r_pencil.hpp"

namespace kinegen::closed_form {

namespace general_6r_detail {
namespace {

using Vector14 = Eigen::Matrix<double, 14, 1>;
using Matrix69 = Eigen::Matrix<double, 6, 9>;

// The 14 quantities of a line (point p, direction l) that Raghavan and Roth
// showed stay linear in the sines and cosines on either side: p, l, p.p, p.l,
// p x l, (p.p) l - 2 (p.l) p.
inline Vector14 equations(const Eigen::Vector3d& p, const Eigen::Vector3d& l) {
  Vector14 e;
  e << p, l, p.dot(p), p.dot(l), p.cross(l), p.dot(p) * l - 2 * p.dot(l) * p;
  return e;
}

// (1, cos, sin) at the three interpolation angles 0, 2 pi / 3, 4 pi / 3, and its inverse.
inline const Eigen::Matrix3d& basis_inverse() {
  static const Eigen::Matrix3d inverse = [] {
    Eigen::Matrix3d v;
    for (int s = 0; s < 3; ++s) v.row(s) << 1, std::cos(2 * M_PI * s / 3), std::sin(2 * M_PI * s / 3);
    return Eigen::Matrix3d(v.inverse());
  }();
  return inverse;
}
inline double sample_angle(int s) { return 2 * M_PI * s / 3; }
inline Eigen::Vector3d basis(double angle) { return {1, std::cos(angle), std::sin(angle)}; }
// The 27 products b3[i] b4[j] b5[l] of three bases (1, cos, sin).
inline Eigen::Matrix<double, 27, 1> products(const Eigen::Vector3d& b3, const Eigen::Vector3d& b4, const Eigen::Vector3d& b5) {
  Eigen::Matrix<double, 27, 1> x;
  for (int i = 0; i < 27; ++i) x[i] = b3[i / 9] * b4[(i / 3) % 3] * b5[i % 3];
  return x;
}

// Joint k's angle shifted by these before its half-angle tangent is taken, so
// that a root at tangent infinity (angle pi) is as unlikely as any other value.
constexpr double kShift[3] = {0.7123, -0.4567, 1.2345};

// (1 + x^2) (1, cos(psi + shift), sin(psi + shift)) in powers (1, x, x^2) of x = tan(psi / 2).
inline Eigen::Matrix3d half_angle(double shift) {
  Eigen::Matrix3d rotate, powers;
  rotate << 1, 0, 0, 0, std::cos(shift), -std::sin(shift), 0, std::sin(shift), std::cos(shift);
  powers << 1, 0, 1, 1, 0, -1, 0, 2, 0;
  return rotate * powers;
}

inline Eigen::Matrix<double, 9, 9> kron(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  Eigen::Matrix<double, 9, 9> k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) k.block<3, 3>(3 * i, 3 * j) = a(i, j) * b;
  return k;
}

struct Sides {
  const AxisChain& c;
  // Axis 6 in frame 3 (where joint 3 turns), from joints 3 to 5.
  Vector14 left(double phi3, double phi4, double phi5) const {
    const Eigen::Isometry3d t = rz(phi3) * c.C[3] * rz(phi4) * c.C[4] * rz(phi5) * c.C[5];
    return equations(t.translation(), t.linear().col(2));
  }
  // The same line from the target T (chain frame 0 to frame 6), through joints 1 and 2.
  Vector14 right(const Eigen::Isometry3d& T, double phi1, double phi2) const {
    const Eigen::Isometry3d back = c.C[2].inverse() * rz(-phi2) * c.C[1].inverse() * rz(-phi1);
    return equations(back * T.translation(), back.linear() * T.linear().col(2));
  }
};

// The twelve equations in (x4^i x5^j), i <= 3, j <= 2, at joint 3's shifted angle psi: E y and x4 E y.
inline Matrix12 sigma(const Matrix69 (&E)[3], double psi) {
  const Matrix69 e = E[0] + std::cos(psi) * E[1] + std::sin(psi) * E[2];
  Matrix12 s = Matrix12::Zero();
  s.topLeftCorner<6, 9>() = e;
  s.bottomRightCorner<6, 9>() = e;
  return s;
}

// One real root psi of det sigma(psi): joints 4 and 5 from the null
// vector (x4^i x5^j), joints 1 and 2 from the eliminated linear system, joint 6
// from the orientation.
struct Root {
  const AxisChain& c;
  const Matrix69 (&E)[3];  // E(psi) = E0 + cos(psi) E1 + sin(psi) E2
  const Eigen::HouseholderQR<Eigen::Matrix<double, 14, 8>>& qr;
  const Eigen::Matrix<double, 14, 27>& left;
  const Eigen::Isometry3d& T;

  template <class Add>
  void add(double psi, Add& out) const {
    Candidate k;
    k.set(2, psi + kShift[0]);
    // Inverse iteration for the null vector, shifted by 1e-14 of the matrix's size so that a
    // root that rounding made exactly singular still factors.
    Matrix12 m = sigma(E, psi);
    m.diagonal().array() += 1e-14 * m.cwiseAbs().maxCoeff();
    const Eigen::PartialPivLU<Matrix12> lu(m);
    Eigen::Matrix<double, 12, 1> z;
    z << 0.31, -0.52, 0.23, 0.74, -0.15, 0.46, 0.27, -0.38, 0.69, 0.11, -0.92, 0.53;
    for (int it = 0; it < 2; ++it) z = lu.solve(z).normalized();
    // An exactly zero pivot (the matrix's repeated blocks can cancel to the last bit, shift and
    // all): the null vector is then the smallest singular vector.
    if (!z.allFinite()) z = linalg::smallest_right_singular_vector(sigma(E, psi));
    if (!z.allFinite()) return;
    auto at = [&](int i, int j) { return z[3 * i + j]; };
    int row = 0, column = 0;
    for (int i = 1; i < 4; ++i) row = z.segment<3>(3 * i).cwiseAbs().sum() > z.segment<3>(3 * row).cwiseAbs().sum() ? i : row;
    double best = -1;
    for (int j = 0; j < 3; ++j) {
      double size = 0;
      for (int i = 0; i < 4; ++i) size += std::abs(at(i, j));
      if (size > best) best = size, column = j;
    }
    int i4 = 0, j5 = 0;
    for (int i = 1; i < 3; ++i) {
      if (std::abs(at(i, column)) + std::abs(at(i + 1, column)) > std::abs(at(i4, column)) + std::abs(at(i4 + 1, column))) i4 = i;
    }
    if (std::abs(at(row, 2)) + std::abs(at(row, 1)) > std::abs(at(row, 1)) + std::abs(at(row, 0))) j5 = 1;
    // Joints 4 and 5 from their half-angle tangents (x = sin / cos of the half angle), joints 1
    // and 2 from the eliminated system, joint 6 from the orientation: cosines and sines throughout.
    half_angle_turn(at(i4, column), at(i4 + 1, column), 1, k);
    half_angle_turn(at(row, j5), at(row, j5 + 1), 2, k);
    const Eigen::Matrix<double, 27, 1> x = monomials(k);
    const Eigen::Matrix<double, 8, 1> x12 = qr.solve(Vector14(left * x));
    unit(x12[2], x12[5], 0, k);
    unit(x12[0], x12[1], 1, k);
    Eigen::Matrix3d upto = Eigen::Matrix3d::Identity();
    for (int j = 0; j < 5; ++j) upto = upto * rz(k.c[j], k.s[j]).linear() * c.C[j + 1].linear();
    const Eigen::Matrix3d last = upto.transpose() * T.linear();
    unit(last(0, 0), last(1, 0), 5, k);
    out(k);
  }

  // Joint 3 + j's angle 2 atan2(b, a) + kShift[j] as its cosine and sine.
  static void half_angle_turn(double a, double b, int j, Candidate& k) {
    const double r = a * a + b * b, cd = r > 0 ? (a * a - b * b) / r : 1, sd = r > 0 ? 2 * a * b / r : 0;
    const double cs = std::cos(kShift[j]), sn = std::sin(kShift[j]);
    k.c[2 + j] = cd * cs - sd * sn;
    k.s[2 + j] = sd * cs + cd * sn;
  }
  // Joint j's angle atan2(y, x) as its cosine and sine.
  static void unit(double x, double y, int j, Candidate& k) {
    const double r = std::hypot(x, y);
    k.c[j] = r > 0 ? x / r : 1;
    k.s[j] = r > 0 ? y / r : 0;
  }
  // general_6r_monomials of joints 3 to 5's cosines and sines.
  static Eigen::Matrix<double, 27, 1> monomials(const Candidate& k) {
    return products({1, k.c[2], k.s[2]}, {1, k.c[3], k.s[3]}, {1, k.c[4], k.s[4]});
  }
};

}  // namespace
}  // namespace general_6r_detail

// The left side by exact interpolation on the 3 x 3 x 3 grid of angles
// (samples = left (V x V x V)^T), and the right side for target fk on the 3 x 3 grid.
Eigen::Matrix<double, 14, 27> general_6r_left(const AxisChain& chain) {
  using namespace general_6r_detail;
  const Sides sides{chain};
  const Eigen::Matrix3d& vi = basis_inverse();
  Eigen::Matrix<double, 14, 27> samples;
  Eigen::Matrix<double, 27, 27> inverse;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int d = 0; d < 3; ++d) {
        samples.col(9 * a + 3 * b + d) = sides.left(sample_angle(a), sample_angle(b), sample_angle(d));
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            for (int l = 0; l < 3; ++l) inverse(9 * a + 3 * b + d, 9 * i + 3 * j + l) = vi(a, i) * vi(b, j) * vi(d, l);
      }
  return samples * inverse.transpose();
}

Eigen::Matrix<double, 14, 1> general_6r_left_at(const AxisChain& chain, double phi3, double phi4, double phi5) {
  return general_6r_detail::Sides{chain}.left(phi3, phi4, phi5);
}

Eigen::Matrix<double, 27, 1> general_6r_monomials(double phi3, double phi4, double phi5) {
  using general_6r_detail::basis;
  return general_6r_detail::products(basis(phi3), basis(phi4), basis(phi5));
}

Eigen::Matrix<double, 14, 9> general_6r_right(const AxisChain& chain, const Eigen::Isometry3d& fk) {
  using namespace general_6r_detail;
  const Sides sides{chain};
  const Eigen::Isometry3d T = chain.C[0].inverse() * fk * chain.C[6].inverse();
  const Eigen::Matrix3d& vi = basis_inverse();
  Eigen::Matrix<double, 14, 9> samples;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) samples.col(3 * a + b) = sides.right(T, sample_angle(a), sample_angle(b));
  return samples * kron(vi, vi).transpose();
}

namespace {

using general_6r_detail::Matrix12;
using general_6r_detail::Matrix69;
using general_6r_detail::pencil_roots;

// The pencil's matrices: (1 + y^2) sigma(psi) = S0 + S1 y + S2 y^2, y = tan(psi / 2).
void pencil(const Matrix69 (&E)[3], Matrix12 (&S)[3]) {
  const Matrix69 H[3] = {E[0] + E[1], 2 * E[2], E[0] - E[1]};
  for (int k = 0; k < 3; ++k) {
    S[k].setZero();
    S[k].topLeftCorner<6, 9>() = H[k];
    S[k].bottomRightCorner<6, 9>() = H[k];
  }
}

}  // namespace

int general_6r_candidates(const General6R& d, const Eigen::Matrix<double, 14, 9>& right, const Eigen::Isometry3d& fk,
                          Candidate (&out)[kGeneral6RMaxCandidates], const char** why_not) {
  using namespace general_6r_detail;
  const AxisChain& c = d.chain;
  const Eigen::Isometry3d T = c.inverse[0] * fk * c.inverse[6];
  // right(:, 1..8) x12 = left(phi3, phi4, phi5) - right(:, 0): eliminate x12 by the left null space.
  const Eigen::Matrix<double, 14, 8> Q = right.rightCols<8>();
  const Eigen::HouseholderQR<Eigen::Matrix<double, 14, 8>> qr(Q);
  const auto diagonal = qr.matrixQR().diagonal().cwiseAbs();
  if (!(diagonal.minCoeff() > 1e-9 * diagonal.maxCoeff())) {
    if (why_not) *why_not = "the elimination of joints 1 and 2 loses rank for this target";
    return -1;
  }
  // The last 6 rows of H^T left are the null space N applied to it.
  Eigen::Matrix<double, 14, 27> left = d.left;
  left.col(0) -= right.col(0);
  Eigen::Matrix<double, 14, 27> rotated = left;
  rotated.applyOnTheLeft(qr.householderQ().adjoint());
  Matrix69 M[3];
  for (int i = 0; i < 3; ++i) M[i] = rotated.block<6, 9>(8, 9 * i);
  // Joint 3 shifted by kShift[0]: E(psi) = (M0 + cos(psi) A1 + sin(psi) A2) K in the half-angle monomials of joints 4, 5.
  const double cs = std::cos(kShift[0]), sn = std::sin(kShift[0]);
  const Matrix69 A1 = M[1] * cs + M[2] * sn, A2 = M[2] * cs - M[1] * sn;
  const Eigen::Matrix<double, 9, 9> K = kron(half_angle(kShift[1]), half_angle(kShift[2]));
  const Matrix69 E[3] = {M[0] * K, A1 * K, A2 * K};
  // The real roots of det sigma(psi): the pencil's eigenvalues. (The roots of the degree-16 tangent
  // polynomial from a companion matrix, and of the determinant as a trigonometric polynomial of degree
  // 8 isolated with certificates, cost more: measured, docs/benchmarks.md.)
  double psis[24];
  Matrix12 S[3];
  pencil(E, S);
  const int roots = pencil_roots(S, psis, why_not);
  if (roots < 0) return -1;
  const Root root{c, E, qr, left, T};
  int found = 0;
  auto keep = [&](const Candidate& k) { out[found++] = k; };
  for (int i = 0; i < roots; ++i) root.add(psis[i], keep);
  return found;
}

}  // namespace kinegen::closed_form
