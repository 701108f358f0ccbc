// Joint trigonometry for generated code: the sines and cosines of all joint
// angles at once. For double the joint vector is loaded into one SIMD register
// and evaluated by SLEEF (1-ulp accuracy); for kinegen::Batch each lane-vector
// goes through SLEEF (3.5 ulp); any other scalar (e.g. ceres::Jet) uses its own sin/cos.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "kinegen/codegen/batch.hpp"

// SLEEF is optional: without it (not installed, or KINEGEN_NO_SLEEF defined, as
// the installed CMake package does when it finds no libsleef) the joint
// trigonometry falls back to std::sin / std::cos, exact to the last bit of libm.
#if (defined(__x86_64__) || defined(__i386__)) && !defined(KINEGEN_NO_SLEEF) && __has_include(<sleef.h>)
#include <immintrin.h>
#include <sleef.h>
#define KINEGEN_HAVE_SLEEF 1
#else
#define KINEGEN_HAVE_SLEEF 0
#endif

namespace kinegen {

// s[i] = sin(q[i] + offset[i]), c[i] = cos(q[i] + offset[i]) for every joint i.
// Generated code reads only the revolute joints' entries. Taking q itself (not
// a copy) matters: a vector load of freshly stored scalars stalls on store
// forwarding, which costs more than the trigonometry.
template <int N, class Scalar>
inline void sincos_joints(const Eigen::Matrix<Scalar, N, 1>& q, const std::array<double, static_cast<std::size_t>(N)>& offset,
                          Scalar (&s)[N], Scalar (&c)[N]) {
  using std::cos;
  using std::sin;
  for (int i = 0; i < N; ++i) {
    const Scalar angle = q[i] + offset[i];
    s[i] = sin(angle);
    c[i] = cos(angle);
  }
}

#if KINEGEN_HAVE_SLEEF
namespace detail {
#if defined(__AVX512F__)
inline constexpr int kLanes = 8;
inline void sincos_lanes(const double* q, const double* offset, int count, double* s, double* c) {
  const __mmask8 mask = static_cast<__mmask8>((1u << count) - 1u);
  const __m512d angle = _mm512_add_pd(_mm512_maskz_loadu_pd(mask, q), _mm512_maskz_loadu_pd(mask, offset));
  const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(angle);
  // Lane extraction rather than a masked store: later scalar loads of a
  // masked store do not forward and would stall.
  for (int i = 0; i < count; ++i) s[i] = r.x[i], c[i] = r.y[i];
}
#elif defined(__AVX2__) && defined(__FMA__)
inline constexpr int kLanes = 4;
inline void sincos_lanes(const double* q, const double* offset, int count, double* s, double* c) {
  static constexpr long long kOn = -1;
  const __m256i mask = _mm256_set_epi64x(count > 3 ? kOn : 0, count > 2 ? kOn : 0, count > 1 ? kOn : 0, kOn);
  const __m256d angle = _mm256_add_pd(_mm256_maskload_pd(q, mask), _mm256_maskload_pd(offset, mask));
  const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(angle);
  _mm256_maskstore_pd(s, mask, r.x);
  _mm256_maskstore_pd(c, mask, r.y);
}
#else
inline constexpr int kLanes = 2;
inline void sincos_lanes(const double* q, const double* offset, int count, double* s, double* c) {
  const __m128d angle = count > 1 ? _mm_add_pd(_mm_loadu_pd(q), _mm_loadu_pd(offset)) : _mm_set_pd(0, q[0] + offset[0]);
  const Sleef___m128d_2 r = Sleef_sincosd2_u10sse2(angle);
  alignas(16) double out_s[2], out_c[2];
  _mm_store_pd(out_s, r.x);
  _mm_store_pd(out_c, r.y);
  for (int i = 0; i < count; ++i) s[i] = out_s[i], c[i] = out_c[i];
}
#endif

// A batch's lane vector at once, in registers, by SLEEF's 3.5-ulp sincos (u35):
// the batch path's cost is its trigonometry (six calls per block of W
// configurations where the single path makes one or two), and u35 takes about
// half the time of u10 (measured: docs/benchmarks.md). The single-configuration
// path keeps 1 ulp. Other widths go through the lanes above.
template <int W>
inline void sincos_vector(const Batch<W>& angle, Batch<W>& s, Batch<W>& c) {
  using V = typename Batch<W>::Vector;
#if defined(__AVX512F__)
  if constexpr (W == 8) {  // only an AVX-512 build has (and declares) the 8-lane SLEEF type
    const Sleef___m512d_2 r = Sleef_sincosd8_u35avx512f(reinterpret_cast<const __m512d&>(angle.v));
    s.v = reinterpret_cast<const V&>(r.x), c.v = reinterpret_cast<const V&>(r.y);
    return;
  }
#endif
#if defined(__AVX2__) && defined(__FMA__)
  if constexpr (W == 4) {
    const Sleef___m256d_2 r = Sleef_sincosd4_u35avx2(reinterpret_cast<const __m256d&>(angle.v));
    s.v = reinterpret_cast<const V&>(r.x), c.v = reinterpret_cast<const V&>(r.y);
    return;
  }
#endif
  if constexpr (W == 2) {
    const Sleef___m128d_2 r = Sleef_sincosd2_u35sse2(reinterpret_cast<const __m128d&>(angle.v));
    s.v = reinterpret_cast<const V&>(r.x), c.v = reinterpret_cast<const V&>(r.y);
    return;
  }
  alignas(64) double in[W], zero[W] = {}, out_s[W], out_c[W];
  for (int i = 0; i < W; ++i) in[i] = angle.v[i];
  for (int i = 0; i < W; i += kLanes) sincos_lanes(in + i, zero, std::min(kLanes, W - i), out_s + i, out_c + i);
  for (int i = 0; i < W; ++i) s.lane(i) = out_s[i], c.lane(i) = out_c[i];
}
}  // namespace detail

#if defined(__x86_64__) && defined(__GNUC__)
// SLEEF at the width this CPU has (8 lanes with AVX-512, 4 with AVX2, else 2),
// chosen at run time in libkinegen_codegen (src/sincos.cpp), whatever this
// file's own level: what baseline files call.
namespace detail {
void sincos_dispatched(const double* q, const double* offset, int count, double* s, double* c);
void atan2_dispatched(const double* y, const double* x, int count, double* out);
}  // namespace detail
#endif

#if defined(__AVX2__) || !(defined(__x86_64__) && defined(__GNUC__))
// A file compiled for AVX2 or wider: SLEEF inline at that width.
template <int N>
inline void sincos_joints(const Eigen::Matrix<double, N, 1>& q, const std::array<double, static_cast<std::size_t>(N)>& offset,
                          double (&s)[N], double (&c)[N]) {
  for (int i = 0; i < N; i += detail::kLanes) {
    detail::sincos_lanes(q.data() + i, offset.data() + i, std::min(detail::kLanes, N - i), s + i, c + i);
  }
}
#else
// A file compiled for the baseline (SSE2): the dispatched SLEEF call, one call
// instead of N/2 SSE2 ones.
template <int N>
inline void sincos_joints(const Eigen::Matrix<double, N, 1>& q, const std::array<double, static_cast<std::size_t>(N)>& offset,
                          double (&s)[N], double (&c)[N]) {
  detail::sincos_dispatched(q.data(), offset.data(), N, s, c);
}
#endif

template <int N, int W>
inline void sincos_joints(const Eigen::Matrix<Batch<W>, N, 1>& q, const std::array<double, static_cast<std::size_t>(N)>& offset,
                          Batch<W> (&s)[N], Batch<W> (&c)[N]) {
  for (int i = 0; i < N; ++i) detail::sincos_vector(q[i] + offset[i], s[i], c[i]);
}
#endif

// out[i] = atan2(y[i], x[i]) for i < count: SLEEF lanes (1 ulp) where
// available, std::atan2 otherwise. Analytic IK turns all its sine-cosine
// pairs into angles with one call.
inline void atan2_all(const double* y, const double* x, int count, double* out) {
#if KINEGEN_HAVE_SLEEF && defined(__AVX512F__)
  for (int i = 0; i < count; i += 8) {
    const __mmask8 mask = static_cast<__mmask8>(count - i >= 8 ? 0xFF : (1u << (count - i)) - 1u);
    const __m512d r = Sleef_atan2d8_u10avx512f(_mm512_maskz_loadu_pd(mask, y + i), _mm512_maskz_loadu_pd(mask, x + i));
    _mm512_mask_storeu_pd(out + i, mask, r);
  }
#elif KINEGEN_HAVE_SLEEF && defined(__AVX2__) && defined(__FMA__)
  int i = 0;
  for (; i + 4 <= count; i += 4) {
    _mm256_storeu_pd(out + i, Sleef_atan2d4_u10avx2(_mm256_loadu_pd(y + i), _mm256_loadu_pd(x + i)));
  }
  for (; i < count; ++i) out[i] = std::atan2(y[i], x[i]);
#elif KINEGEN_HAVE_SLEEF && defined(__x86_64__) && defined(__GNUC__)
  detail::atan2_dispatched(y, x, count, out);  // a baseline file: the CPU's width, chosen at run time
#else
  for (int i = 0; i < count; ++i) out[i] = std::atan2(y[i], x[i]);
#endif
}

}  // namespace kinegen
