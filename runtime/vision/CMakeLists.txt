# vision: cameras and camera files, camera / stereo / hand-eye calibration,
# SIFT + Hough + RANSAC correspondence, triangulation. Takes camera poses, not a Robot.
kinegen_component(vision
  SOURCES src/camera.cpp src/camera_calibration.cpp src/correspondence.cpp src/triangulation.cpp src/image_file.cpp
  DEPENDS core
  PUBLIC ${OpenCV_LIBS}
  PRIVATE fmt::fmt Ceres::ceres
  FIND OpenCV fmt Ceres)
target_include_directories(kinegen_vision SYSTEM PUBLIC $<BUILD_INTERFACE:${OpenCV_INCLUDE_DIRS}>)
