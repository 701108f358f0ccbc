# kinegen_model: the chain model, the robot-file parser and the numeric reference.
add_library(kinegen_model
  src/chain_model.cpp
  src/robot_file.cpp
  src/urdf_file.cpp
  src/dh_extraction.cpp
  src/numeric_reference.cpp
  src/identifiability.cpp
  src/error_model.cpp
  src/spherical_wrist.cpp)
target_include_directories(kinegen_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kinegen_model PUBLIC Eigen3::Eigen PRIVATE yaml-cpp fmt::fmt PkgConfig::URDFDOM)
set_target_properties(kinegen_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

# kinegen_support: what generated code includes (pose, batch type, joint trigonometry).
add_library(kinegen_support INTERFACE)
target_include_directories(kinegen_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kinegen_support INTERFACE Eigen3::Eigen PkgConfig::SLEEF)

# kinegen_runtime: robots chosen at run time (compiled-in generated code or the numeric reference).
# Defined from the top level once the robot registry exists.
function(kinegen_add_runtime_library)
  add_library(kinegen_runtime
    ${PROJECT_SOURCE_DIR}/runtime/src/robot.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/check.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/calibration.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/ik.cpp)
  target_link_libraries(kinegen_runtime PUBLIC kinegen_model PRIVATE kinegen_robots Ceres::ceres)
endfunction()

# kinegen_vision: cameras, the simulated scene, calibration, correspondence, triangulation.
function(kinegen_add_vision_library)
  add_library(kinegen_vision
    ${PROJECT_SOURCE_DIR}/runtime/src/vision/camera.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/vision/scene.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/vision/correspondence.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/vision/camera_calibration.cpp
    ${PROJECT_SOURCE_DIR}/runtime/src/vision/triangulation.cpp)
  target_include_directories(kinegen_vision PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(kinegen_vision PUBLIC kinegen_runtime ${OpenCV_LIBS} PRIVATE yaml-cpp fmt::fmt Ceres::ceres)
endfunction()

# kinegen_demo: the main job (docs/demo.md), the end-to-end TA-40 pipeline on the simulated scene.
function(kinegen_add_demo_library)
  add_library(kinegen_demo ${PROJECT_SOURCE_DIR}/runtime/src/demo/demo.cpp)
  target_link_libraries(kinegen_demo PUBLIC kinegen_vision nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
endfunction()
