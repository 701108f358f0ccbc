// The compiled-in robots' batch kernels, one table per ISA level, each in a
// file of its own compiled for that level (batch_avx2.cpp: -march=x86-64-v3,
// batch_avx512.cpp: -march=x86-64-v4). Only these files hold code beyond
// baseline x86-64, and the registry calls them only on a CPU that has the level.
#pragma once

#include <string_view>

#include "kinegen/kinematics/batch_kernels.hpp"

namespace kinegen::registry_detail {

// The kernels of the compiled-in robot `name` at that level, or nullptr.
const BatchKernels* batch_kernels_avx2(std::string_view name);
const BatchKernels* batch_kernels_avx512(std::string_view name);

}  // namespace kinegen::registry_detail
