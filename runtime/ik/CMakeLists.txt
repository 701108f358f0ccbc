# ik: inverse kinematics through the Robot interface (generated closed form,
# run-time spherical-wrist solver, numeric search), the solution chooser, refinement.
kinegen_component(ik SOURCES src/ik.cpp DEPENDS kinematics)
