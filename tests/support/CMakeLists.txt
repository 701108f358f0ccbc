find_package(orocos_kdl REQUIRED)
add_library(kinegen_kdl_reference kdl_chain.cpp)
target_include_directories(kinegen_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinegen_kdl_reference PUBLIC kinegen_model ${orocos_kdl_LIBRARIES})
