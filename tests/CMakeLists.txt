find_package(GTest REQUIRED)
find_package(Ceres REQUIRED)
include(GoogleTest)

# Robot files "written by someone else": generated into the build tree (not
# committed) and checked exactly like the robots in robots/.
file(GLOB KINEGEN_TEST_ROBOT_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robots/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/robots/*.urdf)
foreach(robot_file IN LISTS KINEGEN_TEST_ROBOT_FILES)
  get_filename_component(robot_name ${robot_file} NAME_WE)
  kinegen_add_robot(${robot_name} ${robot_file} OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated_test GROUP extra)
endforeach()
kinegen_robot_registry(kinegen_test_robots GROUP extra)

add_executable(kinegen_tests
  test_kinematics.cpp
  test_published_values.cpp
  test_numeric_reference.cpp
  test_robot_file.cpp
  test_generated_sync.cpp
  test_cli.cpp
  test_error_model.cpp
  test_identifiability.cpp
  test_calibration.cpp
  test_ik.cpp
  test_generated_ik.cpp
  test_vision.cpp
  test_demo.cpp
  test_urdf.cpp)
target_link_libraries(kinegen_tests PRIVATE
  GTest::gtest_main kinegen_registry kinegen_calibration kinegen_ik kinegen_sim kinegen_pipelines kinegen_demo
  kinegen_generator kinegen_robots kinegen_test_robots
  kinegen_kdl_reference Ceres::ceres nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(kinegen_tests PRIVATE
  KINEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KINEGEN_CLI="$<TARGET_FILE:kinegen>")
add_dependencies(kinegen_tests kinegen)
gtest_discover_tests(kinegen_tests DISCOVERY_TIMEOUT 60)
# GCC 12 reports a false "may be used uninitialized" inside Eigen's AVX-512 GEMV kernels.
target_compile_options(kinegen_tests PRIVATE -Wno-maybe-uninitialized)
