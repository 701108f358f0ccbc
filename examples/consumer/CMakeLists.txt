# A project of its own that uses an installed kinegen: two arms of its own
# (a DH table in YAML and a URDF), generated at build time by the installed
# generator, used through the generated headers only (Eigen and kinegen's
# codegen headers). Configure with -DCMAKE_PREFIX_PATH=<kinegen's prefix>.
cmake_minimum_required(VERSION 3.22)
project(kinegen_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(kinegen 0.1 REQUIRED COMPONENTS codegen)
kinegen_add_robot(pick_arm arms/pick_arm.yaml)
kinegen_add_robot(side_arm arms/side_arm.urdf BASE mount TIP flange)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pick_arm side_arm)
