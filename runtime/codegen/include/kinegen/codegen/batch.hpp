// Batch<W>: W doubles evaluated together, one configuration per lane. Generated
// code instantiated with it evaluates W configurations per call in SIMD
// registers (GCC/Clang vector extensions; the widest unit -march allows).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <utility>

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
template <int W>
struct DoubleVector;
template <>
struct DoubleVector<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct DoubleVector<4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct DoubleVector<8> {
  typedef double type __attribute__((vector_size(64)));
};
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

  Batch& operator+=(const Batch& o) {
    v += o.v;
    return *this;
  }
  Batch& operator-=(const Batch& o) {
    v -= o.v;
    return *this;
  }
  Batch& operator*=(const Batch& o) {
    v *= o.v;
    return *this;
  }
  Batch& operator/=(const Batch& o) {
    v /= o.v;
    return *this;
  }
};

template <int W>
inline Batch<W> operator+(Batch<W> a, const Batch<W>& b) {
  return a += b;
}
template <int W>
inline Batch<W> operator-(Batch<W> a, const Batch<W>& b) {
  return a -= b;
}
template <int W>
inline Batch<W> operator*(Batch<W> a, const Batch<W>& b) {
  return a *= b;
}
template <int W>
inline Batch<W> operator/(Batch<W> a, const Batch<W>& b) {
  return a /= b;
}
template <int W>
inline Batch<W> operator+(Batch<W> a, double b) {
  return a += Batch<W>(b);
}
template <int W>
inline Batch<W> operator-(Batch<W> a, double b) {
  return a -= Batch<W>(b);
}
template <int W>
inline Batch<W> operator*(Batch<W> a, double b) {
  return a *= Batch<W>(b);
}
template <int W>
inline Batch<W> operator+(double a, const Batch<W>& b) {
  return Batch<W>(a) += b;
}
template <int W>
inline Batch<W> operator-(double a, const Batch<W>& b) {
  return Batch<W>(a) -= b;
}
template <int W>
inline Batch<W> operator*(double a, const Batch<W>& b) {
  return Batch<W>(a) *= b;
}
template <int W>
inline Batch<W> operator-(const Batch<W>& a) {
  return Batch<W>::from(-a.v);
}

namespace detail {
// One stage of an in-register transpose: rows a and b (H apart) swap their
// off-diagonal H x H blocks, one two-vector shuffle each.
template <int W, int H, std::size_t... P>
void swap_blocks(typename DoubleVector<W>::type& a, typename DoubleVector<W>::type& b, std::index_sequence<P...>) {
  const typename DoubleVector<W>::type low = __builtin_shufflevector(a, b, ((P & H) ? W + P - H : P)...);
  const typename DoubleVector<W>::type high = __builtin_shufflevector(a, b, ((P & H) ? W + P : P + H)...);
  a = low;
  b = high;
}
template <int W, int H>
void transpose_stage(Batch<W> (&rows)[W]) {
  if constexpr (H >= 1) {
    for (int i = 0; i < W; ++i) {
      if (!(i & H)) swap_blocks<W, H>(rows[i].v, rows[i + H].v, std::make_index_sequence<W>());
    }
    transpose_stage<W, H / 2>(rows);
  }
}
}  // namespace detail

// rows[k][l] becomes rows[l][k]: W batches of W lanes transposed in registers
// (log2 W stages of W shuffles), so that W results of one lane leave in one store.
template <int W>
void transpose(Batch<W> (&rows)[W]) {
  detail::transpose_stage<W, W / 2>(rows);
}

}  // namespace kinegen

namespace Eigen {
template <int W>
struct NumTraits<kinegen::Batch<W>> : NumTraits<double> {
  typedef kinegen::Batch<W> Real;
  typedef kinegen::Batch<W> NonInteger;
  typedef kinegen::Batch<W> Nested;
  typedef kinegen::Batch<W> Literal;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0, ReadCost = 1, AddCost = 1, MulCost = 1 };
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
