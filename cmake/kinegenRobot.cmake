# kinegen_add_robot: generated kinematics for one arm in any CMake project (and
# in kinegen's own build, which uses this same function for its robots).
#
#   kinegen_add_robot(<target> <robot-file> [BASE <link> TIP <link> | LOOP <link-a> <link-b>] [OUTPUT_DIR <dir>]
#                     [NAME <name>] [SOURCE_NAME <text>] [TARGET cpp|c|cpp-standalone]
#                     [SCALAR double|float])
#
# Runs the generator (kinegen::kinegen-gen) in the project's build to produce
# the files of its TARGET (default cpp: <dir>/<name>/<name>.hpp, <name>.mjs and
# manifest.json; c: <name>.h and <name>.c; cpp-standalone: <name>_standalone.hpp;
# <name> is the robot's name in the file, <dir> defaults to
# ${CMAKE_CURRENT_BINARY_DIR}/kinegen/<target>), regenerates them when the robot
# file or the generator changes, and defines <target>: for cpp an INTERFACE
# target with the include path and the codegen headers; for c a STATIC library
# of <name>.c (the project must enable C: project(... LANGUAGES C CXX)), its
# header on the include path; for cpp-standalone an INTERFACE target with the
# include path only. SCALAR float: the c and cpp-standalone code in float.
# The C++ struct is kinegen::generated::<StructName> (the manifest's
# robot.struct); the target's properties KINEGEN_ROBOT_NAME, KINEGEN_ROBOT_HEADER
# ("<name>/<name>.hpp", .h or _standalone.hpp) and KINEGEN_ROBOT_MANIFEST (cpp)
# name them, and KINEGEN_ROBOT_STRUCT too when the name was asked at configure
# time. The files come from the generator (--print-files) at configure time;
# with NAME and the generator of this build (kinegen's own) only TARGET cpp.
# YAML robot files and URDFs (BASE/TIP, or the file's <kinegen base tip/> element).
# LOOP A B: a URDF tree's loop, link B in link A's frame through their lowest
# common ancestor (docs/trees.md); its name is <robot>_<A>_to_<B>.
#
# NAME: the robot's name, when the project knows it. Without it the generator
# reads the file at configure time (--print-name); with it nothing runs at
# configure time, and the build refuses a file that names another robot. A
# build that compiles the generator itself (kinegen's) gives NAME.
# SOURCE_NAME: how the generated header names its source (default: the file's
# name, so the same file gives the same header wherever it is).

function(kinegen_add_robot TARGET FILE)
  cmake_parse_arguments(ARG "" "BASE;TIP;OUTPUT_DIR;NAME;SOURCE_NAME;TARGET;SCALAR" "LOOP" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "kinegen_add_robot(${TARGET} ...): unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  # Quoted everywhere: a path may hold ';', which CMake would split into a list.
  get_filename_component(file "${FILE}" ABSOLUTE)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "kinegen_add_robot(${TARGET}): robot file ${file} does not exist")
  endif()
  if(NOT ARG_SOURCE_NAME)
    get_filename_component(ARG_SOURCE_NAME "${FILE}" NAME)
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/kinegen/${TARGET})
  endif()
  set(chain "")
  if(ARG_BASE OR ARG_TIP)
    set(chain --base ${ARG_BASE} --tip ${ARG_TIP})
  endif()
  if(DEFINED ARG_LOOP OR "LOOP" IN_LIST ARG_KEYWORDS_MISSING_VALUES)
    list(LENGTH ARG_LOOP links)
    if(NOT links EQUAL 2 OR ARG_BASE OR ARG_TIP)
      message(FATAL_ERROR "kinegen_add_robot(${TARGET}): LOOP takes two links, A B (link B seen from link A), and no BASE or TIP")
    endif()
    list(GET ARG_LOOP 0 loop_a)
    list(GET ARG_LOOP 1 loop_b)
    set(chain --loop "${loop_a}:${loop_b}")
  endif()
  if(NOT ARG_TARGET)
    set(ARG_TARGET cpp)
  endif()
  set(target_options --target ${ARG_TARGET})
  if(ARG_SCALAR)
    list(APPEND target_options --scalar ${ARG_SCALAR})
  endif()
  # The generator: an imported program (an installed kinegen) or this build's own target.
  get_target_property(imported kinegen::kinegen-gen IMPORTED)
  if(imported)
    get_target_property(generator kinegen::kinegen-gen LOCATION)
    set(generator_dependency ${generator})
  else()
    set(generator $<TARGET_FILE:kinegen::kinegen-gen>)
    get_target_property(generator_dependency kinegen::kinegen-gen ALIASED_TARGET)
  endif()
  set(struct "")
  if(ARG_NAME)
    set(name ${ARG_NAME})
    set(expect --expect-name ${name})
  elseif(imported)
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
    set(expect "")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  else()
    message(FATAL_ERROR "kinegen_add_robot(${TARGET}): give NAME (the robot's name in ${FILE}): this build compiles "
                        "the generator, so it cannot read the file at configure time")
  endif()
  # The files of the target, as the generator will write them (relative to OUTPUT_DIR).
  if(imported)
    execute_process(COMMAND ${generator} "${file}" --print-files ${chain} ${target_options}
                    OUTPUT_VARIABLE files ERROR_VARIABLE error RESULT_VARIABLE result OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT result EQUAL 0)
      message(FATAL_ERROR "kinegen_add_robot(${TARGET}): ${error}")
    endif()
    string(REPLACE "\n" ";" files "${files}")
  elseif(ARG_TARGET STREQUAL "cpp" AND NOT ARG_SCALAR)
    set(files ${name}/${name}.hpp ${name}/${name}.mjs ${name}/manifest.json)
  else()
    message(FATAL_ERROR "kinegen_add_robot(${TARGET}): TARGET ${ARG_TARGET}${ARG_SCALAR} needs an installed kinegen (find_package): "
                        "this build compiles the generator, so it cannot list the target's files at configure time")
  endif()
  list(GET files 0 header)
  list(TRANSFORM files PREPEND ${ARG_OUTPUT_DIR}/)
  set(dir ${ARG_OUTPUT_DIR}/${name})
  # A stamp is the rule's output: the generator rewrites a file only when its text
  # changes, so what includes the header rebuilds only then.
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/kinegen_stamps/${TARGET}.stamp)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/kinegen_stamps)  # Makefile generators do not make it
  add_custom_command(
    OUTPUT ${stamp}
    BYPRODUCTS ${files}
    # The build's output tree is the build's to make (the generator, like every command, makes only the last directory).
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
    COMMAND ${generator} "${file}" --out ${ARG_OUTPUT_DIR} ${chain} ${target_options} --source-name "${ARG_SOURCE_NAME}" ${expect}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS "${file}" ${generator_dependency}
    COMMENT "kinegen: generating ${name} from ${ARG_SOURCE_NAME}"
    VERBATIM)
  add_custom_target(${TARGET}_kinegen_generate DEPENDS ${stamp})
  if(ARG_TARGET STREQUAL "c")
    get_property(languages GLOBAL PROPERTY ENABLED_LANGUAGES)
    if(NOT "C" IN_LIST languages)
      message(FATAL_ERROR "kinegen_add_robot(${TARGET} ... TARGET c): enable C in the project (project(... LANGUAGES C CXX))")
    endif()
    set(sources ${files})
    list(FILTER sources INCLUDE REGEX "\\.c$")
    add_library(${TARGET} STATIC ${sources})
    set_target_properties(${TARGET} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
    target_include_directories(${TARGET} PUBLIC $<BUILD_INTERFACE:${ARG_OUTPUT_DIR}>)
    if(NOT MSVC)
      target_link_libraries(${TARGET} PUBLIC m)  # the C library's <math.h> functions
    endif()
  else()
    add_library(${TARGET} INTERFACE)
    target_include_directories(${TARGET} INTERFACE $<BUILD_INTERFACE:${ARG_OUTPUT_DIR}>)
    target_compile_features(${TARGET} INTERFACE cxx_std_17)  # docs/package.md: a C++17 compiler
    if(ARG_TARGET STREQUAL "cpp")
      target_link_libraries(${TARGET} INTERFACE kinegen::codegen)
    endif()
  endif()
  add_dependencies(${TARGET} ${TARGET}_kinegen_generate)
  set_target_properties(${TARGET} PROPERTIES KINEGEN_ROBOT_NAME ${name} KINEGEN_ROBOT_HEADER ${header}
                                             KINEGEN_ROBOT_STAMP ${stamp})
  if(ARG_TARGET STREQUAL "cpp")
    set_target_properties(${TARGET} PROPERTIES KINEGEN_ROBOT_MANIFEST ${dir}/manifest.json)
  endif()
  if(struct)
    set_target_properties(${TARGET} PROPERTIES KINEGEN_ROBOT_STRUCT ${struct})
  endif()
endfunction()
