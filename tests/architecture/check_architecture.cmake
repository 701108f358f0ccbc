# The architecture as a test (cmake -P; docs/architecture.md):
#   1. the component graph (kinegen_component DEPENDS) has no cycle;
#   2. a component's files include only its own headers and those of the
#      components it depends on, directly or through others (never upward);
#   3. every file outside generated/ and tests/ is under 500 lines (function
#      lengths: check_function_lengths.py, with a C++ parser);
#   4. no library or app code names a robot of robots/ in a string: behaviour
#      comes from the robot file (the demo's default robot aside);
#   5. an entry header (kinegen/TASK.hpp) is included only where its component
#      may be used, and no installed header includes an internal one
#      (include/kinegen/<component>/internal/, never installed).
# Usage: cmake -DGRAPH=<build>/kinegen_components.cmake -DSOURCE=<source dir> -P check_architecture.cmake
cmake_minimum_required(VERSION 3.22)
include(${GRAPH})
set(failures "")
# Known oversized files, to be split (none today;
# an entry here is a debt the architecture document names).
set(KNOWN_OVERSIZED "")

# Transitive dependencies, with a cycle check (depth-first, marks on the path).
function(closure component path out)
  if(component IN_LIST path)
    list(APPEND path ${component})
    list(JOIN path " -> " cycle)
    message(FATAL_ERROR "component dependency cycle: ${cycle}")
  endif()
  list(APPEND path ${component})
  set(result "")
  foreach(d IN LISTS KINEGEN_${component}_DEPENDS)
    if(NOT d IN_LIST KINEGEN_COMPONENTS)
      message(FATAL_ERROR "component '${component}' depends on '${d}', which is not a component")
    endif()
    closure(${d} "${path}" sub)
    list(APPEND result ${d} ${sub})
  endforeach()
  list(REMOVE_DUPLICATES result)
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# The internal headers (include/kinegen/<component>/internal/, not installed).
set(internal_headers "")
foreach(c IN LISTS KINEGEN_COMPONENTS)
  file(GLOB_RECURSE internal RELATIVE ${KINEGEN_${c}_DIR}/include ${KINEGEN_${c}_DIR}/include/kinegen/*/internal/*.hpp)
  list(APPEND internal_headers ${internal})
endforeach()

set(checked_files 0)
foreach(c IN LISTS KINEGEN_COMPONENTS)
  closure(${c} "" allowed)
  list(APPEND allowed ${c})
  file(GLOB_RECURSE files ${KINEGEN_${c}_DIR}/*.hpp ${KINEGEN_${c}_DIR}/*.cpp ${KINEGEN_${c}_DIR}/*.in)
  foreach(f IN LISTS files)
    math(EXPR checked_files "${checked_files} + 1")
    file(RELATIVE_PATH rel ${SOURCE} ${f})
    file(STRINGS ${f} includes REGEX "^#include [\"<]kinegen/[a-z_]+[/.]")
    foreach(line IN LISTS includes)
      if(line MATCHES "^#include [\"<]kinegen/([a-z_]+)/")
        set(used ${CMAKE_MATCH_1})
        if(NOT used IN_LIST allowed)
          list(APPEND failures "${rel}: component '${c}' includes kinegen/${used}/, which it does not depend on (allowed: ${allowed})")
        endif()
        string(REGEX REPLACE "^#include [\"<](kinegen/[^\">]+)[\">].*" "\\1" header "${line}")
        if(header IN_LIST internal_headers AND rel MATCHES "/include/kinegen/" AND NOT rel MATCHES "/internal/")
          list(APPEND failures "${rel}: an installed header includes ${header}, which is internal (not installed)")
        endif()
      elseif(line MATCHES "^#include [\"<]kinegen/([a-z_]+)\\.hpp")
        # An entry header: in the include/ of the component that owns it, which must be allowed
        set(owner "")
        foreach(d IN LISTS KINEGEN_COMPONENTS)
          if(EXISTS ${KINEGEN_${d}_DIR}/include/kinegen/${CMAKE_MATCH_1}.hpp)
            set(owner ${d})
          endif()
        endforeach()
        # (none: a header the build writes, e.g. kinegen/compiled_robots_main.hpp)
        if(owner AND NOT owner IN_LIST allowed)
          list(APPEND failures "${rel}: component '${c}' includes the entry header kinegen/${CMAKE_MATCH_1}.hpp of '${owner}', which it does not depend on (allowed: ${allowed})")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

# Sizes: files (functions: Architecture.FunctionLengths).
file(GLOB_RECURSE sources ${SOURCE}/runtime/*.[ch]pp ${SOURCE}/generator/*.[ch]pp ${SOURCE}/apps/*.[ch]pp
     ${SOURCE}/bench/*.[ch]pp ${SOURCE}/python/*.[ch]pp ${SOURCE}/templates/*.mustache ${SOURCE}/cmake/*.cmake ${SOURCE}/tools/*.sh)
foreach(f IN LISTS sources)
  file(RELATIVE_PATH rel ${SOURCE} ${f})
  file(STRINGS ${f} lines)
  list(LENGTH lines count)
  if(count GREATER_EQUAL 500 AND NOT rel IN_LIST KNOWN_OVERSIZED)
    list(APPEND failures "${rel}: ${count} lines (files stay under 500)")
  endif()
endforeach()

# Robot names: every robots/<name>.* file's name, quoted, in library or app code.
file(GLOB robot_files ${SOURCE}/robots/*)
file(GLOB_RECURSE code ${SOURCE}/runtime/*.[ch]pp ${SOURCE}/generator/*.[ch]pp ${SOURCE}/apps/*.[ch]pp ${SOURCE}/python/*.[ch]pp)
foreach(r IN LISTS robot_files)
  get_filename_component(robot ${r} NAME_WE)
  foreach(f IN LISTS code)
    file(STRINGS ${f} hits REGEX "\"${robot}\"")
    file(RELATIVE_PATH rel ${SOURCE} ${f})
    foreach(hit IN LISTS hits)
      if(hit MATCHES "^[ \t]*//")
        continue()
      endif()
      # The demo's scene is built for the TA-40: its default robot is data too.
      if(rel STREQUAL "runtime/demo/include/kinegen/demo/demo.hpp" AND hit MATCHES "std::string robot = ")
        continue()
      endif()
      list(APPEND failures "${rel}: names robot '${robot}' in code: behaviour must come from the robot file")
    endforeach()
  endforeach()
endforeach()

list(LENGTH KINEGEN_COMPONENTS components)
if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "architecture check failed:\n  ${text}")
endif()
message(STATUS "architecture: ${components} components, ${checked_files} component files, includes follow the graph, sizes and names ok")
