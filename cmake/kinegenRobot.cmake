# kinegen_add_robot: generated kinematics for one arm in any CMake project.
#
#   kinegen_add_robot(<target> <robot-file> [BASE <link> TIP <link>] [OUTPUT_DIR <dir>])
#
# Runs the installed generator (kinegen::kinegen-gen) in the project's build
# to produce <dir>/<name>/<name>.hpp, <name>.mjs and manifest.json (<name> is the robot's
# name in the file; <dir> defaults to ${CMAKE_CURRENT_BINARY_DIR}/kinegen/<target>),
# regenerates them when the robot file or the generator changes, and defines
# the INTERFACE target <target>: link it for the include path and the codegen
# headers. The struct is kinegen::generated::<StructName>; the target's
# properties KINEGEN_ROBOT_NAME and KINEGEN_ROBOT_STRUCT name both, and
# KINEGEN_ROBOT_HEADER is the header to include ("<name>/<name>.hpp").
# YAML robot files and URDFs (BASE/TIP, or the file's <kinegen base tip/> element).

function(kinegen_add_robot TARGET FILE)
  cmake_parse_arguments(ARG "" "BASE;TIP;OUTPUT_DIR" "" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "kinegen_add_robot(${TARGET} ...): unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  # Quoted everywhere: a path may hold ';', which CMake would split into a list.
  get_filename_component(file "${FILE}" ABSOLUTE)
  # The header names the file, not where it was (as `kinegen generate` does).
  get_filename_component(file_name "${FILE}" NAME)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "kinegen_add_robot(${TARGET}): robot file ${file} does not exist")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/kinegen/${TARGET})
  endif()
  set(chain "")
  if(ARG_BASE OR ARG_TIP)
    set(chain --base ${ARG_BASE} --tip ${ARG_TIP})
  endif()
  get_target_property(generator kinegen::kinegen-gen LOCATION)
  # The robot's name decides the header's path: ask the generator (it parses
  # the file, with the same errors as the build would give).
  execute_process(COMMAND ${generator} "${file}" --print-name ${chain}
                  OUTPUT_VARIABLE names ERROR_VARIABLE error RESULT_VARIABLE result OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "kinegen_add_robot(${TARGET}): ${error}")
  endif()
  separate_arguments(names)
  list(GET names 0 name)
  list(GET names 1 struct)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  set(header ${ARG_OUTPUT_DIR}/${name}/${name}.hpp)
  add_custom_command(
    OUTPUT ${header} ${ARG_OUTPUT_DIR}/${name}/${name}.mjs ${ARG_OUTPUT_DIR}/${name}/manifest.json
    COMMAND ${generator} "${file}" --out ${ARG_OUTPUT_DIR} ${chain} --source-name "${file_name}"
    COMMAND ${CMAKE_COMMAND} -E touch ${header}
    DEPENDS "${file}" ${generator}
    COMMENT "kinegen: generating ${name} from ${FILE}"
    VERBATIM)
  add_custom_target(${TARGET}_kinegen_generate DEPENDS ${header})
  add_library(${TARGET} INTERFACE)
  target_include_directories(${TARGET} INTERFACE ${ARG_OUTPUT_DIR})
  target_link_libraries(${TARGET} INTERFACE kinegen::codegen)
  target_compile_features(${TARGET} INTERFACE cxx_std_17)  # docs/package.md: a C++17 compiler
  add_dependencies(${TARGET} ${TARGET}_kinegen_generate)
  set_target_properties(${TARGET} PROPERTIES KINEGEN_ROBOT_NAME ${name} KINEGEN_ROBOT_STRUCT ${struct}
                                             KINEGEN_ROBOT_HEADER ${name}/${name}.hpp)
endfunction()
