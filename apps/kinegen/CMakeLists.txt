# The kinegen command line. `kinegen` holds the kinematics commands and links
# no Ceres, OpenCV or GiNaC (fast start-up); the calibration, vision and
# generate groups are helper executables it runs (main.cpp). One file per
# command group, one options struct per command.
add_library(kinegen_cli_common STATIC cli.cpp arguments.cpp output_paths.cpp)
target_link_libraries(kinegen_cli_common PUBLIC kinegen_registry CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(kinegen_cli_common PRIVATE KINEGEN_VERSION="${PROJECT_VERSION}")

add_executable(kinegen main.cpp kinematics_commands.cpp export_commands.cpp)
target_link_libraries(kinegen PRIVATE kinegen_cli_common kinegen_ik kinegen_identification kinegen_check)
# `kinegen check FILE` builds against this kinegen's CMake package: installed
# (PREFIX/lib/<arch>/cmake/kinegen) or, in the build tree, build/package (registry/compiled_robot.hpp).
add_executable(kinegen-calibration main_calibration.cpp calibration_commands.cpp
               loop_commands.cpp plan_commands.cpp tree_commands.cpp)
target_link_libraries(kinegen-calibration PRIVATE kinegen_cli_common kinegen_calibration kinegen_report)
add_executable(kinegen-vision main_vision.cpp vision_commands.cpp vision_inputs.cpp arm_camera_command.cpp)
target_link_libraries(kinegen-vision PRIVATE kinegen_cli_common kinegen_demo kinegen_pipelines kinegen_report)
add_executable(kinegen-generate main_generate.cpp generate_command.cpp view_command.cpp)
target_link_libraries(kinegen-generate PRIVATE kinegen_cli_common kinegen_generator kinegen_view)
kinegen_build_flags(kinegen_cli_common cli)
foreach(tool kinegen kinegen-calibration kinegen-vision kinegen-generate)
  kinegen_build_flags(${tool} cli)
endforeach()
# One translation unit per executable: CLI11's header alone costs each file
# that includes it about 10 s of compile time (code for its validator objects),
# and every command file includes it.
set_target_properties(kinegen_cli_common kinegen kinegen-calibration kinegen-vision kinegen-generate
                      PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
