add_executable(kinegen main.cpp arguments.cpp vision_commands.cpp)
target_link_libraries(kinegen PRIVATE kinegen_runtime kinegen_vision kinegen_demo kinegen_generator CLI11::CLI11 fmt::fmt
                                      nlohmann_json::nlohmann_json)
