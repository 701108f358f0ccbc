// The body of batch_avx2.cpp and batch_avx512.cpp: every compiled-in robot's
// batch kernels at this file's compiler flags, as a table of plain function
// pointers. KINEGEN_BATCH_LEVEL names the level and KINEGEN_BATCH_FUNCTION
// the table's function.
//
// Code built for a wider ISA must not leak into the rest of the program: an
// inline function or template instantiated here is a weak (COMDAT) symbol,
// and the linker could keep this file's AVX copy for every caller, which then
// faults on an older CPU. So each kernel is a flattened function with internal
// linkage (everything it calls is inlined into it), and the test
// BatchKernels.IsaFilesDefineNoSharedSymbols checks that these objects define
// no weak symbol at all.
#include <kinegen/compiled_robots_main.hpp>

#include "batch_tables.hpp"

namespace kinegen::registry_detail {
namespace {

constexpr int kWidth = kNativeBatchWidth;
static_assert(kWidth == batch_width(KINEGEN_BATCH_LEVEL), "this file's flags do not give its level");

template <class G>
[[gnu::flatten]] void fk(const double* q, std::size_t blocks, double* out) {
  batch_blocks<G, kWidth>::fk(q, blocks, out);
}
template <class G>
[[gnu::flatten]] void jacobian(const double* q, std::size_t blocks, double* out) {
  batch_blocks<G, kWidth>::jacobian(q, blocks, out);
}
template <class G>
[[gnu::flatten]] void error_jacobian(const double* q, std::size_t blocks, double* out) {
  batch_blocks<G, kWidth>::error_jacobian(q, blocks, out);
}

struct Entry {
  std::string_view name;
  BatchKernels kernels;
};

#define KINEGEN_BATCH_ENTRY(G) Entry{G::kName, {KINEGEN_BATCH_LEVEL, kWidth, &fk<G>, &jacobian<G>, &error_jacobian<G>}},
const Entry kEntries[] = {KINEGEN_FOR_EACH_ROBOT_main(KINEGEN_BATCH_ENTRY)};
#undef KINEGEN_BATCH_ENTRY

}  // namespace

[[gnu::flatten]] const BatchKernels* KINEGEN_BATCH_FUNCTION(std::string_view name) {
  for (const Entry& e : kEntries) {
    if (e.name == name) return &e.kernels;
  }
  return nullptr;
}

}  // namespace kinegen::registry_detail
