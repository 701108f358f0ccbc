// The polish kernel at the widest level this CPU has (isa.hpp), chosen once;
// the baseline's 2 lanes are compiled here.
#include "kinegen/codegen/chain_polish.hpp"

#include "chain_polish_impl.hpp"
#include "kinegen/codegen/isa.hpp"

#if KINEGEN_SINCOS_DISPATCH
#include "chain_polish_levels.hpp"
#endif

namespace kinegen::polish {

namespace {

using Kernel = void (*)(const Chain&, const double (&)[12], const Options&, Candidates&);

Kernel choose() {
#if KINEGEN_SINCOS_DISPATCH
  if (batch_isa_level() == IsaLevel::Avx512) return &polish_avx512;
  if (batch_isa_level() == IsaLevel::Avx2) return &polish_avx2;
#endif
  return &polish_all<2>;
}

}  // namespace

void polish(const Chain& chain, const double (&target)[12], const Options& options, Candidates& candidates) {
  static const Kernel kernel = choose();
  kernel(chain, target, options, candidates);
}

}  // namespace kinegen::polish
