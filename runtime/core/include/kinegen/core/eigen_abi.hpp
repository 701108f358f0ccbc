// One Eigen ABI for kinegen's libraries, the code that links them and the
// Debian libraries they link (orocos-KDL, Ceres, OpenCV): Eigen objects aligned
// to at most 16 bytes, whatever vector instructions a file is compiled for.
//
// Eigen aligns fixed-size objects and heap blocks to the widest vector unit the
// compiler may use (16 bytes for SSE2, 32 for AVX, 64 for AVX-512) unless
// EIGEN_MAX_ALIGN_BYTES caps it. Code compiled for different caps that passes
// Eigen objects between it disagrees on their layout and on the alignment of
// their memory: an AVX-compiled aligned store into a block that 16-byte code
// allocated faults. kinegen::codegen's CMake target defines the cap for every
// file that links a kinegen target; this check stops a build that lost it.
#pragma once

#include <Eigen/Core>

static_assert(EIGEN_MAX_ALIGN_BYTES <= 16,
              "kinegen's libraries use Eigen's 16-byte alignment (the ABI of Debian's Eigen-based libraries): "
              "compile with -DEIGEN_MAX_ALIGN_BYTES=16 (linking any kinegen:: CMake target does it)");
