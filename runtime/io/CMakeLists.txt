# io: robot files (YAML, URDF via urdfdom), DH extraction, calibrated robot
# files, measurement and configuration CSV, fk / jacobian answers and the export formats.
kinegen_component(io
  SOURCES src/robot_file.cpp src/urdf_file.cpp src/dh_extraction.cpp src/calibrated_file.cpp src/calibrated_urdf.cpp
          src/measurement_file.cpp src/point_file.cpp src/tracker_file.cpp src/csv_reader.cpp src/urdf_origin.cpp
          src/opw_parameters.cpp src/ur_kinematics.cpp src/urdf_text_edit.cpp src/urdf_visuals.cpp src/urdf_writer.cpp
          src/urdf_tree.cpp src/target_pose_file.cpp src/calibrated_tree_urdf.cpp src/batch_file.cpp src/kinematics_output.cpp src/export_formats.cpp
          src/measurement_series.cpp
  DEPENDS kinematics
  PRIVATE fmt::fmt PkgConfig::URDFDOM
  FIND fmt URDFDOM)
# nlohmann-json is header-only: its headers only (kinematics_output.cpp), as in kinematics.
target_include_directories(kinegen_io SYSTEM PRIVATE $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
