# pipelines: workflows joining the arm and its cameras (locate, reach, the arm's calibration from its own cameras),
# shared by the CLI and the demo.
kinegen_component(pipelines SOURCES src/stereo_arm.cpp src/multiview.cpp src/arm_cameras.cpp src/arm_features.cpp src/camera_checks.cpp DEPENDS vision ik calibration
                  PRIVATE fmt::fmt FIND fmt)
