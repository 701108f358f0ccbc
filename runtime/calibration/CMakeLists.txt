# calibration: simulated campaigns, the identification solve (Ceres), pose planning.
kinegen_component(calibration
  SOURCES src/campaign.cpp src/calibrate.cpp src/planning.cpp src/sensor_frames.cpp src/sensor_frame_file.cpp src/iso9283.cpp src/joint_terms.cpp src/offset_terms.cpp src/arm_problem.cpp
          src/pose_weights.cpp src/fixed_points.cpp src/point_checks.cpp src/relevance.cpp src/camera_arm.cpp src/camera_features.cpp
          src/camera_fit_check.cpp src/options.cpp src/loop.cpp src/tree.cpp src/tree_files.cpp src/calibrated_output.cpp src/loop_cameras.cpp src/loop_views.cpp src/tool_points.cpp src/tool_point_file.cpp src/cross_validation.cpp
  DEPENDS io identification registry
  PRIVATE Ceres::ceres
  FIND Ceres)
