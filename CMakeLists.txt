cmake_minimum_required(VERSION 3.22)
project(kinegen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Portable by default: everything is built for Debian's amd64 baseline (x86-64,
# SSE2, GCC's default target), so the build, the install and the .deb run on any
# x86-64 CPU; the batch kernels are also compiled for AVX2 and AVX-512 and
# chosen at run time (runtime/registry). KINEGEN_NATIVE=ON compiles kinegen's
# own code for the building machine's CPU instead: for binaries that never leave
# it. The flag is never exported to projects that use the installed package.
option(KINEGEN_NATIVE "Compile kinegen for the building machine's CPU (-march=native; binaries for this machine only)" OFF)
option(KINEGEN_BUILD_TESTS "Build the test suite" ON)
option(KINEGEN_BUILD_BENCH "Build the benchmarks" ON)
option(KINEGEN_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; tools/fuzz.sh)" OFF)
option(KINEGEN_PRECOMPILED_HEADERS "Precompile the standard and Eigen headers of kinegen's own larger targets" ON)
# The Python module, on by default when Debian's python3-dev, pybind11-dev and
# python3-numpy are there. Debian's python3 is preferred to one on the PATH
# (a pyenv or virtualenv interpreter would not see python3-numpy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.10 CONFIG QUIET)
set(kinegen_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
  if(numpy_missing EQUAL 0)
    set(kinegen_python_default ON)
  endif()
endif()
option(KINEGEN_BUILD_PYTHON "Build the Python module (pybind11)" ${kinegen_python_default})
if(KINEGEN_BUILD_TESTS)
  enable_testing()
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# Hidden visibility: our executables export none of the inline Eigen templates
# they instantiate, so no shared library we link binds to our copies (and the
# Python module exports only its init function). The Eigen ABI itself is kept
# one by EIGEN_MAX_ALIGN_BYTES=16 and EIGEN_MALLOC_ALREADY_ALIGNED=1 (runtime/codegen,
# kinegen/core/eigen_abi.hpp).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(KINEGEN_NATIVE)
  add_compile_options(-march=native)
endif()

# Debian's layout (multiarch libraries, lib/<triplet>/cmake/kinegen) for every
# prefix, so that the .deb and a local install look alike.
if(EXISTS /etc/debian_version AND CMAKE_LIBRARY_ARCHITECTURE AND NOT DEFINED CMAKE_INSTALL_LIBDIR)
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE})
endif()
include(GNUInstallDirs)
set(KINEGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/kinegen)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml2)

# The components, lowest first; each may use only those above it in this list
# (its DEPENDS; docs/architecture.md, checked by tests/architecture).
include(cmake/KinegenComponent.cmake)
# Every program, test executable and the Python module loads only the shared libraries it calls into
# (OpenCV's package names every module, each with its codec and video libraries): a test process started
# in 0.25 CPU-s with all of them and in 0.17 with these, 1 300 times in the test command.
add_link_options(LINKER:--as-needed)
add_subdirectory(runtime/codegen)
add_subdirectory(runtime/core)
add_subdirectory(runtime/kinematics)
add_subdirectory(runtime/io)
add_subdirectory(runtime/identification)
add_subdirectory(generator)

# Every robots/*.yaml and robots/*.urdf is compiled in; adding a robot is adding a file. Generated
# at build time into the build tree; update-generated writes the committed generated/ (a test compares).
include(cmake/KinegenRobots.cmake)
file(GLOB KINEGEN_ROBOT_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml ${PROJECT_SOURCE_DIR}/robots/*.urdf)
# One loop of a tree robot too (issue 39): the mobile manipulator's head camera to its board, so that a
# loop calibration of that file runs on generated code (generated into the build tree; not in generated/).
kinegen_robot_group(kinegen_robots main OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated FILES ${KINEGEN_ROBOT_FILES}
                    LOOPS ${PROJECT_SOURCE_DIR}/tests/robots/trees/mobile_manipulator.urdf camera_optical_frame right_board)
kinegen_update_generated(FILES ${KINEGEN_ROBOT_FILES})

add_subdirectory(runtime/registry)
add_subdirectory(runtime/ik)
add_subdirectory(runtime/calibration)
add_subdirectory(runtime/vision)
add_subdirectory(runtime/sim)
add_subdirectory(runtime/pipelines)
add_subdirectory(runtime/report)
add_subdirectory(runtime/view)
add_subdirectory(runtime/check)
add_subdirectory(runtime/demo)
add_subdirectory(apps/kinegen)
if(KINEGEN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
kinegen_write_components(${CMAKE_BINARY_DIR}/kinegen_components.cmake KINEGEN KINEGEN_COMPONENTS DIR DEPENDS)
include(cmake/KinegenInstall.cmake)

if(KINEGEN_BUILD_TESTS OR KINEGEN_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(KINEGEN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(KINEGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(KINEGEN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
