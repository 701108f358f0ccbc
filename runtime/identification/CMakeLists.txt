# identification: which error parameters a measurement identifies (rules and
# rank analysis), the identification matrix and observability indices, what
# `kinegen model` says of them, and a calibration's joint offsets.
kinegen_component(identification SOURCES src/identifiability.cpp src/point_identifiability.cpp src/free_frames.cpp
                   src/camera_identifiability.cpp src/column_basis.cpp src/parameter_levels.cpp src/lost_parameters.cpp
                   src/model_report.cpp src/joint_offsets.cpp
                   DEPENDS kinematics PRIVATE fmt::fmt FIND fmt)
# nlohmann-json is header-only: its headers only (model_report.cpp), as in kinematics.
target_include_directories(kinegen_identification SYSTEM PRIVATE
                           $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
