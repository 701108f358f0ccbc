// The polish kernel, 8 lanes (x86-64-v4: AVX-512). Nothing but polish_avx512 is
// global (tests/registry/isa_objects_test.sh).
#include "chain_polish_impl.hpp"
#include "chain_polish_levels.hpp"

namespace kinegen::polish {

void polish_avx512(const Chain& chain, const double (&target)[12], const Options& options, Candidates& candidates) {
  polish_all<8>(chain, target, options, candidates);
}

}  // namespace kinegen::polish
