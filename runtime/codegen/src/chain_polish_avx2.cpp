// The polish kernel, 4 lanes (x86-64-v3: AVX2). Nothing but polish_avx2 is global
// (tests/registry/isa_objects_test.sh).
#include "chain_polish_impl.hpp"
#include "chain_polish_levels.hpp"

namespace kinegen::polish {

void polish_avx2(const Chain& chain, const double (&target)[12], const Options& options, Candidates& candidates) {
  polish_all<4>(chain, target, options, candidates);
}

}  // namespace kinegen::polish
