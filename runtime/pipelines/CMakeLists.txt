# pipelines: workflows joining the arm and its cameras (locate, reach), shared by the CLI and the demo.
kinegen_component(pipelines SOURCES src/stereo_arm.cpp src/multiview.cpp DEPENDS vision ik PRIVATE fmt::fmt FIND fmt)
