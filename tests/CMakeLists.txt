find_package(GTest REQUIRED)
find_package(Ceres REQUIRED)
include(GoogleTest)

# Robot files "written by someone else": generated into the build tree (not
# committed) and checked exactly like the robots in robots/.
file(GLOB KINEGEN_TEST_ROBOT_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robots/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/robots/*.urdf)
kinegen_robot_group(kinegen_test_robots extra OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated_test FILES ${KINEGEN_TEST_ROBOT_FILES})
# Calibrated files with joint terms (generated code that applies them), checked against the run-time terms.
file(GLOB KINEGEN_TERMS_ROBOT_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generator/terms/*.yaml)
kinegen_robot_group(kinegen_terms_robots terms OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated_terms FILES ${KINEGEN_TERMS_ROBOT_FILES})

# Tests follow the components: tests/<component>/. Three executables give
# the labels: `ctest -L unit` (component tests), `-L integration` (the CLI run as
# a user runs it), `-L slow` (the demo's whole pipeline, also run as the CLI).
set(KINEGEN_TEST_LIBRARIES
  GTest::gtest_main kinegen_registry kinegen_calibration kinegen_ik kinegen_sim kinegen_pipelines kinegen_report
  kinegen_generator kinegen_view kinegen_robots kinegen_test_robots kinegen_terms_robots
  kinegen_kdl_reference Ceres::ceres nlohmann_json::nlohmann_json fmt::fmt)
set(KINEGEN_UNIT_TEST_LEVEL -O1 CACHE STRING "Optimisation level of the unit tests' own files")
function(kinegen_test_executable NAME LABELS)
  add_executable(${NAME} ${ARGN})
  target_link_libraries(${NAME} PRIVATE ${KINEGEN_TEST_LIBRARIES})
  target_compile_definitions(${NAME} PRIVATE KINEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KINEGEN_BINARY_DIR="${CMAKE_BINARY_DIR}" KINEGEN_CLI="$<TARGET_FILE:kinegen>")
  # The component tests (unit) do not run the command line; the others do.
  if(NOT LABELS STREQUAL "unit")
    add_dependencies(${NAME} kinegen kinegen-calibration kinegen-vision kinegen-generate)
  endif()
  # GCC 12 reports a false "may be used uninitialized" inside Eigen's AVX-512 GEMV kernels.
  # The tests' own files at -O1 (the last -O wins): half the compile time of
  # -O3 for the files that instantiate every generated robot; without fast-math
  # and (portable build) without FMA, a result does not depend on the level.
  # The libraries and programs under test keep the build type's flags.
  # The sanitizer build compiles the unit tests' own files at -O0 (KINEGEN_UNIT_TEST_LEVEL): the code under
  # test keeps its level. (The command-line tests stay at -O1: some compute their campaigns themselves, and one
  # took 87 s instead of 2 at -O0.)
  if(LABELS STREQUAL "unit")
    set(level ${KINEGEN_UNIT_TEST_LEVEL})
  else()
    set(level -O1)
  endif()
  target_compile_options(${NAME} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized> $<$<CONFIG:Release,RelWithDebInfo>:${level}>)
  kinegen_precompile_headers(${NAME} ${ARGN} HEADERS gtest/gtest.h nlohmann/json.hpp fmt/format.h)
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${LABELS})
endfunction()

kinegen_test_executable(kinegen_tests unit
  kinematics/test_kinematics.cpp kinematics/test_published_values.cpp kinematics/test_numeric_reference.cpp
  kinematics/test_joint_terms_robot.cpp kinematics/test_check_report.cpp registry/test_batch_kernels.cpp registry/test_loop_code.cpp
  core/test_output_files.cpp io/test_robot_file.cpp io/test_urdf.cpp io/test_calibrated_urdf.cpp io/test_opw.cpp io/test_ur_kinematics.cpp io/test_urdf_tree.cpp
  io/test_hostile_names.cpp
  generator/test_generated_sync.cpp generator/test_generated_ik.cpp generator/test_generated_js.cpp generator/test_generated_joint_terms.cpp
  identification/test_error_model.cpp identification/test_identifiability.cpp
  calibration/test_calibration.cpp calibration/test_options.cpp calibration/test_sensor_frames.cpp calibration/test_sensor_frame_file.cpp calibration/test_real_ur10_terms.cpp
  calibration/test_pose_weights.cpp calibration/test_fixed_points.cpp calibration/test_real_mukca.cpp calibration/test_camera_arm.cpp calibration/test_calibrated_read_back.cpp ik/test_ik.cpp ik/test_ik_options.cpp ik/test_ik_solver.cpp ik/test_closed_form_ik.cpp ik/test_calibrated_ik.cpp ik/test_turns.cpp vision/test_vision.cpp
  calibration/test_loop.cpp calibration/test_loop_joint_offsets.cpp calibration/test_loop_few_postures.cpp calibration/test_tree_uncertainty.cpp calibration/test_loop_views.cpp pipelines/test_arm_features.cpp pipelines/test_loop_cameras.cpp
  calibration/test_parameter_levels.cpp calibration/test_tool_points.cpp calibration/test_cross_validation.cpp calibration/test_real_cross_validation.cpp
  ik/test_ik_output.cpp io/test_kinematics_output.cpp identification/test_model_report.cpp pipelines/test_vision_results.cpp view/test_scene_summary.cpp
  io/test_measurement_series.cpp report/test_calibration_runs.cpp report/test_plans.cpp report/test_registration_baseline.cpp)
kinegen_test_executable(kinegen_cli_tests integration apps/test_cli.cpp apps/test_cli_batch.cpp apps/test_cli_report.cpp
  apps/test_cli_hand_eye.cpp apps/test_cli_c_target.cpp apps/test_cli_points.cpp apps/test_cli_arm_cameras.cpp apps/test_cli_arm_features.cpp
  apps/test_cli_noise.cpp bad_input/test_bad_input.cpp apps/test_cli_loop.cpp apps/test_cli_truth.cpp apps/test_cli_loop_cameras.cpp
  apps/test_cli_schema.cpp apps/test_cli_levels.cpp apps/test_cli_tool_points.cpp
  apps/test_cli_loop_code.cpp apps/test_cli_tree.cpp apps/test_cli_tree_simulation.cpp)
# The calibration JSON's checker runs in the interpreter the Python tests use (python3-jsonschema: tools/install-deps.sh).
if(Python3_EXECUTABLE)
  target_compile_definitions(kinegen_cli_tests PRIVATE "KINEGEN_PYTHON=\"${Python3_EXECUTABLE}\"")
endif()
# The C family's test compiles the Eigen header of robots with hostile names too.
target_compile_definitions(kinegen_cli_tests PRIVATE
  "KINEGEN_GENERATED_INCLUDES=\"-I$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>, -I> -I${PROJECT_SOURCE_DIR}/runtime/codegen/include\"")
kinegen_test_executable(kinegen_demo_tests slow apps/test_demo.cpp)
target_link_libraries(kinegen_demo_tests PRIVATE kinegen_demo)

# The architecture (docs/architecture.md): component includes follow the
# dependency graph, no cycle, file and function sizes, no robot names in code.
add_test(NAME Architecture.ComponentsLayersAndSizes
         COMMAND ${CMAKE_COMMAND} -DGRAPH=${CMAKE_BINARY_DIR}/kinegen_components.cmake -DSOURCE=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_architecture.cmake)
set_tests_properties(Architecture.ComponentsLayersAndSizes PROPERTIES LABELS unit)
# Every function under 80 lines, measured by Universal Ctags (Debian's universal-ctags).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(KINEGEN_CTAGS NAMES ctags universal-ctags)
if(NOT KINEGEN_CTAGS)
  set(KINEGEN_CTAGS ctags)  # the test then fails, saying the program is missing (tools/install-deps.sh installs it)
endif()
add_test(NAME Architecture.FunctionLengths
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_function_lengths.py ${PROJECT_SOURCE_DIR} ${KINEGEN_CTAGS})
set_tests_properties(Architecture.FunctionLengths PROPERTIES LABELS unit)
# kinegen_add_robot(... NAME) fixes the header's path at configure time: the build refuses a file naming another robot.
add_test(NAME Generator.ExpectedNameIsChecked
         COMMAND $<TARGET_FILE:kinegen-gen> ${PROJECT_SOURCE_DIR}/robots/ta40.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/expect_name
                 --expect-name ur5)
set_tests_properties(Generator.ExpectedNameIsChecked PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "the file names the robot 'ta40', but kinegen_add_robot\\(\\.\\.\\. NAME ur5\\) expects 'ur5'")

# The code built for AVX2 and AVX-512 shares no symbol with the baseline code.
if(TARGET kinegen_registry AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_test(NAME BatchKernels.IsaFilesDefineNoSharedSymbols
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/registry/isa_objects_test.sh $<TARGET_OBJECTS:kinegen_registry>
                   $<TARGET_OBJECTS:kinegen_codegen> COMMAND_EXPAND_LISTS)
  set_tests_properties(BatchKernels.IsaFilesDefineNoSharedSymbols PROPERTIES LABELS unit)
  add_test(NAME BatchKernels.TheCliSaysAndLowersItsLevel
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/registry/isa_env_test.sh $<TARGET_FILE:kinegen>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(BatchKernels.TheCliSaysAndLowersItsLevel PROPERTIES LABELS integration)
endif()

# An interrupted run (SIGTERM, SIGINT, SIGHUP) leaves no temporary behind.
add_test(NAME Cli.InterruptedRunsLeaveNoTemporary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/interrupt_test.sh $<TARGET_FILE:kinegen>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/files/good.urdf)
set_tests_properties(Cli.InterruptedRunsLeaveNoTemporary PROPERTIES LABELS integration)

# The package as others use it (tests/package/): the install, moved, used by
# examples/consumer from outside the source tree; the Debian package's contents.
add_test(NAME Package.Consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/package_test/consumer)
add_test(NAME Package.Deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh ${CMAKE_BINARY_DIR}
                                  ${CMAKE_BINARY_DIR}/package_test/deb)
# The entry headers, each alone in a program of a user's project (examples/library).
add_test(NAME Package.EntryHeaders
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/entry_headers_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/package_test/entry_headers)
set_tests_properties(Package.Consumer Package.Deb Package.EntryHeaders PROPERTIES LABELS integration RESOURCE_LOCK kinegen_install)

# The bad-input catalogue is read when the tests are listed: a changed catalogue
# rebuilds (and so re-lists) them.
set_property(SOURCE bad_input/test_bad_input.cpp APPEND PROPERTY OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/catalogue.txt)

# The HTML reports opened in headless Chromium (tests/browser/).
# With the page's script bundled, the reports must embed the 3D view.
get_property(reports_view GLOBAL PROPERTY KINEGEN_VIEW_BUNDLED)
add_test(NAME Browser.Reports COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/browser_test.sh ${CMAKE_BINARY_DIR}
         $<IF:$<BOOL:${reports_view}>,with-view,without-view>)
set_tests_properties(Browser.Reports PROPERTIES LABELS integration SKIP_RETURN_CODE 77)
# kinegen view's pages (tests/browser/view_test.sh); without the page's script (no npm at build time) it is not run.
get_property(view_bundled GLOBAL PROPERTY KINEGEN_VIEW_BUNDLED)
if(view_bundled)
  add_test(NAME Browser.View COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/view_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(Browser.View PROPERTIES LABELS integration SKIP_RETURN_CODE 77)
endif()
