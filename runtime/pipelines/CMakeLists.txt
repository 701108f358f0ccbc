# pipelines: workflows joining the arm and its cameras (locate, reach, the arm's calibration from its own cameras),
# shared by the CLI and the demo.
kinegen_component(pipelines SOURCES src/stereo_arm.cpp src/multiview.cpp src/arm_cameras.cpp src/arm_features.cpp src/camera_checks.cpp src/vision_results.cpp DEPENDS vision ik calibration
                  PRIVATE fmt::fmt FIND fmt)
# nlohmann-json is header-only: its headers only (vision_results.cpp), as in kinematics.
target_include_directories(kinegen_pipelines SYSTEM PRIVATE $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
