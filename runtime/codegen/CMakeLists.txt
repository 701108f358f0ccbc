# codegen: what generated headers include, and nothing else (Eigen and SLEEF),
# plus the robot-independent code they call that is compiled once here instead
# of in every including file: the general 6R arm's eigenproblems, the Newton
# polish of IK candidates (chain_polish.hpp, one kernel per level), the dense
# decompositions every component uses (linalg.hpp), and the joint
# sines and cosines of a baseline build at the width the CPU has (SLEEF for
# AVX2 and AVX-512, one file each compiled for its level, chosen at run time).
kinegen_isa_sources(kinegen_sincos_sources AVX2 src/sincos_avx2.cpp src/chain_polish_avx2.cpp
                    AVX512 src/sincos_avx512.cpp src/chain_polish_avx512.cpp)
kinegen_component(codegen
  SOURCES src/chain_polish.cpp src/general_6r_ik.cpp src/general_6r_pencil.cpp src/isa.cpp src/linalg.cpp src/sincos.cpp ${kinegen_sincos_sources}
  PUBLIC Eigen3::Eigen PkgConfig::SLEEF FIND Eigen3 SLEEF)
if(kinegen_sincos_sources)
  target_compile_definitions(kinegen_codegen PRIVATE KINEGEN_SINCOS_DISPATCH=1)
endif()
# Eigen objects aligned to 16 bytes at most and heap blocks from plain malloc,
# in every file that links kinegen, whatever its -march or sanitizer: the ABI of
# kinegen's libraries and of the Debian libraries they link
# (kinegen/core/eigen_abi.hpp says why). Not CPU flags: they keep code built for
# different CPUs compatible.
target_compile_definitions(kinegen_codegen PUBLIC EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
