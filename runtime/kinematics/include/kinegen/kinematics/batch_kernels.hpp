// Batch kernels: a generated robot's fk, Jacobian and error Jacobian over many
// configurations, W at a time in SIMD lanes (Batch<W>). batch_blocks<G, W>
// holds the code; a program instantiates it at its own compiler flags
// (GeneratedRobot<G>'s default), and kinegen's registry also compiles it once
// per ISA level (x86-64-v3, x86-64-v4) and hands GeneratedRobot the table for
// the level the CPU has (isa.hpp). The table passes plain pointers only, so no
// Eigen type crosses between code built for different levels.
#pragma once

#include <cstddef>
#include <cstring>
#include <utility>

#include "kinegen/codegen/batch.hpp"
#include "kinegen/codegen/pose.hpp"
#include "kinegen/codegen/isa.hpp"

namespace kinegen {

// Each function evaluates `blocks` blocks of `width` consecutive configurations
// (rows of dof doubles in q) and writes their results row-major and contiguous:
// 4 x 4 homogeneous matrices (fk), 6 x dof (jacobian), 6 x errors (error_jacobian).
struct BatchKernels {
  IsaLevel level;
  int width;
  void (*fk)(const double* q, std::size_t blocks, double* out);
  void (*jacobian)(const double* q, std::size_t blocks, double* out);
  void (*error_jacobian)(const double* q, std::size_t blocks, double* out);
};

template <class G, int W>
struct batch_blocks {
  using B = Batch<W>;
  static constexpr int n = G::kDof;
  static constexpr int e = G::kErrorParameters;

  static void fk(const double* q, std::size_t blocks, double* out) {
    for (std::size_t b = 0; b < blocks; ++b, q += W * n, out += 16 * W) {
      const auto pose = G::template fk<B>(gather(q));
      if constexpr (W == 8) {
        transposed<16>(
            [&](int k) {
              return k < 12 ? (k % 4 == 3 ? pose.translation[k / 4] : pose.rotation(k / 4, k % 4)) : B(k == 15 ? 1.0 : 0.0);
            },
            out);
      } else {
        for (int lane = 0; lane < W; ++lane) {
          double* T = out + 16 * lane;
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) T[4 * r + c] = pose.rotation(r, c)[lane];
            T[4 * r + 3] = pose.translation[r][lane];
          }
          T[12] = T[13] = T[14] = 0;
          T[15] = 1;
        }
      }
    }
  }
  static void jacobian(const double* q, std::size_t blocks, double* out) {
    for (std::size_t b = 0; b < blocks; ++b, q += W * n, out += 6 * n * W) scatter<6, n>(G::template jacobian<B>(gather(q)), out);
  }
  static void error_jacobian(const double* q, std::size_t blocks, double* out) {
    for (std::size_t b = 0; b < blocks; ++b, q += W * n, out += 6 * e * W) {
      scatter<6, e>(G::template error_jacobian_pose<B>(gather(q)), out);
    }
  }

 private:
  // W consecutive configurations as one joint vector of lanes, each lane
  // vector built in registers (writing lanes through memory would stall on
  // store forwarding).
  template <std::size_t... Lane>
  static B lanes_of(const double* q, int joint, std::index_sequence<Lane...>) {
    return B::from(typename B::Vector{q[static_cast<int>(Lane) * n + joint]...});
  }
  static typename G::template JointVector<B> gather(const double* q) {
    typename G::template JointVector<B> qb;
    for (int i = 0; i < n; ++i) qb[i] = lanes_of(q, i, std::make_index_sequence<W>());
    return qb;
  }
  // Entries 0 .. E-1 (E >= 8) of each of 8 lanes (AVX-512) to out + E * lane:
  // 8 entries at a time transposed in registers, leaving as one vector per lane.
  // Extracting single lanes cost as much as the Jacobian itself (batch / scalar
  // 2.85x -> 3.35x for the Puma 560). With 2 or 4 lanes, lane-by-lane stores are
  // the faster (the cross-lane shuffles cost more: AVX2 2.0x -> 1.7x).
  template <int E, class Entry>
  static void transposed(const Entry& entry, double* out) {
    constexpr int whole = E / W * W;
    for (int first = 0; first < whole; first += W) {
      B rows[W];
      for (int k = 0; k < W; ++k) rows[k] = entry(first + k);
      transpose(rows);
      for (int lane = 0; lane < W; ++lane) std::memcpy(out + E * lane + first, &rows[lane].v, sizeof(double) * W);
    }
    for (int k = whole; k < E; ++k) {
      const B value = entry(k);
      for (int lane = 0; lane < W; ++lane) out[E * lane + k] = value[lane];
    }
  }
  template <int R, int C, class M>
  static void scatter(const M& m, double* out) {
    if constexpr (W == 8 && R * C >= 8) {
      transposed<R * C>([&](int k) { return m(k / C, k % C); }, out);
    } else {
      for (int lane = 0; lane < W; ++lane) {
        double* o = out + R * C * lane;
        for (int r = 0; r < R; ++r)
          for (int c = 0; c < C; ++c) o[C * r + c] = m(r, c)[lane];
      }
    }
  }
};

}  // namespace kinegen
