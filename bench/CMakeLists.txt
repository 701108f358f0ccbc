find_package(benchmark REQUIRED)
add_executable(kinegen_bench bench_kinematics.cpp)
target_link_libraries(kinegen_bench PRIVATE benchmark::benchmark kinegen_robots kinegen_runtime kinegen_model kinegen_kdl_reference
                                            fmt::fmt)
