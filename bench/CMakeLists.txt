find_package(benchmark REQUIRED)
# A general 6R arm for the general elimination's benchmark, generated for the bench alone.
kinegen_add_robot(skew6 ${PROJECT_SOURCE_DIR}/tests/robots/skew6.yaml OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated_bench GROUP bench)
kinegen_robot_registry(kinegen_bench_robots GROUP bench)
add_executable(kinegen_bench bench_kinematics.cpp kdl_lma.cpp)
target_link_libraries(kinegen_bench PRIVATE benchmark::benchmark kinegen_robots kinegen_bench_robots kinegen_registry kinegen_ik
                                            kinegen_kdl_reference
                                            fmt::fmt)

# The start-up benchmark's baseline (bench/cli_startup.sh).
add_executable(kinegen_minimal_main minimal_main.cpp)
