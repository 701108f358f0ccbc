# The robots compiled into kinegen's own build, in groups (main: robots/; the
# tests' and the benchmark's own files). Each robot goes through the installed
# function, kinegen_add_robot (cmake/kinegenRobot.cmake), generated at build time
# into the build tree; nothing here writes into the source tree.
#
#   kinegen_robot_group(TARGET GROUP OUTPUT_DIR DIR FILES FILE... [LOOPS FILE A B ...])
#     An INTERFACE library that puts the group's generated headers (DIR/<name>/)
#     on the include path and provides <kinegen/compiled_robots_GROUP.hpp> with
#     KINEGEN_FOR_EACH_ROBOT_GROUP(X), one X(kinegen::generated::Struct) per robot,
#     and KINEGEN_ROBOT_TYPES_GROUP, the same structs as a type list. That header
#     is written at build time from the generator's manifests (their
#     robot.struct), so the struct names are the generator's. A file's name
#     (without its extension) must be its robot's name. LOOPS: loops of URDF
#     trees, three values each (the file, links A and B: kinegen_add_robot's
#     LOOP A B), named <file's name>_<A>_to_<B>.
#   kinegen_update_generated(FILES FILE...)
#     The target update-generated: the committed generated/ written from FILES
#     in the targets cpp, c (double) and cpp-standalone (double) (then commit it). GeneratedSync.CommittedCodeEqualsFreshGeneration fails
#     when generated/ differs from what the generator emits.

include(${CMAKE_CURRENT_LIST_DIR}/kinegenRobot.cmake)

function(kinegen_robot_group TARGET GROUP)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR" "FILES;LOOPS" ${ARGN})
  set(manifests "")
  set(stamps "")
  set(generation "")
  set(entries "")
  foreach(file IN LISTS ARG_FILES)
    list(APPEND entries "${file}|")
  endforeach()
  list(LENGTH ARG_LOOPS count)
  math(EXPR remainder "${count} % 3")
  if(NOT remainder EQUAL 0)
    message(FATAL_ERROR "kinegen_robot_group(${TARGET}): LOOPS takes three values per loop (FILE A B)")
  endif()
  while(ARG_LOOPS)
    list(POP_FRONT ARG_LOOPS file a b)
    list(APPEND entries "${file}|${a}|${b}")
  endwhile()
  foreach(entry IN LISTS entries)
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 file)
    get_filename_component(name "${file}" NAME_WE)
    set(chain "")
    list(LENGTH entry fields)
    if(fields EQUAL 3)
      list(GET entry 1 a)
      list(GET entry 2 b)
      set(name ${name}_${a}_to_${b})
      set(chain LOOP ${a} ${b})
    endif()
    file(RELATIVE_PATH source_name ${PROJECT_SOURCE_DIR} "${file}")
    set(robot kinegen_robot_${GROUP}_${name})
    kinegen_add_robot(${robot} "${file}" NAME ${name} OUTPUT_DIR ${ARG_OUTPUT_DIR} SOURCE_NAME ${source_name} ${chain})
    get_target_property(manifest ${robot} KINEGEN_ROBOT_MANIFEST)
    get_target_property(stamp ${robot} KINEGEN_ROBOT_STAMP)
    list(APPEND manifests ${manifest})
    list(APPEND stamps ${stamp})
    list(APPEND generation ${robot}_kinegen_generate)
  endforeach()
  set(registry_dir ${CMAKE_BINARY_DIR}/kinegen_registry/${GROUP})
  set(header ${registry_dir}/kinegen/compiled_robots_${GROUP}.hpp)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DGROUP=${GROUP} -DOUTPUT=${header} "-DMANIFESTS=${manifests}"
            -P ${PROJECT_SOURCE_DIR}/cmake/kinegen_registry_header.cmake
    DEPENDS ${stamps} ${PROJECT_SOURCE_DIR}/cmake/kinegen_registry_header.cmake
    COMMENT "kinegen: the robots of group ${GROUP}"
    VERBATIM)
  add_custom_target(${TARGET}_header DEPENDS ${header})
  add_dependencies(${TARGET}_header ${generation})
  # The include path and codegen directly (not the robots' targets): the main
  # group's library goes into the export set, with no path outside the build.
  add_library(${TARGET} INTERFACE)
  target_include_directories(${TARGET} INTERFACE $<BUILD_INTERFACE:${ARG_OUTPUT_DIR}> $<BUILD_INTERFACE:${registry_dir}>)
  target_link_libraries(${TARGET} INTERFACE kinegen_codegen)
  add_dependencies(${TARGET} ${TARGET}_header)
endfunction()

function(kinegen_update_generated)
  cmake_parse_arguments(ARG "" "" "FILES" ${ARGN})
  add_custom_target(update-generated COMMENT "kinegen: generated/ written from robots/ (commit it)")
  foreach(file IN LISTS ARG_FILES)
    file(RELATIVE_PATH source_name ${PROJECT_SOURCE_DIR} "${file}")
    add_custom_command(TARGET update-generated POST_BUILD
                       COMMAND $<TARGET_FILE:kinegen-gen> ${source_name} --out ${PROJECT_SOURCE_DIR}/generated
                               --target cpp,c,cpp-standalone
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} VERBATIM)
  endforeach()
  add_dependencies(update-generated kinegen-gen)
endfunction()
