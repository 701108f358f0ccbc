# One component = one folder runtime/<name>/ (or apps/<name>/) with
# include/kinegen/<name>/*.hpp and src/*.cpp, one CMake target kinegen_<name>
# (alias kinegen::<name>), and the components it may use named in DEPENDS.
#
#   kinegen_component(NAME [INTERFACE] [NO_INSTALL] [SOURCES ...] [DEPENDS comp ...]
#                     [PUBLIC lib ...] [PRIVATE lib ...] [FIND package ...])
#
# DEPENDS are other components (linked PUBLIC): the only ones whose headers
# this component may include. tests/architecture checks that the includes keep
# to this graph and that the graph has no cycle (docs/architecture.md).
# FIND names the external packages an installed kinegen::NAME needs found
# (kinegenConfig.cmake finds them for the components a project asks for).
# Every component but NO_INSTALL ones is installed: its headers under
# include/kinegen/NAME/ (and an entry header include/kinegen/TASK.hpp), its
# library, and an export file kinegen_NAMETargets.cmake. Headers under
# include/kinegen/NAME/internal/ (build tooling, the readers' helpers) are
# kinegen's own, for its components and programs: never installed, and no
# other header includes one (tests/architecture).

function(kinegen_component NAME)
  cmake_parse_arguments(ARG "INTERFACE;NO_INSTALL" "" "SOURCES;DEPENDS;PUBLIC;PRIVATE;FIND" ${ARGN})
  set(target kinegen_${NAME})
  set(deps "")
  foreach(d IN LISTS ARG_DEPENDS)
    list(APPEND deps kinegen_${d})
  endforeach()
  if(ARG_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${deps} ${ARG_PUBLIC})
  else()
    add_library(${target} ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${deps} ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    kinegen_precompile_headers(${target} ${ARG_SOURCES})
    kinegen_build_flags(${target} ${NAME})
  endif()
  add_library(kinegen::${NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${NAME})
  if(NOT ARG_NO_INSTALL)
    # Headers, static libraries and CMake files: the development package (libkinegen-dev).
    install(TARGETS ${target} EXPORT kinegen_${NAME}Targets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
            PATTERN internal EXCLUDE)
    install(EXPORT kinegen_${NAME}Targets NAMESPACE kinegen:: DESTINATION ${KINEGEN_INSTALL_CMAKEDIR} COMPONENT dev)
    # The same package for the build tree (build/package: `kinegen check FILE` uses it).
    export(EXPORT kinegen_${NAME}Targets NAMESPACE kinegen:: FILE ${CMAKE_BINARY_DIR}/package/kinegen_${NAME}Targets.cmake)
    set_property(GLOBAL APPEND PROPERTY KINEGEN_INSTALLED_COMPONENTS ${NAME})
  endif()
  set_property(GLOBAL APPEND PROPERTY KINEGEN_COMPONENTS ${NAME})
  set_property(GLOBAL PROPERTY KINEGEN_COMPONENT_DIR_${NAME} ${CMAKE_CURRENT_SOURCE_DIR})
  set_property(GLOBAL PROPERTY KINEGEN_COMPONENT_DEPENDS_${NAME} "${ARG_DEPENDS}")
  set_property(GLOBAL PROPERTY KINEGEN_COMPONENT_FIND_${NAME} "${ARG_FIND}")
endfunction()

# Writes a description of components as CMake variables: PREFIX_COMPONENTS
# (the list), and per component PREFIX_<c>_<FIELD> for each FIELD (DIR,
# DEPENDS, FIND). The architecture test reads the graph of all components
# (kinegen_components.cmake); kinegenConfig.cmake reads the installed ones'
# dependencies and packages (kinegenComponents.cmake).
function(kinegen_write_components FILE PREFIX LIST_PROPERTY)
  get_property(components GLOBAL PROPERTY ${LIST_PROPERTY})
  set(text "# Written by kinegen's build (cmake/KinegenComponent.cmake).\nset(${PREFIX}_COMPONENTS \"${components}\")\n")
  foreach(c IN LISTS components)
    foreach(field IN LISTS ARGN)
      get_property(value GLOBAL PROPERTY KINEGEN_COMPONENT_${field}_${c})
      string(APPEND text "set(${PREFIX}_${c}_${field} \"${value}\")\n")
    endforeach()
  endforeach()
  file(WRITE ${FILE} "${text}")
endfunction()

# Files compiled for a wider instruction level than the baseline, chosen at run
# time by the code that calls them (kinegen/codegen/isa.hpp): sets each file's
# -march (AVX2: x86-64-v3, AVX512: x86-64-v4) and returns them in OUT_VAR, or
# nothing where the target is not x86-64.
#   kinegen_isa_sources(OUT_VAR AVX2 file.cpp... AVX512 file.cpp...)
function(kinegen_isa_sources OUT_VAR)
  cmake_parse_arguments(ARG "" "" "AVX2;AVX512" ${ARGN})
  set(files "")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    # Their own -march: parsed alone (a precompiled header holds the baseline's code).
    set_source_files_properties(${ARG_AVX2} PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3;-mtune=generic" SKIP_PRECOMPILE_HEADERS ON)
    set_source_files_properties(${ARG_AVX512} PROPERTIES COMPILE_OPTIONS "-march=x86-64-v4;-mtune=generic" SKIP_PRECOMPILE_HEADERS ON)
    set(files ${ARG_AVX2} ${ARG_AVX512})
  endif()
  set(${OUT_VAR} ${files} PARENT_SCOPE)
endfunction()

# Precompiled headers (KINEGEN_PRECOMPILED_HEADERS, default ON): the standard and
# Eigen headers nearly every file includes, parsed once per target instead of once
# per file. Parsing them is about a quarter of a typical file's compile time, with
# GCC as with the sanitizer build's clang. Only for kinegen's own targets of
# several files (a one-file target gains nothing), and PRIVATE: nothing reaches
# a consumer's build. With ccache, GCC needs -fpch-preprocess and clang
# -fno-pch-timestamp for the cache to hold such files (and ccache's sloppiness
# pch_defines,time_macros; README).
#   kinegen_precompile_headers(TARGET SOURCE... [HEADERS header...])
# HEADERS adds a target's own common headers (the tests: GoogleTest, JSON, fmt).
function(kinegen_precompile_headers target)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  list(LENGTH ARG_UNPARSED_ARGUMENTS count)
  if(NOT KINEGEN_PRECOMPILED_HEADERS OR count LESS 4)
    return()
  endif()
  set(headers algorithm cmath map memory optional random stdexcept string vector Eigen/Core Eigen/Geometry ${ARG_HEADERS})
  list(TRANSFORM headers REPLACE "(.+)" "$<$<COMPILE_LANGUAGE:CXX>:<\\1>>")
  target_precompile_headers(${target} PRIVATE ${headers})
  if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fpch-preprocess>
                                             "$<$<CXX_COMPILER_ID:Clang>:SHELL:-Xclang -fno-pch-timestamp>")
  endif()
endfunction()

# Per-component compile flags, for kinegen_component and kinegen's programs:
# - Release builds (-O3) keep -O3 only for the components whose speed the
#   benchmarks measure (KINEGEN_HOT_COMPONENTS: FK, Jacobians, IK, the batch
#   kernels and the generated robots); the others and the programs get -O2,
#   Debian's level for its packages. It saves about 12 % of their compile time
#   (CI) and changes no result: no fast-math, and the portable build has no FMA
#   for -O3's vectorizer to contract into.
# - The sanitizer build (tools/sanitizer-build.sh) compiles everything with
#   AddressSanitizer and the components in KINEGEN_UBSAN_COMPONENTS with
#   UndefinedBehaviorSanitizer as well.
#   kinegen_build_flags(TARGET COMPONENT)
set(KINEGEN_HOT_COMPONENTS core kinematics codegen registry ik)
set(KINEGEN_UBSAN_COMPONENTS "" CACHE STRING "Components compiled with -fsanitize=undefined (the sanitizer build)")
function(kinegen_build_flags target name)
  if(NOT name IN_LIST KINEGEN_HOT_COMPONENTS)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O2>)
  endif()
  if(name IN_LIST KINEGEN_UBSAN_COMPONENTS)
    target_compile_options(${target} PRIVATE -fsanitize=undefined -fno-sanitize-recover=undefined)
  endif()
endfunction()
