// The batch kernels for x86-64-v3 (AVX2, FMA): 4 configurations per call.
#define KINEGEN_BATCH_LEVEL IsaLevel::Avx2
#define KINEGEN_BATCH_FUNCTION batch_kernels_avx2
#include "batch_level.inc"
