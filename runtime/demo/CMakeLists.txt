# demo: the scenario behind `kinegen demo` (the main job), a library of the CLI
# linked into kinegen-vision: the TA-40 pipeline on the simulated site: a sequence of
# stage calls (src/*_stages.cpp) and a report writer (src/report.cpp).
kinegen_component(demo NO_INSTALL
  SOURCES src/demo.cpp src/world.cpp src/calibration_stages.cpp src/self_calibration.cpp src/vision_stages.cpp src/reach_stages.cpp
          src/report.cpp
  DEPENDS registry calibration sim pipelines report view
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
