// Joint trigonometry for generated code: the sines and cosines of all joint
// angles at once. For double the angles are packed into one SIMD register and
// evaluated by SLEEF (1-ulp accuracy); for kinegen::Batch each lane-vector goes
// through SLEEF; any other scalar (e.g. ceres::Jet) uses its own sin/cos.
#pragma once

#include <cmath>
#include <cstddef>

#include "kinegen/batch.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#include <sleef.h>
#define KINEGEN_HAVE_SLEEF 1
#endif

namespace kinegen {
namespace detail {

#if KINEGEN_HAVE_SLEEF
// One SIMD call for up to kLanes angles (unused lanes padded with zeros).
#if defined(__AVX512F__)
inline constexpr std::size_t kLanes = 8;
inline void sincos_lanes(const double* angle, std::size_t count, double* s, double* c) {
  const __mmask8 mask = static_cast<__mmask8>((1u << count) - 1u);
  const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(_mm512_maskz_loadu_pd(mask, angle));
  _mm512_mask_storeu_pd(s, mask, r.x);
  _mm512_mask_storeu_pd(c, mask, r.y);
}
#elif defined(__AVX2__) && defined(__FMA__)
inline constexpr std::size_t kLanes = 4;
inline void sincos_lanes(const double* angle, std::size_t count, double* s, double* c) {
  alignas(32) double in[4] = {0, 0, 0, 0}, out_s[4], out_c[4];
  for (std::size_t i = 0; i < count; ++i) in[i] = angle[i];
  const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(_mm256_load_pd(in));
  _mm256_store_pd(out_s, r.x);
  _mm256_store_pd(out_c, r.y);
  for (std::size_t i = 0; i < count; ++i) s[i] = out_s[i], c[i] = out_c[i];
}
#else
inline constexpr std::size_t kLanes = 2;
inline void sincos_lanes(const double* angle, std::size_t count, double* s, double* c) {
  alignas(16) double in[2] = {0, 0}, out_s[2], out_c[2];
  for (std::size_t i = 0; i < count; ++i) in[i] = angle[i];
  const Sleef___m128d_2 r = Sleef_sincosd2_u10sse2(_mm_load_pd(in));
  _mm_store_pd(out_s, r.x);
  _mm_store_pd(out_c, r.y);
  for (std::size_t i = 0; i < count; ++i) s[i] = out_s[i], c[i] = out_c[i];
}
#endif

template <int W>
inline void sincos_vector(const Batch<W>& a, Batch<W>& s, Batch<W>& c) {
  if constexpr (W == 8 && kNativeBatchWidth == 8) {
    const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(reinterpret_cast<const __m512d&>(a.v));
    s.v = reinterpret_cast<const typename Batch<W>::Vector&>(r.x);
    c.v = reinterpret_cast<const typename Batch<W>::Vector&>(r.y);
  } else {
    alignas(64) double in[W], out_s[W], out_c[W];
    for (int i = 0; i < W; ++i) in[i] = a.v[i];
    for (int i = 0; i < W; i += static_cast<int>(kLanes)) {
      const std::size_t count = std::min<std::size_t>(kLanes, static_cast<std::size_t>(W - i));
      sincos_lanes(in + i, count, out_s + i, out_c + i);
    }
    for (int i = 0; i < W; ++i) s.lane(i) = out_s[i], c.lane(i) = out_c[i];
  }
}
#endif

}  // namespace detail

// s[i] = sin(angle[i]), c[i] = cos(angle[i]) for i < N.
template <std::size_t N, class Scalar>
inline void sincos_joints(const Scalar (&angle)[N], Scalar (&s)[N], Scalar (&c)[N]) {
  using std::cos;
  using std::sin;
  for (std::size_t i = 0; i < N; ++i) {
    s[i] = sin(angle[i]);
    c[i] = cos(angle[i]);
  }
}

#if KINEGEN_HAVE_SLEEF
template <std::size_t N>
inline void sincos_joints(const double (&angle)[N], double (&s)[N], double (&c)[N]) {
  for (std::size_t i = 0; i < N; i += detail::kLanes) {
    detail::sincos_lanes(angle + i, std::min(detail::kLanes, N - i), s + i, c + i);
  }
}

template <std::size_t N, int W>
inline void sincos_joints(const Batch<W> (&angle)[N], Batch<W> (&s)[N], Batch<W> (&c)[N]) {
  for (std::size_t i = 0; i < N; ++i) detail::sincos_vector(angle[i], s[i], c[i]);
}
#endif

}  // namespace kinegen
