# Robot registration.
#
#   kinegen_add_robot(NAME FILE [OUTPUT_DIR DIR] [GROUP GROUP])
#     DIR/NAME/NAME.hpp, NAME.mjs (JavaScript frames) and manifest.json from the robot file. With an
#     OUTPUT_DIR (in the build tree) they are generated at build time, again when
#     the robot file, a template or the generator changes. Without one the
#     committed generated/ is compiled as it is: no build writes into the source
#     tree or needs the generator for it. The target update-generated writes it
#     from robots/ (then commit it); the test GeneratedSync.CommittedCodeEqualsFreshGeneration
#     fails when it is stale. A robot file without committed code is generated
#     into the build tree.
#   kinegen_robot_registry(TARGET [GROUP GROUP])
#     An interface library that puts the group's generated headers on the include
#     path and provides <kinegen/compiled_robots_GROUP.hpp> with
#     KINEGEN_FOR_EACH_ROBOT_GROUP(X), one X(kinegen::generated::Struct) per robot,
#     and KINEGEN_ROBOT_TYPES_GROUP, the same structs as a type list.

set(KINEGEN_GENERATED_DIR ${PROJECT_SOURCE_DIR}/generated)

function(kinegen_struct_name robot_name out_var)
  string(REPLACE "_" ";" pieces "${robot_name}")
  set(result "")
  foreach(piece IN LISTS pieces)
    string(SUBSTRING "${piece}" 0 1 first)
    string(SUBSTRING "${piece}" 1 -1 rest)
    string(TOUPPER "${first}" first)
    string(APPEND result "${first}${rest}")
  endforeach()
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

function(kinegen_add_robot NAME FILE)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR;GROUP" "" ${ARGN})
  if(NOT ARG_GROUP)
    set(ARG_GROUP main)
  endif()
  get_filename_component(file_abs ${FILE} ABSOLUTE)
  file(RELATIVE_PATH source_name ${PROJECT_SOURCE_DIR} ${file_abs})
  set(generate_command $<TARGET_FILE:kinegen-gen> ${source_name} --out)
  if(NOT ARG_OUTPUT_DIR)
    # The committed code, and the explicit step that rewrites it.
    if(NOT TARGET update-generated)
      add_custom_target(update-generated COMMENT "kinegen: generated/ written from robots/ (commit it)")
    endif()
    add_custom_command(TARGET update-generated POST_BUILD COMMAND ${generate_command} ${KINEGEN_GENERATED_DIR}
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} VERBATIM)
    add_dependencies(update-generated kinegen-gen)
    if(EXISTS ${KINEGEN_GENERATED_DIR}/${NAME}/${NAME}.hpp)
      set_property(GLOBAL APPEND PROPERTY KINEGEN_ROBOTS_${ARG_GROUP} ${NAME})
      set_property(GLOBAL PROPERTY KINEGEN_ROBOT_DIR_${ARG_GROUP} ${KINEGEN_GENERATED_DIR})
      return()
    endif()
    message(WARNING "kinegen: ${source_name} has no code in generated/: it is generated into the build tree; "
                    "run `cmake --build build --target update-generated` and commit generated/")
    set(ARG_OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated_new)
    set_property(GLOBAL APPEND PROPERTY KINEGEN_NEW_ROBOT_DIRS_${ARG_GROUP} ${ARG_OUTPUT_DIR})
  endif()
  set(stamp ${CMAKE_BINARY_DIR}/kinegen_stamps/${ARG_GROUP}_${NAME}.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    BYPRODUCTS ${ARG_OUTPUT_DIR}/${NAME}/${NAME}.hpp ${ARG_OUTPUT_DIR}/${NAME}/${NAME}.mjs ${ARG_OUTPUT_DIR}/${NAME}/manifest.json
    COMMAND ${generate_command} ${ARG_OUTPUT_DIR}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS kinegen-gen ${file_abs}
    COMMENT "kinegen: generating ${NAME} from ${source_name}"
    VERBATIM)
  add_custom_target(kinegen_generate_${ARG_GROUP}_${NAME} DEPENDS ${stamp})
  set_property(GLOBAL APPEND PROPERTY KINEGEN_ROBOTS_${ARG_GROUP} ${NAME})
  set_property(GLOBAL APPEND PROPERTY KINEGEN_GENERATED_TARGETS_${ARG_GROUP} kinegen_generate_${ARG_GROUP}_${NAME})
  if(NOT ARG_OUTPUT_DIR STREQUAL "${CMAKE_BINARY_DIR}/generated_new")
    set_property(GLOBAL PROPERTY KINEGEN_ROBOT_DIR_${ARG_GROUP} ${ARG_OUTPUT_DIR})
  endif()
endfunction()

function(kinegen_robot_registry TARGET)
  cmake_parse_arguments(ARG "" "GROUP" "" ${ARGN})
  if(NOT ARG_GROUP)
    set(ARG_GROUP main)
  endif()
  get_property(robots GLOBAL PROPERTY KINEGEN_ROBOTS_${ARG_GROUP})
  get_property(robot_dir GLOBAL PROPERTY KINEGEN_ROBOT_DIR_${ARG_GROUP})
  get_property(new_dirs GLOBAL PROPERTY KINEGEN_NEW_ROBOT_DIRS_${ARG_GROUP})
  list(REMOVE_DUPLICATES new_dirs)
  get_property(generation GLOBAL PROPERTY KINEGEN_GENERATED_TARGETS_${ARG_GROUP})
  set(includes "")
  set(entries "")
  set(types "")
  foreach(robot IN LISTS robots)
    kinegen_struct_name(${robot} struct)
    string(APPEND includes "#include \"${robot}/${robot}.hpp\"\n")
    string(APPEND entries " X(::kinegen::generated::${struct})")
    if(types)
      string(APPEND types ", ")
    endif()
    string(APPEND types "::kinegen::generated::${struct}")
  endforeach()
  set(registry_dir ${CMAKE_BINARY_DIR}/kinegen_registry/${ARG_GROUP})
  file(CONFIGURE OUTPUT ${registry_dir}/kinegen/compiled_robots_${ARG_GROUP}.hpp CONTENT
"// The robots compiled into this build (group ${ARG_GROUP}). Generated by CMake.
#pragma once

${includes}
// Expands X(kinegen::generated::Struct) once per compiled-in robot.
#define KINEGEN_FOR_EACH_ROBOT_${ARG_GROUP}(X)${entries}
// The same robots as a comma-separated type list.
#define KINEGEN_ROBOT_TYPES_${ARG_GROUP} ${types}
")
  add_library(${TARGET} INTERFACE)
  target_include_directories(${TARGET} INTERFACE $<BUILD_INTERFACE:${robot_dir}> $<BUILD_INTERFACE:${registry_dir}>)
  foreach(dir IN LISTS new_dirs)
    target_include_directories(${TARGET} INTERFACE $<BUILD_INTERFACE:${dir}>)
  endforeach()
  target_link_libraries(${TARGET} INTERFACE kinegen_codegen)
  foreach(target IN LISTS generation)  # code generated at build time (none for the committed robots)
    add_dependencies(${TARGET} ${target})
  endforeach()
endfunction()
