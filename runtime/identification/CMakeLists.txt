# identification: which error parameters a measurement identifies (rules and
# rank analysis), the identification matrix and observability indices.
kinegen_component(identification SOURCES src/identifiability.cpp src/point_identifiability.cpp src/free_frames.cpp
                   src/camera_identifiability.cpp src/column_basis.cpp src/parameter_levels.cpp src/lost_parameters.cpp DEPENDS kinematics)
