// Batch<W>: W doubles evaluated together, one configuration per lane. Generated
// code instantiated with it evaluates W configurations per call in SIMD
// registers (GCC/Clang vector extensions; the widest unit -march allows).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

namespace kinegen {

#if defined(__AVX512F__)
inline constexpr int kNativeBatchWidth = 8;
#elif defined(__AVX__)
inline constexpr int kNativeBatchWidth = 4;
#else
inline constexpr int kNativeBatchWidth = 2;
#endif

namespace detail {
// GCC/Clang vector types (the attribute cannot take a template-dependent size).
template <int W> struct DoubleVector;
template <> struct DoubleVector<2> { typedef double type __attribute__((vector_size(16))); };
template <> struct DoubleVector<4> { typedef double type __attribute__((vector_size(32))); };
template <> struct DoubleVector<8> { typedef double type __attribute__((vector_size(64))); };
}  // namespace detail

template <int W>
struct Batch {
  using Vector = typename detail::DoubleVector<W>::type;
  Vector v;

  Batch() = default;
  Batch(double x) : v(Vector{} + x) {}  // broadcast; implicit so constants mix in
  static Batch from(Vector value) {
    Batch b;
    b.v = value;
    return b;
  }
  double operator[](int lane) const { return v[lane]; }
  double& lane(int i) { return reinterpret_cast<double*>(&v)[i]; }

  Batch& operator+=(const Batch& o) { v += o.v; return *this; }
  Batch& operator-=(const Batch& o) { v -= o.v; return *this; }
  Batch& operator*=(const Batch& o) { v *= o.v; return *this; }
  Batch& operator/=(const Batch& o) { v /= o.v; return *this; }
};

template <int W> inline Batch<W> operator+(Batch<W> a, const Batch<W>& b) { return a += b; }
template <int W> inline Batch<W> operator-(Batch<W> a, const Batch<W>& b) { return a -= b; }
template <int W> inline Batch<W> operator*(Batch<W> a, const Batch<W>& b) { return a *= b; }
template <int W> inline Batch<W> operator/(Batch<W> a, const Batch<W>& b) { return a /= b; }
template <int W> inline Batch<W> operator+(Batch<W> a, double b) { return a += Batch<W>(b); }
template <int W> inline Batch<W> operator-(Batch<W> a, double b) { return a -= Batch<W>(b); }
template <int W> inline Batch<W> operator*(Batch<W> a, double b) { return a *= Batch<W>(b); }
template <int W> inline Batch<W> operator+(double a, const Batch<W>& b) { return Batch<W>(a) += b; }
template <int W> inline Batch<W> operator-(double a, const Batch<W>& b) { return Batch<W>(a) -= b; }
template <int W> inline Batch<W> operator*(double a, const Batch<W>& b) { return Batch<W>(a) *= b; }
template <int W> inline Batch<W> operator-(const Batch<W>& a) { return Batch<W>::from(-a.v); }

}  // namespace kinegen

namespace Eigen {
template <int W>
struct NumTraits<kinegen::Batch<W>> : NumTraits<double> {
  typedef kinegen::Batch<W> Real;
  typedef kinegen::Batch<W> NonInteger;
  typedef kinegen::Batch<W> Nested;
  typedef kinegen::Batch<W> Literal;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0,
         ReadCost = 1, AddCost = 1, MulCost = 1 };
};
namespace internal {
// A Batch is aligned by its own vector type (16 to 64 bytes). Eigen's static
// alignment, capped at 16 bytes here (EIGEN_MAX_ALIGN_BYTES, eigen_abi.hpp),
// must not ask a fixed-size matrix of them for less: an alignas weaker than the
// type's own is ill-formed (clang rejects it; GCC ignores it). 0: the type's own.
template <int W, int Size>
struct compute_default_alignment<kinegen::Batch<W>, Size> {
  enum { value = 0 };
};
template <int W>
struct compute_default_alignment<kinegen::Batch<W>, Dynamic> {
  enum { value = EIGEN_MAX_ALIGN_BYTES };
};
}  // namespace internal
}  // namespace Eigen
