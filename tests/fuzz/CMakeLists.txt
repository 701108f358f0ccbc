# libFuzzer harnesses of the parsers (tools/fuzz.sh builds them with clang in
# build-fuzz/ and runs them; docs/limits.md). Configured only with
# -DKINEGEN_BUILD_FUZZERS=ON and a clang compiler.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "KINEGEN_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(fuzzers fuzz_robot_file:io fuzz_measurement_file:io fuzz_camera_file:vision fuzz_calibrated_file:io)
foreach(entry IN LISTS fuzzers)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 component)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kinegen_${component})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,undefined -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE KINEGEN_FUZZ_ROBOT="${PROJECT_SOURCE_DIR}/robots/ta40.yaml"
                                             KINEGEN_FUZZ_TRACKER_FORMAT="${PROJECT_SOURCE_DIR}/tests/fuzz/tracker_format.yaml")
endforeach()
