// Joint sines and cosines, and atan2, 4 lanes of SLEEF (x86-64-v3: AVX2, FMA). Intrinsics
// only: nothing here is an inline function the linker could share with
// baseline code (tests/registry/isa_objects_test.sh checks it).
#include <immintrin.h>
#include <sleef.h>

#include "sincos_levels.hpp"

namespace kinegen::detail {

void sincos_avx2(const double* q, const double* offset, int count, double* s, double* c) {
  constexpr long long kOn = -1;
  const __m256i mask = _mm256_set_epi64x(count > 3 ? kOn : 0, count > 2 ? kOn : 0, count > 1 ? kOn : 0, kOn);
  const __m256d angle = _mm256_add_pd(_mm256_maskload_pd(q, mask), _mm256_maskload_pd(offset, mask));
  const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(angle);
  _mm256_maskstore_pd(s, mask, r.x);
  _mm256_maskstore_pd(c, mask, r.y);
}

void atan2_avx2(const double* y, const double* x, int count, double* out) {
  constexpr long long kOn = -1;
  const __m256i mask = _mm256_set_epi64x(count > 3 ? kOn : 0, count > 2 ? kOn : 0, count > 1 ? kOn : 0, kOn);
  const __m256d one = _mm256_set1_pd(1.0);  // atan2(0, 1) in the unused lanes
  const __m256d xs = _mm256_blendv_pd(one, _mm256_maskload_pd(x, mask), _mm256_castsi256_pd(mask));
  _mm256_maskstore_pd(out, mask, Sleef_atan2d4_u10avx2(_mm256_maskload_pd(y, mask), xs));
}

}  // namespace kinegen::detail
