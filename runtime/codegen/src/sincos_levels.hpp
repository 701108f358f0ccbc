// The joint sines and cosines, and atan2, at each instruction level (sincos_avx2.cpp,
// sincos_avx512.cpp, each compiled for its level), for src/sincos.cpp's
// run-time choice. Each handles count <= its width; plain pointers only.
#pragma once

namespace kinegen::detail {

inline constexpr int kSincosAvx2Lanes = 4;
inline constexpr int kSincosAvx512Lanes = 8;
void sincos_avx2(const double* q, const double* offset, int count, double* s, double* c);
void sincos_avx512(const double* q, const double* offset, int count, double* s, double* c);
void atan2_avx2(const double* y, const double* x, int count, double* out);
void atan2_avx512(const double* y, const double* x, int count, double* out);

}  // namespace kinegen::detail
