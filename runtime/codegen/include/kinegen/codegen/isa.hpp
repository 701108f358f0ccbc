// The CPU's vector instruction levels, for the code compiled once per level
// and chosen at run time: the batch kernels (kinegen/kinematics/batch_kernels.hpp)
// and the joint sines and cosines of a baseline build (trig.hpp). The rest of
// kinegen is built for Debian's amd64 baseline (x86-64: SSE2) and runs on any
// x86-64 CPU; only those use wider units, and only where the CPU has them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace kinegen {

enum class IsaLevel {
  Baseline,  // x86-64 (SSE2): every x86-64 CPU; 2 configurations per batch call
  Avx2,      // x86-64-v3 (AVX2, FMA): 4 configurations per batch call
  Avx512,    // x86-64-v4 (AVX-512 F/BW/CD/DQ/VL): 8 configurations per batch call
};

// Configurations per batch call at a level (doubles in its vector registers),
// and the level of a width.
constexpr int batch_width(IsaLevel level) { return level == IsaLevel::Avx512 ? 8 : level == IsaLevel::Avx2 ? 4 : 2; }
constexpr IsaLevel isa_level_of_width(int width) {
  return width == 8 ? IsaLevel::Avx512 : width == 4 ? IsaLevel::Avx2 : IsaLevel::Baseline;
}

// "baseline", "avx2", "avx512" (Ceres' ToString/StringTo pair); from_string: nothing for another word.
const char* to_string(IsaLevel level);
std::optional<IsaLevel> isa_level_from_string(const std::string& word);

// The widest level this CPU (and its operating system) supports.
IsaLevel cpu_isa_level();

// The level the dispatched code uses: the CPU's, lowered by the environment
// variable KINEGEN_ISA (baseline, avx2 or avx512; a higher level than the CPU
// has is ignored, with the reason in isa_level_note()). Read once.
IsaLevel batch_isa_level();

// Why batch_isa_level() differs from cpu_isa_level(), or "".
const std::string& isa_level_note();

}  // namespace kinegen
