# view: the 3D page of a chain (kinegen view). The page's script (web/src) and
# three.js, pinned by web/package-lock.json, are bundled by esbuild into one
# script at build time and compiled into the library (viewer_bundle.cpp), so
# the page works offline and the installed kinegen needs no Node.js.
set(web ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(bundle_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
# AUTO (the default) decides at every configure: a build first configured
# without npm (the main job's) bundles the page once npm is installed (tools/test.sh).
set(KINEGEN_BUILD_VIEW AUTO CACHE STRING "Bundle the 3D page's script: ON, OFF or AUTO (when npm and node are found; needs the npm registry at build time)")
find_program(KINEGEN_NPM npm)
find_program(KINEGEN_NODE node)
if(KINEGEN_BUILD_VIEW STREQUAL "AUTO")
  if(KINEGEN_NPM AND KINEGEN_NODE)
    set(bundled ON)
  else()
    set(bundled OFF)
    message(STATUS "kinegen: npm or node not found: kinegen view is left out (Debian: nodejs npm)")
  endif()
else()
  set(bundled ${KINEGEN_BUILD_VIEW})
endif()
set_property(GLOBAL PROPERTY KINEGEN_VIEW_BUNDLED ${bundled})
if(bundled)
  set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/web)
  file(GLOB view_scripts CONFIGURE_DEPENDS ${web}/src/*.js)
  add_custom_command(
    OUTPUT ${npm_dir}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E make_directory ${npm_dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${web}/package.json ${web}/package-lock.json ${npm_dir}
    COMMAND ${KINEGEN_NPM} ci --no-audit --no-fund --loglevel=error --prefix ${npm_dir}
    DEPENDS ${web}/package.json ${web}/package-lock.json
    COMMENT "kinegen: npm ci (three.js and esbuild for the 3D page)"
    VERBATIM)
  add_custom_command(
    OUTPUT ${npm_dir}/viewer.js
    COMMAND ${KINEGEN_NODE} ${web}/bundle.cjs ${npm_dir}/node_modules ${npm_dir}/viewer.js
    DEPENDS ${npm_dir}/node_modules/.package-lock.json ${view_scripts} ${web}/bundle.cjs
    COMMENT "kinegen: bundling the 3D page's script (esbuild)"
    VERBATIM)
  add_custom_command(
    OUTPUT ${bundle_cpp}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${npm_dir}/viewer.js -DOUTPUT=${bundle_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_bundle.cmake
    DEPENDS ${npm_dir}/viewer.js ${CMAKE_CURRENT_SOURCE_DIR}/embed_bundle.cmake
    VERBATIM)
else()
  file(WRITE ${bundle_cpp}.in "#include <string>\nnamespace kinegen::view {\nconst std::string& viewer_bundle() { static const std::string none; return none; }\n}\n")
  configure_file(${bundle_cpp}.in ${bundle_cpp} COPYONLY)
endif()

kinegen_component(view
  SOURCES src/page.cpp src/scene_json.cpp src/scene.cpp src/meshes.cpp ${bundle_cpp}
  DEPENDS generator ik
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  FIND fmt nlohmann_json)
