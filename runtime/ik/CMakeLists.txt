# ik: inverse kinematics through the Robot interface (the generated closed form,
# the run-time closed forms on the same solvers, FreeJointIk for 7-joint arms,
# numeric search), every 2 pi turn, the solution chooser, refinement on a
# calibrated arm, and the IK check (kinegen check).
kinegen_component(ik
  SOURCES src/ik.cpp src/ik_solver.cpp src/solution_tools.cpp src/turns.cpp src/check_ik.cpp
          src/closed_form.cpp src/free_joint.cpp src/options.cpp
  DEPENDS kinematics registry)
