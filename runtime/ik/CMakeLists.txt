# ik: inverse kinematics through the Robot interface (the generated closed form,
# the run-time closed forms on the same solvers, FreeJointIk for 7-joint arms,
# numeric search), every 2 pi turn, the solution chooser, refinement on a
# calibrated arm, the IK check (kinegen check) and an IK answer as JSON or text.
kinegen_component(ik
  SOURCES src/ik.cpp src/ik_solver.cpp src/solution_tools.cpp src/turns.cpp src/check_ik.cpp
          src/closed_form.cpp src/free_joint.cpp src/options.cpp src/ik_output.cpp
  DEPENDS kinematics registry
  PRIVATE fmt::fmt
  FIND fmt)
# nlohmann-json is header-only: its headers only (ik_output.cpp), as in kinematics.
target_include_directories(kinegen_ik SYSTEM PRIVATE $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
