# kinematics: the numeric reference, the Robot interface (numeric and generated
# back ends), the generated-vs-numeric check, and structure analysis for IK.
kinegen_component(kinematics
  SOURCES src/numeric_reference.cpp src/numeric_robot.cpp src/check.cpp src/spherical_wrist.cpp src/closed_form_structure.cpp src/nominal_structure.cpp src/joint_terms.cpp src/joint_terms_robot.cpp
  DEPENDS core)
