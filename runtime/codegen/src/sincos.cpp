// The joint sines and cosines, and the analytic IK's atan2, of code built for
// the baseline (trig.hpp): the widest SLEEF this CPU has, chosen once (isa.hpp,
// KINEGEN_ISA included).
#include <cmath>

#include "kinegen/codegen/isa.hpp"
#include "kinegen/codegen/trig.hpp"
#include "sincos_levels.hpp"

// Only x86-64 builds for the baseline call these (trig.hpp), and only they have the levels.
#if KINEGEN_SINCOS_DISPATCH
namespace kinegen::detail {

namespace {

// One function per level, each for up to `width` values at a time.
template <class Fn>
struct Choice {
  Fn lanes;
  int width;
};

template <class Fn>
Choice<Fn> choose(Fn avx512, Fn avx2, Fn baseline, int baseline_width) {
  if (batch_isa_level() == IsaLevel::Avx512) return {avx512, kSincosAvx512Lanes};
  if (batch_isa_level() == IsaLevel::Avx2) return {avx2, kSincosAvx2Lanes};
  return {baseline, baseline_width};
}

void atan2_baseline(const double* y, const double* x, int count, double* out) {
  for (int i = 0; i < count; ++i) out[i] = std::atan2(y[i], x[i]);
}

}  // namespace

void sincos_dispatched(const double* q, const double* offset, int count, double* s, double* c) {
  static const auto choice = choose(&sincos_avx512, &sincos_avx2, &sincos_lanes, kLanes);
  for (int i = 0; i < count; i += choice.width) {
    choice.lanes(q + i, offset + i, count - i < choice.width ? count - i : choice.width, s + i, c + i);
  }
}

void atan2_dispatched(const double* y, const double* x, int count, double* out) {
  static const auto choice = choose(&atan2_avx512, &atan2_avx2, &atan2_baseline, kSincosAvx512Lanes);
  for (int i = 0; i < count; i += choice.width) {
    choice.lanes(y + i, x + i, count - i < choice.width ? count - i : choice.width, out + i);
  }
}

}  // namespace kinegen::detail
#endif
