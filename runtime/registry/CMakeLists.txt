# registry: the robots compiled into this build, chosen at run time by name or file.
# On x86-64 their batch kernels are also compiled for x86-64-v3 (AVX2) and
# x86-64-v4 (AVX-512), one file each, and chosen at run time (src/batch_tables.hpp);
# everything else is built for the baseline.
kinegen_isa_sources(kinegen_batch_sources AVX2 src/batch_avx2.cpp AVX512 src/batch_avx512.cpp)
kinegen_component(registry SOURCES src/registry.cpp src/compiled_robot.cpp ${kinegen_batch_sources} DEPENDS io
  PRIVATE kinegen_robots ${CMAKE_DL_LIBS})
# compiled_robot.cpp: where this build's CMake package is, and the version its cache is keyed by.
target_compile_definitions(kinegen_registry PRIVATE KINEGEN_VERSION="${PROJECT_VERSION}"
                           KINEGEN_BUILD_PACKAGE_DIR="${CMAKE_BINARY_DIR}/package"
                           KINEGEN_LIBRARY_ARCHITECTURE="${CMAKE_LIBRARY_ARCHITECTURE}")
if(kinegen_batch_sources)
  target_compile_definitions(kinegen_registry PRIVATE KINEGEN_BATCH_DISPATCH=1)
endif()
# The compiled-in robots' headers are needed only to build the registry; the
# target goes with it into the export set (with no include path outside the build).
install(TARGETS kinegen_robots EXPORT kinegen_registryTargets COMPONENT dev)
