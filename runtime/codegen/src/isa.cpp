#include "kinegen/codegen/isa.hpp"

#include <cstdlib>

#include "kinegen/codegen/enum_words.hpp"

namespace kinegen {

namespace {

constexpr EnumWords<IsaLevel, 3> kIsaLevels = {
    {{IsaLevel::Baseline, "baseline"}, {IsaLevel::Avx2, "avx2"}, {IsaLevel::Avx512, "avx512"}}};

}  // namespace

const char* to_string(IsaLevel level) { return word_of(kIsaLevels, level); }
std::optional<IsaLevel> isa_level_from_string(const std::string& word) { return value_of(kIsaLevels, word); }

IsaLevel cpu_isa_level() {
#if defined(__x86_64__) && defined(__GNUC__)
  // libgcc's cpu model checks the CPUID bits and, for AVX and AVX-512, that the
  // operating system saves the wider registers (XGETBV).
  __builtin_cpu_init();
#if defined(__clang__)
  // Clang 14 knows no level names, only features: these are the ones the
  // x86-64-v3 and -v4 files use; every CPU with them has the rest of the level
  // (F16C, LZCNT, MOVBE), which clang cannot test.
  const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                  __builtin_cpu_supports("bmi2");
  const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                  __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
  const bool v3 = __builtin_cpu_supports("x86-64-v3");
  const bool v4 = __builtin_cpu_supports("x86-64-v4");
#endif
  if (v4) return IsaLevel::Avx512;
  if (v3) return IsaLevel::Avx2;
#endif
  return IsaLevel::Baseline;
}

namespace {

struct Chosen {
  IsaLevel level;
  std::string note;
};

Chosen choose() {
  const IsaLevel cpu = cpu_isa_level();
  const char* asked = std::getenv("KINEGEN_ISA");
  if (asked == nullptr || *asked == '\0') return {cpu, ""};
  const std::optional<IsaLevel> level = isa_level_from_string(asked);
  if (!level) {
    return {cpu, std::string("KINEGEN_ISA='") + asked + "' is not a level (expected baseline, avx2 or avx512): ignored"};
  }
  if (static_cast<int>(*level) > static_cast<int>(cpu)) {
    return {cpu, std::string("KINEGEN_ISA=") + asked + " asks for more than this CPU has (" + to_string(cpu) + "): ignored"};
  }
  return {*level, *level == cpu ? "" : std::string("lowered by KINEGEN_ISA=") + asked};
}

const Chosen& chosen() {
  static const Chosen c = choose();
  return c;
}

}  // namespace

IsaLevel batch_isa_level() { return chosen().level; }
const std::string& isa_level_note() { return chosen().note; }

}  // namespace kinegen
