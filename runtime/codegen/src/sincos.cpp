// The joint sines and cosines, and the analytic IK's atan2, of code built for
// the baseline (trig.hpp): the widest SLEEF this CPU has, chosen once (isa.hpp,
// KINEGEN_ISA included).
#include <cmath>

#include "kinegen/codegen/isa.hpp"
#include "kinegen/codegen/trig.hpp"
#include "sincos_levels.hpp"

namespace kinegen::detail {

namespace {

using Lanes = void (*)(const double*, const double*, int, double*, double*);

struct Choice {
  Lanes lanes;
  int width;
};

Choice choose() {
#if KINEGEN_SINCOS_DISPATCH
  if (batch_isa_level() == IsaLevel::Avx512) return {&sincos_avx512, kSincosAvx512Lanes};
  if (batch_isa_level() == IsaLevel::Avx2) return {&sincos_avx2, kSincosAvx2Lanes};
#endif
  return {&sincos_lanes, kLanes};
}

}  // namespace

void sincos_dispatched(const double* q, const double* offset, int count, double* s, double* c) {
  static const Choice choice = choose();
  for (int i = 0; i < count; i += choice.width) {
    const int here = count - i < choice.width ? count - i : choice.width;
    choice.lanes(q + i, offset + i, here, s + i, c + i);
  }
}

namespace {

using Atan2 = void (*)(const double*, const double*, int, double*);

void atan2_baseline(const double* y, const double* x, int count, double* out) {
  for (int i = 0; i < count; ++i) out[i] = std::atan2(y[i], x[i]);
}

struct Atan2Choice {
  Atan2 lanes;
  int width;
};

Atan2Choice choose_atan2() {
#if KINEGEN_SINCOS_DISPATCH
  if (batch_isa_level() == IsaLevel::Avx512) return {&atan2_avx512, kSincosAvx512Lanes};
  if (batch_isa_level() == IsaLevel::Avx2) return {&atan2_avx2, kSincosAvx2Lanes};
#endif
  return {&atan2_baseline, 1};
}

}  // namespace

void atan2_dispatched(const double* y, const double* x, int count, double* out) {
  static const Atan2Choice choice = choose_atan2();
  if (choice.width == 1) return atan2_baseline(y, x, count, out);
  for (int i = 0; i < count; i += choice.width) {
    choice.lanes(y + i, x + i, count - i < choice.width ? count - i : choice.width, out + i);
  }
}

}  // namespace kinegen::detail
