# Installing kinegen: components (headers, libraries, one export file each,
# from kinegen_component), the CLI and the generator, the CMake package
# (kinegenConfig.cmake, version, components, kinegen_add_robot), docs, and a
# Debian package through CPack (`cpack -G DEB` in the build directory).
include(CMakePackageConfigHelpers)

# Three Debian packages (CPack components), as Debian splits a library:
#   kinegen          (runtime) the CLI, its helpers, the templates and robots it reads, the docs;
#   libkinegen-dev   (dev)     headers, static libraries, the CMake package, the generator kinegen-gen;
#   python3-kinegen  (python)  the Python module.
install(TARGETS kinegen EXPORT kinegenTools RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS kinegen-gen EXPORT kinegenTools RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT dev)
# The CLI's helper executables, which `kinegen` runs from ../libexec/kinegen.
install(TARGETS kinegen-calibration kinegen-vision kinegen-generate RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/kinegen
        COMPONENT runtime)
install(EXPORT kinegenTools NAMESPACE kinegen:: DESTINATION ${KINEGEN_INSTALL_CMAKEDIR} COMPONENT dev)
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
        DESTINATION ${KINEGEN_INSTALL_CMAKEDIR} COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kinegen/templates COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kinegen/robots COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# The Debian packages (`cpack -G DEB` in the build directory): built for the
# portable baseline like the rest (tools/deb-check.sh installs them into a clean
# Debian 12 root). Each depends on the shared libraries its executables load
# (dpkg-shlibdeps); the development package on what a project that finds
# kinegen needs: Eigen, CMake and a compiler always, the other components'
# -dev packages only for the components it asks for (Recommends).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME kinegen)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "kinegen developers <kinegen@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Generated, verified kinematics and calibration for serial robot arms")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
if(KINEGEN_BUILD_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME kinegen)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "gnuplot-nox")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "libkinegen-dev (= ${PROJECT_VERSION}), python3-kinegen (= ${PROJECT_VERSION})")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "kinegen command line: generated kinematics, calibration and vision for serial arms\n The kinegen CLI and its helpers, for any amd64 CPU (batch kernels for AVX2 and AVX-512 chosen at run time).\n `kinegen check FILE` of a robot file that is not compiled in needs libkinegen-dev.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libkinegen-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "kinegen (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.4), cmake (>= 3.22), make, g++, pkg-config")
set(CPACK_DEBIAN_DEV_PACKAGE_RECOMMENDS
    "libsleef-dev, libyaml-cpp-dev, libfmt-dev, nlohmann-json3-dev, liburdfdom-dev, libtinyxml2-dev, libginac-dev, libceres-dev, libopencv-dev")
set(CPACK_COMPONENT_DEV_DESCRIPTION "kinegen development files: headers, static libraries, CMake package, generator\n find_package(kinegen COMPONENTS codegen) and kinegen_add_robot need Eigen alone; the calibration,\n vision and generator components need the -dev packages this package recommends.")
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-kinegen)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
math(EXPR kinegen_python_next "${Python3_VERSION_MINOR} + 1")
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${kinegen_python_next}), python3-numpy")
set(CPACK_COMPONENT_PYTHON_DESCRIPTION "kinegen Python module: fk, Jacobians, IK and calibration of serial arms")
include(CPack)
