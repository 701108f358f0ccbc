// Joint sines and cosines, and atan2, 8 lanes of SLEEF (x86-64-v4: AVX-512). Intrinsics
// only: nothing here is an inline function the linker could share with
// baseline code (tests/registry/isa_objects_test.sh checks it).
#include <immintrin.h>
#include <sleef.h>

#include "sincos_levels.hpp"

namespace kinegen::detail {

void sincos_avx512(const double* q, const double* offset, int count, double* s, double* c) {
  const __mmask8 mask = static_cast<__mmask8>((1u << count) - 1u);
  const __m512d angle = _mm512_add_pd(_mm512_maskz_loadu_pd(mask, q), _mm512_maskz_loadu_pd(mask, offset));
  const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(angle);
  _mm512_mask_storeu_pd(s, mask, r.x);
  _mm512_mask_storeu_pd(c, mask, r.y);
}

void atan2_avx512(const double* y, const double* x, int count, double* out) {
  const __mmask8 mask = static_cast<__mmask8>((1u << count) - 1u);
  const __m512d xs = _mm512_mask_loadu_pd(_mm512_set1_pd(1.0), mask, x);  // atan2(0, 1) in the unused lanes
  _mm512_mask_storeu_pd(out, mask, Sleef_atan2d8_u10avx512f(_mm512_maskz_loadu_pd(mask, y), xs));
}

}  // namespace kinegen::detail
