# A project of its own that uses kinegen's libraries through the entry headers,
# one program per task, each including one kinegen header and nothing else of
# kinegen's: kinegen/kinematics.hpp (fk), kinegen/ik.hpp (ik),
# kinegen/calibration.hpp (calibrate). Configure with
# -DCMAKE_PREFIX_PATH=<kinegen's prefix>; tests/package/entry_headers_test.sh runs them.
cmake_minimum_required(VERSION 3.22)
project(kinegen_library_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(kinegen 0.1 REQUIRED COMPONENTS registry ik calibration)
add_executable(fk fk.cpp)
target_link_libraries(fk PRIVATE kinegen::registry)
add_executable(ik ik.cpp)
target_link_libraries(ik PRIVATE kinegen::ik)
add_executable(calibrate calibrate.cpp)
target_link_libraries(calibrate PRIVATE kinegen::calibration)
