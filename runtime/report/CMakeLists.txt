# report: HTML reports with plots drawn by gnuplot (Debian gnuplot-nox): the
# plotting helper the demo's report uses too, and the calibration report.
kinegen_component(report
  SOURCES src/plot.cpp src/report_parts.cpp src/calibration_report.cpp src/camera_report.cpp src/calibration_result.cpp src/calibration_modes.cpp src/loop_result.cpp src/tree_result.cpp src/tree_pipeline.cpp src/tree_report.cpp src/loop_report.cpp src/plan_json.cpp src/parameter_table.cpp
          src/measurement_runs.cpp src/point_run.cpp src/validation.cpp src/validation_runs.cpp src/simulation.cpp src/tree_simulation.cpp src/plans.cpp src/cross_validation.cpp
  DEPENDS calibration view
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  FIND fmt nlohmann_json)
