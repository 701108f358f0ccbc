// One Eigen ABI for kinegen's libraries, the code that links them and the
// Debian libraries they link (orocos-KDL, Ceres, OpenCV): Eigen objects aligned
// to at most 16 bytes, whatever vector instructions a file is compiled for.
//
// Eigen aligns fixed-size objects and heap blocks to the widest vector unit the
// compiler may use (16 bytes for SSE2, 32 for AVX, 64 for AVX-512) unless
// EIGEN_MAX_ALIGN_BYTES caps it. Code compiled for different caps that passes
// Eigen objects between it disagrees on their layout and on the alignment of
// their memory: an AVX-compiled aligned store into a block that 16-byte code
// allocated faults.
//
// The cap alone does not fix the heap: for AVX code (or under AddressSanitizer)
// Eigen still over-allocates each block and stores the offset to free it by
// (handmade_aligned_malloc), where baseline code takes plain malloc, whose
// blocks glibc aligns to 16 bytes. A block allocated on one side and freed on
// the other (Eigen's templates are weak symbols: libkdl's copy of a constructor
// may serve our destructor) corrupts the heap. EIGEN_MALLOC_ALREADY_ALIGNED=1
// makes every side use malloc, which is right: with the cap, no code assumes
// more than 16-byte alignment of a heap block.
//
// kinegen::codegen's CMake target defines both for every file that links a
// kinegen target; this check stops a build that lost them.
#pragma once

#include <Eigen/Core>

static_assert(EIGEN_MAX_ALIGN_BYTES <= 16,
              "kinegen's libraries use Eigen's 16-byte alignment (the ABI of Debian's Eigen-based libraries): "
              "compile with -DEIGEN_MAX_ALIGN_BYTES=16 (linking any kinegen:: CMake target does it)");
static_assert(EIGEN_MALLOC_ALREADY_ALIGNED == 1,
              "kinegen's libraries take Eigen's heap blocks from plain malloc (as Debian's Eigen-based libraries do): "
              "compile with -DEIGEN_MALLOC_ALREADY_ALIGNED=1 (linking any kinegen:: CMake target does it)");
