find_package(orocos_kdl REQUIRED)
# kdl_parser's CMake package drags in ROS 2's ament machinery; the library and
# header are all the tests need.
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
add_library(kinegen_kdl_reference kdl_chain.cpp)
target_include_directories(kinegen_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinegen_kdl_reference PUBLIC kinegen_core ${orocos_kdl_LIBRARIES} PRIVATE ${KDL_PARSER_LIBRARY} PkgConfig::URDFDOM)
