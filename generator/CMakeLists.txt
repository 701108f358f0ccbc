# generator: symbolic derivation (GiNaC) and emission through templates/.
file(GLOB KINEGEN_TEMPLATES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*.mustache)
set(KINEGEN_TEMPLATE_ENTRIES "")
foreach(template_file IN LISTS KINEGEN_TEMPLATES)
  file(READ ${template_file} template_body)
  get_filename_component(template_name ${template_file} NAME)
  string(REGEX REPLACE "\\.mustache$" "" template_name "${template_name}")
  string(APPEND KINEGEN_TEMPLATE_ENTRIES
         "      {\"${template_name}\", R\"kinegen_template(${template_body})kinegen_template\"},\n")
endforeach()
# Editing a template re-runs this embedding, which rebuilds the generator and so regenerates every robot.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${KINEGEN_TEMPLATES})
configure_file(src/templates.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/templates.cpp @ONLY)

kinegen_component(generator
  SOURCES src/program.cpp src/printer.cpp src/targets.cpp src/algebra.cpp src/derive.cpp src/derive_joint_terms.cpp src/derive_ik.cpp src/derive_closed_form.cpp
          src/emit.cpp src/emit_helpers.cpp src/emit_closed_form.cpp src/emit_ik_data.cpp src/emit_js.cpp src/emit_c.cpp src/c_dialect.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/templates.cpp
  DEPENDS io identification
  PUBLIC PkgConfig::GINAC
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  FIND GINAC fmt nlohmann_json)

add_executable(kinegen-gen src/tool_main.cpp)
# The name kinegen_add_robot uses (cmake/kinegenRobot.cmake), as the installed package exports it.
add_executable(kinegen::kinegen-gen ALIAS kinegen-gen)
target_link_libraries(kinegen-gen PRIVATE kinegen_generator)
