// The polish kernel at each instruction level (chain_polish_avx2.cpp,
// chain_polish_avx512.cpp, each compiled for its level) for chain_polish.cpp's
// run-time choice.
#pragma once

#include "kinegen/codegen/chain_polish.hpp"

namespace kinegen::polish {

void polish_avx2(const Chain& chain, const double (&target)[12], const Options& options, Candidates& candidates);
void polish_avx512(const Chain& chain, const double (&target)[12], const Options& options, Candidates& candidates);

}  // namespace kinegen::polish
