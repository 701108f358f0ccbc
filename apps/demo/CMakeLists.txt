# demo: the main job, the TA-40 pipeline on the simulated site: a sequence of
# stage calls and a report writer.
kinegen_component(demo
  SOURCES src/demo.cpp
  DEPENDS registry calibration sim pipelines
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
