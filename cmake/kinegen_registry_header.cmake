# Writes <kinegen/compiled_robots_GROUP.hpp> (cmake -P, at build time) from the
# generator's manifests of the group's robots: the struct names are the
# generator's (manifest robot.struct), not derived again here. The file is
# rewritten only when its text changes, so what includes it rebuilds only then.
#   cmake -DGROUP=main -DOUTPUT=.../compiled_robots_main.hpp "-DMANIFESTS=a/manifest.json;..." -P this file
set(includes "")
set(entries "")
set(types "")
foreach(manifest IN LISTS MANIFESTS)
  file(READ "${manifest}" json)
  string(JSON name GET "${json}" robot name)
  string(JSON struct GET "${json}" robot struct)
  string(APPEND includes "#include \"${name}/${name}.hpp\"\n")
  string(APPEND entries " X(::${struct})")
  if(types)
    string(APPEND types ", ")
  endif()
  string(APPEND types "::${struct}")
endforeach()
set(text "// The robots compiled into this build (group ${GROUP}). Written by cmake/kinegen_registry_header.cmake.
#pragma once

${includes}
// Expands X(kinegen::generated::Struct) once per compiled-in robot.
#define KINEGEN_FOR_EACH_ROBOT_${GROUP}(X)${entries}
// The same robots as a comma-separated type list.
#define KINEGEN_ROBOT_TYPES_${GROUP} ${types}
")
set(old "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
