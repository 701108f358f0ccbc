# One component = one folder runtime/<name>/ (or apps/<name>/) with
# include/kinegen/<name>/*.hpp and src/*.cpp, one CMake target kinegen_<name>
# (alias kinegen::<name>), and the components it may use named in DEPENDS.
#
#   kinegen_component(NAME [INTERFACE] [NO_INSTALL] [SOURCES ...] [DEPENDS comp ...]
#                     [PUBLIC lib ...] [PRIVATE lib ...] [FIND package ...])
#
# DEPENDS are other components (linked PUBLIC): the only ones whose headers
# this component may include. tests/architecture checks that the includes keep
# to this graph and that the graph has no cycle (docs/architecture.md).
# FIND names the external packages an installed kinegen::NAME needs found
# (kinegenConfig.cmake finds them for the components a project asks for).
# Every component but NO_INSTALL ones is installed: its headers under
# include/kinegen/NAME/, its library, and an export file kinegen_NAMETargets.cmake.

function(kinegen_component NAME)
  cmake_parse_arguments(ARG "INTERFACE;NO_INSTALL" "" "SOURCES;DEPENDS;PUBLIC;PRIVATE;FIND" ${ARGN})
  set(target kinegen_${NAME})
  set(deps "")
  foreach(d IN LISTS ARG_DEPENDS)
    list(APPEND deps kinegen_${d})
  endforeach()
  if(ARG_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${deps} ${ARG_PUBLIC})
  else()
    add_library(${target} ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${deps} ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  add_library(kinegen::${NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${NAME})
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} EXPORT kinegen_${NAME}Targets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(EXPORT kinegen_${NAME}Targets NAMESPACE kinegen:: DESTINATION ${KINEGEN_INSTALL_CMAKEDIR})
    # The same package for the build tree (build/package: `kinegen check FILE` uses it).
    export(EXPORT kinegen_${NAME}Targets NAMESPACE kinegen:: FILE ${CMAKE_BINARY_DIR}/package/kinegen_${NAME}Targets.cmake)
    set_property(GLOBAL APPEND PROPERTY KINEGEN_INSTALLED_COMPONENTS ${NAME})
  endif()
  set_property(GLOBAL APPEND PROPERTY KINEGEN_COMPONENTS ${NAME})
  set_property(GLOBAL PROPERTY KINEGEN_COMPONENT_DIR_${NAME} ${CMAKE_CURRENT_SOURCE_DIR})
  set_property(GLOBAL PROPERTY KINEGEN_COMPONENT_DEPENDS_${NAME} "${ARG_DEPENDS}")
  set_property(GLOBAL PROPERTY KINEGEN_COMPONENT_FIND_${NAME} "${ARG_FIND}")
endfunction()

# The package description kinegenConfig.cmake reads: for each installed
# component, the components it depends on and the packages it needs found.
function(kinegen_write_package_components FILE)
  get_property(components GLOBAL PROPERTY KINEGEN_INSTALLED_COMPONENTS)
  set(text "# Written by kinegen's build (cmake/KinegenComponent.cmake).\nset(kinegen_COMPONENTS \"${components}\")\n")
  foreach(c IN LISTS components)
    get_property(deps GLOBAL PROPERTY KINEGEN_COMPONENT_DEPENDS_${c})
    get_property(find GLOBAL PROPERTY KINEGEN_COMPONENT_FIND_${c})
    string(APPEND text "set(kinegen_${c}_DEPENDS \"${deps}\")\nset(kinegen_${c}_FIND \"${find}\")\n")
  endforeach()
  file(WRITE ${FILE} "${text}")
endfunction()

# Writes the component graph (names, folders, declared dependencies) for the
# architecture test.
function(kinegen_write_component_graph FILE)
  get_property(components GLOBAL PROPERTY KINEGEN_COMPONENTS)
  set(text "set(KINEGEN_COMPONENTS \"${components}\")\n")
  foreach(c IN LISTS components)
    get_property(dir GLOBAL PROPERTY KINEGEN_COMPONENT_DIR_${c})
    get_property(deps GLOBAL PROPERTY KINEGEN_COMPONENT_DEPENDS_${c})
    string(APPEND text "set(KINEGEN_DIR_${c} \"${dir}\")\nset(KINEGEN_DEPENDS_${c} \"${deps}\")\n")
  endforeach()
  file(WRITE ${FILE} "${text}")
endfunction()
