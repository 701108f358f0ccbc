# The kinegen command line: main.cpp and one file per command group.
add_executable(kinegen main.cpp cli.cpp arguments.cpp kinematics_commands.cpp calibration_commands.cpp vision_commands.cpp)
target_link_libraries(kinegen PRIVATE kinegen_registry kinegen_calibration kinegen_ik kinegen_demo kinegen_generator
                                      kinegen_pipelines CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
