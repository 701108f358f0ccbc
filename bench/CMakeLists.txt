find_package(benchmark REQUIRED)
# A general 6R arm for the general elimination's benchmark, generated for the bench alone,
# a UR5 with joint terms, for what the terms cost in generated code (bench_joint_terms.cpp),
# and the calibrated TA-40 and UR5 of simulated campaigns (bench_calibrated_ik.cpp).
kinegen_robot_group(kinegen_bench_robots bench OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated_bench
                    FILES ${PROJECT_SOURCE_DIR}/tests/robots/skew6.yaml ${PROJECT_SOURCE_DIR}/tests/generator/terms/ur5_terms.yaml
                          ${PROJECT_SOURCE_DIR}/tests/robots/ta40_campaign.yaml ${PROJECT_SOURCE_DIR}/tests/robots/ur5_campaign.yaml)
add_executable(kinegen_bench bench_kinematics.cpp bench_joint_terms.cpp bench_calibrated_ik.cpp kdl_lma.cpp)
# The real UR10's calibration at run time (bench_calibrated_ik.cpp): the calibration library.
target_link_libraries(kinegen_bench PRIVATE benchmark::benchmark kinegen_robots kinegen_bench_robots kinegen_registry
                                            kinegen_ik kinegen_calibration kinegen_kdl_reference
                                            fmt::fmt)
target_compile_definitions(kinegen_bench PRIVATE KINEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(kinegen_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # real_data_dir.hpp

# The start-up benchmark's baseline (bench/cli_startup.sh).
add_executable(kinegen_minimal_main minimal_main.cpp)

# A loop of a tree on a 12-joint path: planning and calibration (bench_loop.cpp).
add_executable(kinegen_bench_loop bench_loop.cpp)
target_link_libraries(kinegen_bench_loop PRIVATE benchmark::benchmark kinegen_calibration)
target_compile_definitions(kinegen_bench_loop PRIVATE KINEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The ABB IRB 2400 against opw_kinematics (bench_opw.cpp; tools/bench-opw.sh): only when
# KINEGEN_OPW_INCLUDE names opw_kinematics' include directory (header-only, not a Debian
# package, and no part of kinegen: it is fetched outside the tree).
set(KINEGEN_OPW_INCLUDE "" CACHE PATH "opw_kinematics' include directory, for kinegen_bench_opw (tools/bench-opw.sh)")
if(KINEGEN_OPW_INCLUDE)
  if(NOT EXISTS "${KINEGEN_OPW_INCLUDE}/opw_kinematics/opw_kinematics.h")
    message(FATAL_ERROR "KINEGEN_OPW_INCLUDE: expected opw_kinematics/opw_kinematics.h in ${KINEGEN_OPW_INCLUDE}")
  endif()
  kinegen_add_robot(kinegen_bench_irb2400 ${PROJECT_SOURCE_DIR}/tests/io/files/abb_irb2400.urdf NAME abb_irb2400
                    OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated_opw SOURCE_NAME tests/io/files/abb_irb2400.urdf)
  add_executable(kinegen_bench_opw bench_opw.cpp)
  target_include_directories(kinegen_bench_opw SYSTEM PRIVATE ${KINEGEN_OPW_INCLUDE})
  target_link_libraries(kinegen_bench_opw PRIVATE benchmark::benchmark kinegen_bench_irb2400 kinegen_robots kinegen_registry)
endif()
