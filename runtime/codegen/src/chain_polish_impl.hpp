// The polish kernel (kinegen/codegen/chain_polish.hpp) for W lanes, included
// by one file per instruction level. Everything here has internal linkage: a
// copy compiled for AVX-512 must never be what baseline code calls
// (tests/registry/isa_objects_test.sh). Only GCC/Clang vector extensions and
// builtins: no inline library function is instantiated.
#pragma once

#include "kinegen/codegen/chain_polish.hpp"

#include <string.h>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#include <sleef.h>
#define KINEGEN_POLISH_SLEEF 1
#else
#define KINEGEN_POLISH_SLEEF 0
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

namespace kinegen::polish {
namespace {

template <int W>
struct Lane;
template <>
struct Lane<2> {
  typedef double V __attribute__((vector_size(16)));
  typedef long long M __attribute__((vector_size(16)));
};
template <>
struct Lane<4> {
  typedef double V __attribute__((vector_size(32)));
  typedef long long M __attribute__((vector_size(32)));
};
template <>
struct Lane<8> {
  typedef double V __attribute__((vector_size(64)));
  typedef long long M __attribute__((vector_size(64)));
};

template <int W>
inline typename Lane<W>::V vsqrt(typename Lane<W>::V a) {
#if defined(__AVX512F__)
  if constexpr (W == 8) return _mm512_sqrt_pd(a);
#endif
#if defined(__AVX__)
  if constexpr (W == 4) return _mm256_sqrt_pd(a);
#endif
#if defined(__SSE2__)
  if constexpr (W == 2) return _mm_sqrt_pd(a);
#endif
  typename Lane<W>::V r;
  for (int l = 0; l < W; ++l) r[l] = __builtin_sqrt(a[l]);
  return r;
}

// atan2 of every lane, 1 ulp (SLEEF at the file's width).
template <int W>
inline typename Lane<W>::V vatan2(typename Lane<W>::V y, typename Lane<W>::V x) {
#if KINEGEN_POLISH_SLEEF && defined(__AVX512F__)
  if constexpr (W == 8) return Sleef_atan2d8_u10avx512f(y, x);
#endif
#if KINEGEN_POLISH_SLEEF && defined(__AVX2__) && defined(__FMA__)
  if constexpr (W == 4) return Sleef_atan2d4_u10avx2(y, x);
#endif
#if KINEGEN_POLISH_SLEEF
  if constexpr (W == 2) return Sleef_atan2d2_u10sse2(y, x);
#endif
  typename Lane<W>::V r;
  for (int l = 0; l < W; ++l) r[l] = __builtin_atan2(y[l], x[l]);
  return r;
}

template <class V>
inline V vabs(V a) {
  return a < 0 ? -a : a;
}

// Sine and cosine of small angles u (|u| <= 1.0): Taylor terms on u / 2^k,
// then k doublings; k from the largest |u| of the block.
template <class V>
inline void sincos_small(V u, int halvings, V& s, V& c) {
  const double scale = 1.0 / static_cast<double>(1 << halvings);
  const V a = u * scale, a2 = a * a;
  s = a * (1 - a2 / 6 * (1 - a2 / 20 * (1 - a2 / 42 * (1 - a2 / 72))));
  c = 1 - a2 / 2 * (1 - a2 / 12 * (1 - a2 / 30 * (1 - a2 / 56)));
  for (int k = 0; k < halvings; ++k) {
    const V s2 = 2 * s * c;
    c = c * c - s * s;
    s = s2;
  }
}

template <int W>
struct Block {
  using V = typename Lane<W>::V;
  using M = typename Lane<W>::M;
  const Chain& chain;
  const double (&T)[12];
  V c[kJoints], s[kJoints], total[kJoints];
  // The pose and, per joint, its axis z and a point p on it (world frame).
  V R[9], t[3], z[kJoints][3], p[kJoints][3];
  V ep[3], w[3], trace;

  void evaluate() {
    const double* C0 = chain.C[0];
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) R[3 * i + k] = V{} + C0[4 * i + k];
      t[i] = V{} + C0[4 * i + 3];
    }
    for (int j = 0; j < kJoints; ++j) {
      for (int i = 0; i < 3; ++i) z[j][i] = R[3 * i + 2], p[j][i] = t[i];
      if (chain.prismatic >> j & 1u) {
        for (int i = 0; i < 3; ++i) t[i] += R[3 * i + 2] * s[j];
      } else {
        for (int i = 0; i < 3; ++i) {
          const V a = R[3 * i], b = R[3 * i + 1];
          R[3 * i] = a * c[j] + b * s[j];
          R[3 * i + 1] = b * c[j] - a * s[j];
        }
      }
      const double* Cn = chain.C[j + 1];
      V next[9];
      for (int i = 0; i < 3; ++i) {
        t[i] += R[3 * i] * Cn[3] + R[3 * i + 1] * Cn[7] + R[3 * i + 2] * Cn[11];
        for (int k = 0; k < 3; ++k) next[3 * i + k] = R[3 * i] * Cn[k] + R[3 * i + 1] * Cn[4 + k] + R[3 * i + 2] * Cn[8 + k];
      }
      for (int k = 0; k < 9; ++k) R[k] = next[k];
    }
    // e = (t_target - t, w) with w the axis of R_target R^T times its sine.
    auto m = [&](int a, int b) { return T[4 * a] * R[3 * b] + T[4 * a + 1] * R[3 * b + 1] + T[4 * a + 2] * R[3 * b + 2]; };
    for (int i = 0; i < 3; ++i) ep[i] = T[4 * i + 3] - t[i];
    w[0] = 0.5 * (m(2, 1) - m(1, 2));
    w[1] = 0.5 * (m(0, 2) - m(2, 0));
    w[2] = 0.5 * (m(1, 0) - m(0, 1));
    trace = m(0, 0) + m(1, 1) + m(2, 2);
  }

  // J x = e by elimination with partial pivoting in every lane (rows swapped
  // where a lower row's entry is larger); position rows in reaches. `singular`
  // marks lanes with a vanishing pivot.
  void solve(V (&x)[kJoints], M& singular) const {
    const double inverse_reach = 1 / chain.reach;
    V A[6][7];
    for (int j = 0; j < kJoints; ++j) {
      if (chain.prismatic >> j & 1u) {
        for (int i = 0; i < 3; ++i) A[i][j] = z[j][i] * inverse_reach, A[3 + i][j] = V{};
      } else {
        const V d[3] = {t[0] - p[j][0], t[1] - p[j][1], t[2] - p[j][2]};
        A[0][j] = (z[j][1] * d[2] - z[j][2] * d[1]) * inverse_reach;
        A[1][j] = (z[j][2] * d[0] - z[j][0] * d[2]) * inverse_reach;
        A[2][j] = (z[j][0] * d[1] - z[j][1] * d[0]) * inverse_reach;
        for (int i = 0; i < 3; ++i) A[3 + i][j] = z[j][i];
      }
    }
    for (int i = 0; i < 3; ++i) A[i][6] = ep[i] * inverse_reach, A[3 + i][6] = w[i];
    singular = M{};
    for (int k = 0; k < 6; ++k) {
      for (int r = k + 1; r < 6; ++r) {
        const M larger = vabs(A[r][k]) > vabs(A[k][k]);
        for (int col = k; col < 7; ++col) {
          const V top = A[k][col], low = A[r][col];
          A[k][col] = larger ? low : top;
          A[r][col] = larger ? top : low;
        }
      }
      const M tiny = vabs(A[k][k]) < 1e-13;
      singular |= tiny;
      const V inverse = 1 / (tiny ? V{} + 1 : A[k][k]);
      for (int r = k + 1; r < 6; ++r) {
        const V f = A[r][k] * inverse;
        for (int col = k + 1; col < 7; ++col) A[r][col] -= f * A[k][col];
      }
      A[k][6] *= inverse;
      for (int col = k + 1; col < 6; ++col) A[k][col] *= inverse;
    }
    for (int k = 5; k >= 0; --k) {
      V v = A[k][6];
      for (int col = k + 1; col < 6; ++col) v -= A[k][col] * x[col];
      x[k] = v;
    }
  }

  // Adds x to the motions of the lanes marked by `take` (others get 0).
  void step(V (&x)[kJoints], M take) {
    double largest = 0;
    for (int j = 0; j < kJoints; ++j) {
      x[j] = take ? x[j] : V{};
      if (chain.prismatic >> j & 1u) continue;
      const V a = vabs(x[j]);
      for (int l = 0; l < W; ++l) largest = a[l] > largest ? a[l] : largest;
    }
    int halvings = 0;
    while (halvings < 8 && largest > (1.0 / 32) * static_cast<double>(1 << halvings)) ++halvings;
    for (int j = 0; j < kJoints; ++j) {
      total[j] += x[j];
      if (chain.prismatic >> j & 1u) {
        s[j] += x[j];
        continue;
      }
      V sd, cd;
      sincos_small(x[j], halvings, sd, cd);
      const V c0 = c[j];
      c[j] = c0 * cd - s[j] * sd;
      s[j] = s[j] * cd + c0 * sd;
    }
  }
};

// Whole vectors of an array row at `first` (within kMaxCandidates: the
// caller's count rounded up to the width).
template <class V>
inline V load(const double* row) {
  V v;
  memcpy(&v, row, sizeof(V));
  return v;
}
template <class V>
inline void store(double* row, const V& v) {
  memcpy(row, &v, sizeof(V));
}

// The angle in [-pi, pi]: minus the nearest whole number of turns (0 for an
// angle already inside, so it is unchanged; rounded by adding and removing 1.5 x 2^52).
template <class V>
inline V wrap(V a) {
  const V turns = (a * (0.5 / M_PI) + 6755399441055744.0) - 6755399441055744.0;
  return a - turns * (2 * M_PI);
}

// The lanes' starting joint motions (sine-cosine pairs, normalized; a
// prismatic joint's travel) in `b`, their angles in `angle`.
template <int W>
void start_lanes(const Chain& chain, const Candidates& out, int first, int lanes, Block<W>& b,
                 typename Lane<W>::V (&angle)[kJoints]) {
  using V = typename Lane<W>::V;
  using M = typename Lane<W>::M;
  V index;
  for (int l = 0; l < W; ++l) index[l] = l;
  const M used = index < lanes;
  for (int j = 0; j < kJoints; ++j) {
    V y = load<V>(out.y[j] + first), x = load<V>(out.x[j] + first);
    y = used ? y : V{} + y[0];
    x = used ? x : V{} + x[0];
    b.total[j] = V{};
    if (chain.prismatic >> j & 1u) {
      b.s[j] = angle[j] = y, b.c[j] = V{} + 1;
    } else {
      const V r = vsqrt<W>(x * x + y * y);
      const M zero = r == 0;
      b.c[j] = zero ? V{} + 1 : x / r;
      b.s[j] = zero ? V{} : y / r;
      angle[j] = vatan2<W>(y, x);
    }
  }
}

// Candidates first .. first + W - 1; lanes beyond the count repeat the first.
template <int W>
void polish_lanes(const Chain& chain, const double (&T)[12], const Options& options, Candidates& out, int first) {
  using V = typename Lane<W>::V;
  using M = typename Lane<W>::M;
  Block<W> b{chain, T, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  const int lanes = out.count - first < W ? out.count - first : W;
  V angle[kJoints];
  start_lanes<W>(chain, out, first, lanes, b, angle);
  const double tolerance = options.tolerance, reach = chain.reach;
  bool finished[W];
  double before[W];
  for (int l = 0; l < W; ++l) {
    finished[l] = l >= lanes;
    before[l] = 0;
    if (l < lanes) out.steps[first + l] = -1, out.first_step[first + l] = 0, out.contraction[first + l] = 0;
  }
  for (int it = 0;; ++it) {
    b.evaluate();
    const V position = vsqrt<W>(b.ep[0] * b.ep[0] + b.ep[1] * b.ep[1] + b.ep[2] * b.ep[2]);
    const V rotation = vsqrt<W>(b.w[0] * b.w[0] + b.w[1] * b.w[1] + b.w[2] * b.w[2]);
    M take{};
    bool any = false;
    for (int l = 0; l < W; ++l) {
      if (finished[l]) continue;
      const int k = first + l;
      out.position[k] = position[l];
      out.rotation[k] = b.trace[l] > 1 ? rotation[l] : (rotation[l] > 1 ? rotation[l] : 1.0);
      const double error = position[l] / reach > out.rotation[k] ? position[l] / reach : out.rotation[k];
      if (it == 1 && before[l] > 0) out.contraction[k] = error / (before[l] * before[l]);
      before[l] = error;
      if (position[l] <= tolerance * reach && out.rotation[k] <= tolerance) {
        finished[l] = true;
        out.steps[k] = it;
      } else if (it < options.max_steps) {
        take[l] = -1;
        any = true;
      } else {
        finished[l] = true;
      }
    }
    if (!any) break;
    V x[kJoints];
    M singular;
    b.solve(x, singular);
    // A singular Jacobian, or a step of more than a radian (a reach): no Newton step.
    V largest{};
    for (int j = 0; j < kJoints; ++j) {
      const V a = vabs(x[j]) * ((chain.prismatic >> j & 1u) ? 1 / reach : 1.0);
      largest = a > largest ? a : largest;
    }
    const M refused = singular | (largest > 1.0) | (largest != largest);
    for (int l = 0; l < W; ++l) {
      if (!take[l]) continue;
      if (refused[l]) {
        take[l] = 0;
        finished[l] = true;
      } else if (it == 0) {
        out.first_step[first + l] = largest[l];
      }
    }
    b.step(x, take);
  }
  for (int j = 0; j < kJoints; ++j) {
    store(out.step[j] + first, b.total[j]);
    const V q = angle[j] + b.total[j] - chain.offset[j];
    store(out.q[j] + first, (chain.prismatic >> j & 1u) ? q : wrap(q));
  }
}

template <int W>
void polish_all(const Chain& chain, const double (&target)[12], const Options& options, Candidates& candidates) {
  for (int first = 0; first < candidates.count; first += W) polish_lanes<W>(chain, target, options, candidates, first);
}

}  // namespace
}  // namespace kinegen::polish
