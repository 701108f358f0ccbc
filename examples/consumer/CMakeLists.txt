# A project of its own that uses an installed kinegen: two arms of its own
# (a DH table in YAML and a URDF), generated at build time by the installed
# generator, used through the generated headers only (Eigen and kinegen's
# codegen headers). Configure with -DCMAKE_PREFIX_PATH=<kinegen's prefix>.
cmake_minimum_required(VERSION 3.22)
project(kinegen_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(kinegen 0.1 REQUIRED COMPONENTS codegen)
kinegen_add_robot(pick_arm arms/pick_arm.yaml)
kinegen_add_robot(side_arm arms/side_arm.urdf BASE mount TIP flange)
# The same arms in the other targets: C99 (a static library) and the standalone C++17 header.
kinegen_add_robot(pick_arm_c arms/pick_arm.yaml TARGET c)
kinegen_add_robot(side_arm_standalone arms/side_arm.urdf BASE mount TIP flange TARGET cpp-standalone)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pick_arm side_arm pick_arm_c side_arm_standalone)
