// The batch kernels for x86-64-v4 (AVX-512): 8 configurations per call.
#define KINEGEN_BATCH_LEVEL IsaLevel::Avx512
#define KINEGEN_BATCH_FUNCTION batch_kernels_avx512
#include "batch_level.inc"
