# ik: inverse kinematics through the Robot interface (generated closed form,
# run-time spherical-wrist solver, numeric search), the solution chooser, refinement.
kinegen_component(ik
  SOURCES src/ik.cpp src/solution_tools.cpp src/turns.cpp src/check_ik.cpp
          src/closed_form.cpp src/free_joint.cpp
  DEPENDS kinematics)
