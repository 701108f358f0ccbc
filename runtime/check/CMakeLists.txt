# check: generated code checked outside this build: a robot file's C++ code
# built the way a user's project builds it (find_package(kinegen) +
# kinegen_add_robot), and the C target compiled by the system C compiler and
# loaded (`kinegen check FILE`, `kinegen check --target c`).
kinegen_component(check
  SOURCES src/robot_file_check.cpp src/c_target.cpp src/c_target_report.cpp src/check_output.cpp
  DEPENDS registry ik identification
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
  FIND fmt nlohmann_json)
