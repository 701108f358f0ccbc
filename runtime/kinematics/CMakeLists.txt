# kinematics: the numeric reference, the Robot interface (numeric and generated
# back ends), the generated-vs-numeric check, and structure analysis for IK.
kinegen_component(kinematics
  SOURCES src/numeric_reference.cpp src/numeric_robot.cpp src/check.cpp src/spherical_wrist.cpp src/closed_form_structure.cpp src/nominal_structure.cpp src/joint_terms.cpp src/joint_terms_robot.cpp
          src/check_report.cpp
  DEPENDS core)
# nlohmann-json is header-only and used in check_report.cpp alone: its headers
# only, so that an installed (or build-tree) kinegen::kinematics has no package to find.
target_include_directories(kinegen_kinematics SYSTEM PRIVATE
                           $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
