# Installing kinegen: components (headers, libraries, one export file each,
# from kinegen_component), the CLI and the generator, the CMake package
# (kinegenConfig.cmake, version, components, kinegen_add_robot), docs, and a
# Debian package through CPack (`cpack -G DEB` in the build directory).
include(CMakePackageConfigHelpers)

install(TARGETS kinegen-gen kinegen EXPORT kinegenTools RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The CLI's helper executables, which `kinegen` runs from ../libexec/kinegen.
install(TARGETS kinegen-calibration kinegen-vision kinegen-generate RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/kinegen)
install(EXPORT kinegenTools NAMESPACE kinegen:: DESTINATION ${KINEGEN_INSTALL_CMAKEDIR})
export(EXPORT kinegenTools NAMESPACE kinegen:: FILE ${CMAKE_BINARY_DIR}/package/kinegenTools.cmake)
configure_file(${PROJECT_SOURCE_DIR}/cmake/kinegenRobot.cmake ${CMAKE_BINARY_DIR}/package/kinegenRobot.cmake COPYONLY)

kinegen_write_components(${CMAKE_BINARY_DIR}/package/kinegenComponents.cmake kinegen KINEGEN_INSTALLED_COMPONENTS
                         DEPENDS FIND)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/kinegenConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/package/kinegenConfig.cmake
                              INSTALL_DESTINATION ${KINEGEN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/kinegenConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/kinegenConfig.cmake ${CMAKE_BINARY_DIR}/package/kinegenConfigVersion.cmake
              ${CMAKE_BINARY_DIR}/package/kinegenComponents.cmake ${PROJECT_SOURCE_DIR}/cmake/kinegenRobot.cmake
        DESTINATION ${KINEGEN_INSTALL_CMAKEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kinegen/templates)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kinegen/robots)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The Debian package: the CLI, headers, static libraries and the CMake
# package in /usr. Depends: the -dev packages a project that finds kinegen
# needs (headers and CMake files of what the components use), plus the shared
# libraries the executables load (dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME kinegen)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "kinegen developers <kinegen@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Generated, verified kinematics and calibration for serial robot arms")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libeigen3-dev (>= 3.4), libyaml-cpp-dev, libsleef-dev, libfmt-dev, nlohmann-json3-dev, liburdfdom-dev, libtinyxml2-dev, libginac-dev, libceres-dev, libopencv-dev, pkg-config, cmake (>= 3.22), g++, gnuplot-nox")
include(CPack)
